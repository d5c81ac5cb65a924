#!/usr/bin/env python3
"""Diagnosis study (issue 8, a benchmark, not a test): virtual-lab sessions whose
unmodelled effect is known only to the truth file, each diagnosed by `spudlab-cli
diagnose`; prints the confusion matrix (true effect -> verdict) and the shrink table.

    scripts/diagnosis-study.py --cli build/app/cli/spudlab-cli --out /tmp/study \
        [--magnitudes 0,1,2] [--seeds 1,2] [--records 10] [--points 4000] [--jobs 2] \
        [--min-dynamic-excess F]
    scripts/diagnosis-study.py --tables /tmp/study/study.json   # the tables again
    scripts/diagnosis-study.py ... --effects none --pairs leg_hull_joint+channel_skew,...

Magnitude 1 is the virtual lab's default of each effect; 0 and 2 are milder and
stronger. Null cases (no effect) run once per seed. `--pairs` adds cases with two
effects at once (each at the given magnitudes), which the diagnosis must name together.
Each case's session, truth file and whole diagnosis report (<case>.diagnosis.json) stay in
--out; the rows and tables go to --out/study.json and stdout.
"""
import argparse
import json
import os
import re
import subprocess
import sys
import time

TRUE_KR = 550.0  # the virtual lab's support A spring (statics.supports)

# effect -> (parameter shown, [three magnitudes as effect blocks])
EFFECTS = {
    "leg_support_joint": ("kr", [{"kr": k} for k in (3e4, 1e4, 3e3)]),
    "leg_hull_joint": ("kr", [{"kr": k} for k in (3e4, 1e4, 3e3)]),
    "sensor_mass": ("mass", [{"masses": [{"at": {"leg": 0, "height": h}, "mass": m} for h in (0.46, 0.286, 0.143)]}
                             for m in (0.006, 0.012, 0.024)]),
    "sensor_dynamics": ("gyro_lowpass_hz", [{"gyro_highpass_hz": 0.3, "gyro_lowpass_hz": f, "accel_highpass_hz": 0.5}
                                            for f in (1600.0, 800.0, 400.0)]),
    "channel_skew": ("delay", [{"channel": "CH5", "delay": d} for d in (6.5e-5, 1.3e-4, 2.6e-4)]),
    "support_translation": ("kx", [{"kx": k} for k in (4e5, 2e5, 1e5)]),
    "hull_mass": ("factor", [{"factor": f} for f in (1.025, 1.05, 1.10)]),
    "sensor_position": ("offset", [{"channel": "CH5", "offset": o} for o in (0.005, 0.01, 0.02)]),
    "modal_damping": ("zeta", [{"ratios": [{"mode": 1, "zeta": z}], "zeta_other": 0.005} for z in (0.0075, 0.01, 0.02)]),
    "support_friction": ("moment", [{"legs": [0], "moment": m} for m in (0.01, 0.02, 0.04)]),
}


# Effects the shaker records below the interface cannot see (issue 8 asks the verdict to
# name the stage that reveals them): above the substructure (the hull joint, the hull's
# mass), a damping law that Rayleigh alpha and beta match on the band's one mode, and
# friction, which the linear candidates cannot represent.
SHAKER_BLIND = {"leg_hull_joint", "hull_mass", "modal_damping", "support_friction"}
SIGNIFICANCE_Z = 3.0  # DiagnosisOptions::significanceZ


def truth_value(effect, block):
    p = EFFECTS[effect][0]
    if effect == "sensor_mass":
        return block["masses"][0]["mass"]
    if effect == "modal_damping":
        return block["ratios"][0]["zeta"]
    return block.get(p)


# Where each effect is (issue 8: "the located region contains the true location"), as a
# test of the diagnosis's location: the shaker stage's channels for a channel's own
# effect; the instrumented substructure (the shaker stage, or a static/impact stage with
# the shaker records disagreeing too) for changes below the interface; outside it for
# the hull and its joints; the impact stage for a damping law. A joint at the support pivot
# also counts when the location names the pivot as the one place inside the substructure
# that its fit cannot see.
LOCATION = {
    "channel_skew": ("channel", "CH5"),
    "sensor_position": ("channel", "CH5"),
    "sensor_dynamics": ("channel", "CH4"),  # the gyro
    "sensor_mass": ("substructure", None),
    "leg_support_joint": ("pivot", None),
    "support_translation": ("substructure", None),
    "leg_hull_joint": ("outside", None),
    "hull_mass": ("outside", None),
    "modal_damping": ("stage", "impact"),
}


def located(effect, loc):
    """True/False: the gap location contains the effect's; None: not scored."""
    if effect not in LOCATION or not loc.get("stage"):
        return None
    kind, what = LOCATION[effect]
    region = loc.get("region", "")
    if kind == "channel":
        # The map shows where the gap lies; for an interface input (the gyro) that is on
        # the outputs it feeds, so the location also counts when the sensitivity patterns
        # (explained_at: the candidates' patterns projected on the gap) name the channel.
        named = re.search(r"\b" + what + r"'s\b", loc.get("explained_at", "")) is not None
        return loc["stage"] == "dynamic" and (what in loc.get("channels", []) or named)
    if kind in ("substructure", "pivot"):
        # A joint in series with the support spring, which the shaker fit absorbs in
        # support_kr, may also be named as the support-pivot alternative of a gap the
        # shaker records do not see.
        return (loc["stage"] == "dynamic" or "substructure response disagrees too" in region
                or (kind == "pivot" and "support pivot" in region))
    if kind == "outside":
        return loc["stage"] in ("static", "impact") and "outside the instrumented substructure" in region
    return loc["stage"] == what


def base_effect(name):
    return name.split("(")[0]


def normalised(verdict):
    """'leg_hull_joint+channel_skew(CH5)' -> 'channel_skew+leg_hull_joint'."""
    return "+".join(sorted(base_effect(p) for p in verdict.split("+")))


def run(cmd):
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        raise RuntimeError(" ".join(cmd) + " failed:\n" + r.stderr)
    return r.stdout


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--cli")
    ap.add_argument("--out")
    ap.add_argument("--tables", help="print the tables of an earlier run's study.json and stop")
    ap.add_argument("--magnitudes", default="1")
    ap.add_argument("--seeds", default="1")
    # The campaign's ten force signals (issue 8: "k-fold over the ten force signals"); the
    # studies up to session 18 used 4, which left the fixity criterion to the scatter.
    ap.add_argument("--records", type=int, default=10)
    ap.add_argument("--points", type=int, default=4000)
    ap.add_argument("--noise", type=float, default=5.0)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--min-dynamic-excess", help="passed to diagnose (default: the CLI's)")
    ap.add_argument("--effects", default=",".join(EFFECTS), help="single-effect cases ('none': only the null cases)")
    ap.add_argument("--pairs", default="", help="two-effect cases: a+b,c+d")
    a = ap.parse_args()
    if a.tables:
        with open(a.tables) as f:
            rows = json.load(f)
        # Scored again from the saved reports where they lie beside study.json, so that the
        # tables follow this script's scoring of location.
        for r in rows:
            report = os.path.join(os.path.dirname(a.tables), r["case"] + ".diagnosis.json")
            if os.path.exists(report) and r["true"] != "none" and "+" not in r["true"]:
                with open(report) as f:
                    r["located"] = located(r["true"], json.load(f)["baseline"]["location"])
        print_tables(rows)
        return 0
    if not a.cli or not a.out:
        ap.error("--cli and --out are needed to run the study")
    os.makedirs(a.out, exist_ok=True)
    cases = []
    singles = [e for e in a.effects.split(",") if e and e != "none"]
    pairs = [p.split("+") for p in a.pairs.split(",") if p]
    for seed in [int(s) for s in a.seeds.split(",")]:
        cases.append(("none", None, None, seed))
        for m in [int(x) for x in a.magnitudes.split(",")]:
            for e in singles:
                cases.append((e, m, {e: EFFECTS[e][1][m]}, seed))
            for pa, pb in pairs:
                cases.append((pa + "+" + pb, m, {pa: EFFECTS[pa][1][m], pb: EFFECTS[pb][1][m]}, seed))
    rows = []
    for effect, mag, blocks, seed in cases:
        name = f"{effect}-m{mag}-s{seed}" if blocks else f"none-s{seed}"
        case = {"name": name, "seed": seed, "noise_percent": a.noise, "scope": {"points": a.points},
                "shaker": {"records": a.records, "seed": seed}, "impact": {"records": 1}}
        if blocks:
            case["effects"] = blocks
        cpath = os.path.join(a.out, name + ".case.json")
        with open(cpath, "w") as f:
            json.dump(case, f)
        sess = os.path.join(a.out, name)
        run([a.cli, "vlab", cpath, "--out", sess, "--truth", os.path.join(a.out, name + ".truth.json"), "--force"])
        t0 = time.time()
        extra = ["--min-dynamic-excess", a.min_dynamic_excess] if a.min_dynamic_excess else []
        out = run([a.cli, "diagnose", sess, "--folds", str(min(4, a.records)), "--jobs", str(a.jobs), "--json"] + extra)
        with open(sess + ".diagnosis.json", "w") as f:  # the whole report, to look into a case later
            f.write(out)
        d = json.loads(out)
        v = d["verdict"]
        true = normalised(effect) if blocks else "none"
        # The fitted parameters of the hypothesis the verdict names, per effect.
        named = d["candidates"][0] if d["candidates"] else {}
        if "+" in v["effect"] and d.get("pairs"):
            named = next((p for p in d["pairs"] if p["effect"] == v["effect"]), d["pairs"][0])
        value = None
        if named and blocks and normalised(v["effect"]) == true:
            value = {base_effect(k.split(".")[0]) if "." in k else base_effect(named["effect"]): x
                     for k, x in named["parameters"].items()}
        row = {"case": name, "true": true, "verdict": v["effect"], "revealing_stage": v["revealing_stage"],
               "top": named.get("effect"), "value": value,
               "truth": {e: truth_value(e, b) for e, b in blocks.items()} if blocks else None,
               "shrink_pct": v["heldout_shrink_pct"], "kr_before": v["support_kr_before"], "kr_after": v["support_kr_after"],
               "equally_likely": v["equally_likely"], "location": d["baseline"]["location"]["region"],
               "explained_at": d["baseline"]["location"].get("explained_at", ""),
               "located": located(effect, d["baseline"]["location"]) if blocks and "+" not in effect else None,
               "pairs_tried": len(d.get("pairs", [])),
               "stages_z": {k: s["z"] for k, s in d["baseline"]["stages"].items()}, "seconds": time.time() - t0}
        rows.append(row)
        print(json.dumps(row), flush=True)
    with open(os.path.join(a.out, "study.json"), "w") as f:
        json.dump(rows, f, indent=1)
    print_tables(rows)


def magnitude_of(case):
    part = case.split("-")[-2]
    return part if part.startswith("m") else "-"


def within(effect, fitted, truth, tolerance=0.25):
    # hull_mass is a factor on the hull's mass: what is recovered is its change from 1.
    if EFFECTS[effect][0] == "factor":
        return abs((fitted - 1.0) / (truth - 1.0) - 1.0) <= tolerance
    return abs(fitted / truth - 1.0) <= tolerance


def print_tables(rows):
    # Confusion matrix: true effect (rows) against the verdict's effect without its channel,
    # counted over magnitudes and seeds.
    verdicts = sorted({normalised(r["verdict"]) for r in rows} - {"none", "unexplained"}) + ["none", "unexplained"]
    truths = [e for e in ["none"] + list(EFFECTS) if any(r["true"] == e for r in rows)]
    truths += sorted({r["true"] for r in rows if "+" in r["true"]})
    print("\nConfusion matrix (rows: true effect; columns: verdict; cases over magnitudes and seeds)\n")
    print("| true \\ verdict | " + " | ".join(verdicts) + " |")
    print("|---|" + "---|" * len(verdicts))
    for t in truths:
        counts = [sum(1 for r in rows if r["true"] == t and normalised(r["verdict"]) == v) for v in verdicts]
        print(f"| {t} | " + " | ".join(str(c) if c else "." for c in counts) + " |")
    # Shrink table: per effect and magnitude, the verdict's held-out shrink and the fixity
    # after, each seed.
    mags = sorted({magnitude_of(r["case"]) for r in rows if r["true"] != "none"})
    print("\nHeld-out shrink % / fixity after (N m/rad, truth 550) per seed\n")
    print("| effect | " + " | ".join(mags) + " |")
    print("|---|" + "---|" * len(mags))
    for t in truths:
        if t == "none":
            continue
        cells = []
        for m in mags:
            rs = [r for r in rows if r["true"] == t and magnitude_of(r["case"]) == m]
            cells.append("; ".join(f"{r['shrink_pct']:.0f} / {r['kr_after']:.0f}" for r in rs) or "-")
        print(f"| {t} | " + " | ".join(cells) + " |")
    print("\n| case | verdict | stage | parameter (fitted / truth) | held-out shrink % | kr before -> after (truth 550) | s |")
    print("|---|---|---|---|---|---|---|")
    for r in rows:
        value, truth = r["value"], r["truth"]  # {effect: fitted}, {effect: true}
        par = "; ".join(f"{value[e]:.4g} / {truth[e]:.4g}" for e in truth if e in value) if value and truth else "-"
        print(f"| {r['case']} | {r['verdict']} | {r['revealing_stage']} | {par} | {r['shrink_pct']:.1f} | "
              f"{r['kr_before']:.1f} -> {r['kr_after']:.1f} | {r['seconds']:.0f} |")
    hits = sum(1 for r in rows if normalised(r["verdict"]) == r["true"])
    print(f"\nverdict = true effect in {hits} of {len(rows)} cases")
    # Issue 8's acceptance, per case: the verdict names the true effect (or, for an effect
    # the shaker records cannot see, at least the stage that reveals it), its parameter
    # within 25%, the held-out shrink >= 50%, the fixity after within 3% of the truth, the
    # located region containing the effect's location; null cases give none. A pair's
    # verdict must name both effects and recover both parameters.
    print("\n| case | verdict right | parameter within 25% | shrink >= 50% | fixity within 3% | located |")
    print("|---|---|---|---|---|---|")
    right = full = floor = 0
    for r in rows:
        # An effect no stage sees above the significance level (z <= 3 everywhere): `none`
        # is then what the issue asks ("gap at the noise floor"). Counted apart, not as right.
        unseen = r["true"] != "none" and all(z <= SIGNIFICANCE_Z for z in r["stages_z"].values())
        if unseen and r["verdict"] == "none":
            floor += 1
            print(f"| {r['case']} | floor (none: no stage z > {SIGNIFICANCE_Z:g}) | - | - | - | - |")
            continue
        value, truth = r["value"], r["truth"]  # {effect: fitted}, {effect: true}
        if r["true"] == "none":
            ok = r["verdict"] == "none"
            cells = [ok, None, None, None]
        else:
            named = normalised(r["verdict"]) == r["true"]
            stage = r["true"] in SHAKER_BLIND and r["verdict"] == "unexplained" and r["revealing_stage"] in ("static", "impact")
            par = named and value is not None and truth is not None and all(
                e in value and truth[e] and within(e, value[e], truth[e]) for e in truth)
            cells = [named or stage, par if named else None, r["shrink_pct"] >= 50 if named else None,
                     abs(r["kr_after"] / TRUE_KR - 1) <= 0.03 if named else None]
        loc = r.get("located")
        right += bool(cells[0])
        full += all(c is not False for c in cells) and cells[0] and loc is not False
        show = ["yes" if c else "-" if c is None else "no" for c in cells + [loc]]
        if cells[0] and r["true"] != "none" and r["verdict"] == "unexplained":
            show[0] = "stage (" + r["revealing_stage"] + ")"
        print(f"| {r['case']} | " + " | ".join(show) + " |")
    print(f"\nverdict acceptable in {right} of {len(rows)} cases; every criterion met in {full}; "
          f"{floor} more cases whose effect no stage sees above the noise floor gave none")


if __name__ == "__main__":
    sys.exit(main())
