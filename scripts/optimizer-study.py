#!/usr/bin/env python3
"""Optimiser comparison (issue 6, a benchmark, not a test): SSRM over iGAMAS against
pagmo's CMA-ES and differential evolution on the same records, the same fitness and the
same evaluation budgets, without the local refinement, so that each optimiser's own
result is measured. Prints, per domain, budget and optimiser: the support_kr mean error
and error of the mean against the truth, the evaluations used, and how far each record's
fitness stays below the best that any optimiser found on that record.

    scripts/optimizer-study.py --cli build/app/cli/spudlab-cli --session DIR --truth-kr 550 \
        --out /tmp/opt [--domains frequency,time] [--records F1,F2] [--budgets 1x10,3x33,15x100] \
        [--extra "--noise-window 2.6,4.95"] [--jobs 2]

A budget RxG is R runs of G generations: R x G x 30 evaluations (SSRM adds its
regenerated species, 3%). Each identify runs single-threaded; --jobs runs that many at once.
"""
import argparse
import concurrent.futures
import json
import os
import shlex
import subprocess
import sys

OPTIMIZERS = ["ssrm", "cmaes", "de"]


def identify(cli, session, domain, optimizer, budget, records, extra, out):
    runs, gens = budget.split("x")
    path = os.path.join(out, f"{domain}-{optimizer}-{budget}.json")
    if not os.path.exists(path):
        cmd = [cli, "identify", session, "--domain", domain, "--optimizer", optimizer, "--runs", runs,
               "--generations", gens, "--polish", "off", "--jobs", "1", "--json"] + shlex.split(extra)
        if records:
            cmd += ["--records", records]
        r = subprocess.run(cmd, capture_output=True, text=True)
        if r.returncode != 0:
            raise RuntimeError(" ".join(cmd) + " failed:\n" + r.stderr)
        with open(path + ".tmp", "w") as f:
            f.write(r.stdout)
        os.replace(path + ".tmp", path)
    with open(path) as f:
        return json.load(f)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--cli", required=True)
    ap.add_argument("--session", required=True)
    ap.add_argument("--truth-kr", type=float, required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--domains", default="frequency")
    ap.add_argument("--records", default="")
    ap.add_argument("--budgets", default="1x10,1x33,3x33,5x67,15x100")
    ap.add_argument("--extra", default="")
    ap.add_argument("--jobs", type=int, default=2)
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    jobs = [(d, o, b) for d in a.domains.split(",") for b in a.budgets.split(",") for o in OPTIMIZERS]
    with concurrent.futures.ThreadPoolExecutor(a.jobs) as pool:
        futures = {j: pool.submit(identify, a.cli, a.session, *j, a.records, a.extra, a.out) for j in jobs}
        docs = {j: f.result() for j, f in futures.items()}
    for d in a.domains.split(","):
        # The best fitness any optimiser reached on each record, at any budget.
        best = {}
        for (dd, o, b), doc in docs.items():
            if dd == d:
                for r in doc["records"]:
                    best[r["label"]] = max(best.get(r["label"], 0.0), r["fitness"])
        print(f"\n{d} domain ({len(best)} records, support_kr truth {a.truth_kr:g} N m/rad, no polish)")
        print("| budget | optimizer | evaluations (mean) | kr mean error % | kr error of mean % | worst fitness shortfall % | records within 0.1% of the best fitness |")
        print("|---|---|---|---|---|---|---|")
        for b in a.budgets.split(","):
            for o in OPTIMIZERS:
                rs = docs[(d, o, b)]["records"]
                krs = [r["parameters"]["support_kr"] for r in rs]
                mean = sum(krs) / len(krs)
                err = sum(abs(k - a.truth_kr) for k in krs) / len(krs) / a.truth_kr * 100
                eom = abs(mean - a.truth_kr) / a.truth_kr * 100
                short = [100 * (1 - r["fitness"] / best[r["label"]]) for r in rs]
                evals = sum(r["evaluations"] for r in rs) / len(rs)
                near = sum(1 for s in short if s < 0.1)
                print(f"| {b} | {o} | {evals:.0f} | {err:.3f} | {eom:.3f} | {max(short):.3f} | {near}/{len(rs)} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
