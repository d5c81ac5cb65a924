#!/usr/bin/env python3
"""Writes the small seed corpora of the fuzz targets into corpus/<target>/ (committed).

scope_csv: the first 40 lines of every real export in ../shared/realdata/scope-csv (one per
vendor layout, PROVENANCE.md there) and of the demo campaign's Tektronix and Rigol records;
static_tables, session_json, vlab_case: the project's own files; wav: small PCM/float/
extensible WAVs made here. scripts/reliability.sh also passes tests/data/bad and the full
shared folder as read-only seed folders."""
import glob
import os
import shutil
import struct

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))
SHARED = os.path.normpath(os.path.join(ROOT, "..", "shared", "realdata", "scope-csv"))


def out(target, name, data):
    d = os.path.join(HERE, "corpus", target)
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, name), "wb") as f:
        f.write(data)


def head(path, lines=40):
    with open(path, "rb") as f:
        return b"".join(f.readlines()[:lines])


for p in sorted(glob.glob(os.path.join(SHARED, "*.csv"))):
    out("scope_csv", os.path.basename(p), head(p))
for p in ["resources/sessions/demo/dynamic/F01.csv", "resources/sessions/demo/impact/hit01.csv"]:
    out("scope_csv", "demo-" + os.path.basename(p), head(os.path.join(ROOT, p)))
for p in sorted(glob.glob(os.path.join(ROOT, "tests/data/scope/*.csv"))):
    out("scope_csv", "quirk-" + os.path.basename(p), head(p))

for p in sorted(glob.glob(os.path.join(ROOT, "resources/static/*.csv"))) + sorted(
        glob.glob(os.path.join(ROOT, "resources/sessions/demo/static/*.csv"))):
    out("static_tables", os.path.basename(os.path.dirname(p)) + "-" + os.path.basename(p), head(p, 60))

for p in ["resources/sessions/default/session.json", "resources/sessions/demo/session.json"]:
    out("session_json", p.split("/")[2] + ".json", open(os.path.join(ROOT, p), "rb").read())

for p in sorted(glob.glob(os.path.join(ROOT, "tests/vlab/cases/*.json"))) + [
        os.path.join(ROOT, "tools/virtual_lab/cases/demo.json")]:
    out("vlab_case", os.path.basename(p), open(p, "rb").read())


def wav(tag, channels, rate, bits, frames, extensible=False):
    width = bits // 8
    data = bytearray()
    for i in range(frames):
        for c in range(channels):
            v = ((i * 5 + c * 11) % 50 - 25) / 60.0
            if tag == 3:
                data += struct.pack("<f" if bits == 32 else "<d", v)
            elif bits == 8:
                data += struct.pack("<B", int(round(128 + v * 127)))
            elif bits == 16:
                data += struct.pack("<h", int(round(v * 32767)))
            elif bits == 24:
                data += int(round(v * 8388607)).to_bytes(3, "little", signed=True)
            else:
                data += struct.pack("<i", int(round(v * 2147483647)))
    if extensible:
        guid = struct.pack("<IHH", tag, 0x0000, 0x0010) + bytes([0x80, 0x00, 0x00, 0xAA, 0x00, 0x38, 0x9B, 0x71])
        fmt = struct.pack("<HHIIHHHHI", 0xFFFE, channels, rate, rate * channels * width, channels * width, bits, 22,
                          bits, (1 << channels) - 1) + guid
    else:
        fmt = struct.pack("<HHIIHH", tag, channels, rate, rate * channels * width, channels * width, bits)
    body = b"WAVE" + b"fmt " + struct.pack("<I", len(fmt)) + fmt + b"data" + struct.pack("<I", len(data)) + bytes(data)
    return b"RIFF" + struct.pack("<I", len(body)) + body


out("wav", "pcm16-mono-2k.wav", wav(1, 1, 2000, 16, 100))
out("wav", "pcm24-stereo-48k.wav", wav(1, 2, 48000, 24, 60))
out("wav", "pcm32-mono.wav", wav(1, 1, 44100, 32, 40))
out("wav", "pcm8-mono.wav", wav(1, 1, 8000, 8, 80))
out("wav", "float32-mono.wav", wav(3, 1, 2000, 32, 50))
out("wav", "float64-mono.wav", wav(3, 1, 2000, 64, 30))
out("wav", "extensible-pcm16-4ch.wav", wav(1, 4, 48000, 16, 30, extensible=True))
with open(os.path.join(ROOT, "resources/sessions/demo/excitation/force01.wav"), "rb") as f:
    out("wav", "demo-force01-head.wav", f.read(2048))
