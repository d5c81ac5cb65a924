#!/usr/bin/env python3
"""Writes the bad-input corpus of issue 10 (one quirk per file) into this folder.

The files are committed; this script documents how each was made and re-creates them
byte for byte (`python3 make_corpus.py`). tests/reliability/bad_input/ feeds every file
to its reader and checks the exact message (README.md lists them)."""
import json
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))


def write(name, data):
    if isinstance(data, str):
        data = data.encode("utf-8")
    with open(os.path.join(HERE, name), "wb") as f:
        f.write(data)


def plain_rows(n, dt=1e-3, t0=0.0):
    return "".join(f"{t0 + i * dt:.6g},{0.1 * i:.4g},{-0.05 * i:.4g}\n" for i in range(n))


# --- Oscilloscope CSV (acquisition/scope) ---------------------------------------------
write("scope-empty.csv", "")
write("scope-header-only.csv", "time,CH1,CH2\n")
write("scope-ragged-rows.csv", "time,CH1,CH2\n" + plain_rows(3) + "0.003,0.3\n" + plain_rows(2, t0=0.004))
bom_crlf = "\ufefftime,CH1,CH2\r\n" + plain_rows(5).replace("\n", "\r\n")
write("scope-bom-crlf.csv", bom_crlf)
# A comma-separated file written with decimal commas: every row has extra fields.
write("scope-decimal-comma.csv", "time,CH1\n0,000,0,5\n0,001,0,6\n0,002,0,7\n")
write("scope-nan.csv", "time,CH1,CH2\n" + plain_rows(3) + "0.003,nan,0.2\n" + plain_rows(2, t0=0.004))
write("scope-nan-time.csv", "time,CH1,CH2\n" + plain_rows(3) + "nan,0.3,0.2\n" + plain_rows(2, t0=0.004))
write("scope-inf.csv", "time,CH1,CH2\n" + plain_rows(3) + "0.003,inf,0.2\n" + plain_rows(2, t0=0.004))
write("scope-1e308.csv", "time,CH1,CH2\n" + plain_rows(3) + "0.003,1e308,0.2\n" + plain_rows(2, t0=0.004))
write("scope-nonmonotonic-time.csv",
      "time,CH1,CH2\n0,1,2\n0.001,1,2\n0.002,1,2\n0.0015,1,2\n0.004,1,2\n0.005,1,2\n")
write("scope-duplicate-channels.csv", "time,CH1,CH1\n" + plain_rows(4))
# Tektronix TDS/TBS side-by-side layout claiming a 2 GB record (2^31 samples) with 5 rows.
tek_keys = [("Record Length", "2147483648"), ("Sample Interval", "1.000000e-03"), ("Trigger Point", "0"),
            ("", ""), ("", ""), ("", ""), ("Source", "CH1"), ("Vertical Units", "V")]
rows = []
for i in range(5):
    k, v = tek_keys[i] if i < len(tek_keys) else ("", "")
    rows.append(f"{k},{v},,{i * 1e-3:.6e},{0.1 * i:.4f},\n")
write("scope-2gb-record-length.csv", "".join(rows))
# Rigol DS1000Z layout with a negative Increment.
write("scope-negative-interval.csv",
      "X,CH1,Start,Increment,\nSequence,Volt,0.000000e+00,-1.000000e-03\n0,0.10,\n1,0.20,\n2,0.30,\n")

# --- session.json (core/session) -----------------------------------------------------
with open(os.path.join(HERE, "..", "..", "..", "resources", "sessions", "default", "session.json")) as f:
    good = json.load(f)


def session(name, j):
    write(name, json.dumps(j, indent=2) + "\n")


write("session-empty.json", "")
wrong = json.loads(json.dumps(good))
wrong["channels"][1]["sensitivity"] = "524.8"
session("session-wrong-type.json", wrong)
missing = json.loads(json.dumps(good))
del missing["rig"]["legs"][0]["length"]
session("session-missing-field.json", missing)
version = json.loads(json.dumps(good))
version["format"] = "spudlab-session/2"
session("session-unknown-version.json", version)
write("session-truncated.json", json.dumps(good, indent=2)[:400])

# --- static tables (calibration/static) -----------------------------------------------
HEAD = "support,force_kN,d1_mm,d2_mm\n"
write("springs-empty.csv", "")
write("springs-header-only.csv", HEAD)
write("springs-ragged-rows.csv", HEAD + "A,0.2,1.55,1.57\nA,0.4,3.10\nA,0.6,4.66,4.70\n")
write("springs-bom-crlf.csv", ("\ufeff" + HEAD + "A,0.2,1.55,1.57\nA,0.4,3.10,3.12\nB,0.2,1.45,1.47\n").replace("\n", "\r\n"))
write("springs-decimal-comma.csv", HEAD + "A,0,2,1,55,1,57\n")
write("springs-nan.csv", HEAD + "A,0.2,1.55,1.57\nA,0.4,nan,3.12\n")
write("springs-inf.csv", HEAD + "A,0.2,1.55,1.57\nA,inf,3.10,3.12\n")
write("springs-1e308.csv", HEAD + "A,0.2,1.55,1.57\nA,1e308,3.10,3.12\n")
write("legs-missing-column.csv", "test,mass_kg,d1_mm\n1,1,0.177\n")

# --- WAV (acquisition/excitation, libsndfile) -----------------------------------------


def wav(channels, rate, bits, frames, data_bytes=None, claimed=None):
    """RIFF/WAVE PCM file; `data_bytes` overrides the sample bytes, `claimed` the data size."""
    width = bits // 8
    if data_bytes is None:
        out = bytearray()
        for i in range(frames):
            for c in range(channels):
                v = ((i * 7 + c * 13) % 64 - 32) / 64.0  # within +-0.5 FS
                if bits == 8:
                    out += struct.pack("<B", int(round(128 + v * 128)))
                else:
                    out += struct.pack("<h", int(round(v * 32768)))
        data_bytes = bytes(out)
    size = len(data_bytes) if claimed is None else claimed
    fmt = struct.pack("<HHIIHH", 1, channels, rate, rate * channels * width, channels * width, bits)
    body = b"WAVE" + b"fmt " + struct.pack("<I", len(fmt)) + fmt + b"data" + struct.pack("<I", size) + data_bytes
    riff = 4 + (8 + len(fmt)) + 8 + size  # what the RIFF header claims follows it
    return b"RIFF" + struct.pack("<I", min(riff, 0xFFFFFFFF)) + body


write("wav-empty.wav", b"")
write("wav-0-frames.wav", wav(1, 48000, 16, 0))
write("wav-8-channels.wav", wav(8, 48000, 16, 64))
write("wav-8bit.wav", wav(1, 8000, 8, 64))
write("wav-384khz.wav", wav(1, 384000, 16, 64))
write("wav-truncated-header.wav", wav(1, 48000, 16, 64)[:30])
write("wav-2gb-claimed-length.wav", wav(1, 48000, 16, 64, claimed=0x7FFFFF00))

# --- virtual-lab case file (tools/virtual_lab) ----------------------------------------
write("vlab-case-wrong-type.json", json.dumps({"name": "bad", "noise_percent": "five"}) + "\n")
write("vlab-case-negative-records.json", json.dumps({"shaker": {"records": -3}}) + "\n")
