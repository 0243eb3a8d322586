#!/usr/bin/env python3
"""How far one benchmark figure can be trusted: every real drive mapped (and localized)
with the default configuration and with copies of it nudged by a relative 1e-4 in one
continuous key at a time, each run scored against ground truth (no alignment).

A nudge of 0.01 % changes nothing a user could mean; when it moves a drive's RMSE, the
mapper's hard decisions (an ICP gate, a link accepted or not) flipped somewhere, and the
spread over the nudges is the noise of that drive's single figure. Judge a change by the
median of the nudged runs, not by the default's one draw.

  tools/scripts/sensitivity.py [--results DIR] [--datasets DIR] [--only a,b] [--no-localizer] [--set KEY=VALUE ...]

UMBRA_BIN=DIR runs the programs of DIR instead of build/bin.
"""
import argparse
import json
import os
import statistics
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BIN = os.environ.get("UMBRA_BIN", os.path.join(ROOT, "build", "bin"))

# (key, default): continuous ICP keys whose nudges reach the mapper's decisions (checked on
# intel and acapulco: nudges of the odometry model's sigmas, max_gate_m or the convergence
# thresholds changed nothing there).
NUDGES = [
    ("icp.gate_sigmas", 3.0),
    ("icp.max_normal_angle_deg", 45.0),
]
STEPS = [+1e-4, -1e-4, +2e-4, -2e-4]


def rmse(gt, origin, poses):
    out = subprocess.run([os.path.join(BIN, "evaluate"), gt, origin, poses, "--json", "--max-gap", "3"],
                         capture_output=True, text=True)
    if out.returncode != 0:
        return float("nan")
    return json.loads(out.stdout)["estimates"][0]["absolute"]["position_m"]["rmse"]


def run_drive(datasets, drive, results, label, sets, localize):
    base = os.path.join(datasets, drive)
    out = os.path.join(results, f"{drive}-{label}")
    cmd = [os.path.join(BIN, "mapper"), "--log", base + "-map.log.gz", "--out", out + ".map",
           "--poses", out + "-frames.csv", "--no-picture", "--quiet"]
    for s in sets:
        cmd += ["--set", s]
    if subprocess.run(cmd, capture_output=True).returncode != 0:
        return float("nan"), float("nan")
    origin = base + ".origin"
    m = rmse(base + "-map.gt.tum", origin, out + "-frames.csv")
    loc = float("nan")
    if localize:
        r = subprocess.run([os.path.join(BIN, "localizer"), "--map", out + ".map", "--log", base + "-loc.log.gz",
                            "--poses", out + "-loc.csv", "--quiet"], capture_output=True)
        if r.returncode == 0:
            loc = rmse(base + "-loc.gt.tum", origin, out + "-loc.csv")
    return m, loc


def drives_in(datasets):
    return sorted(f[: -len("-map.log.gz")] for f in os.listdir(datasets) if f.endswith("-map.log.gz"))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--results", default=os.path.join(ROOT, "results", "sensitivity"))
    ap.add_argument("--datasets", default=os.path.join(ROOT, "..", "shared", "datasets"))
    ap.add_argument("--only", help="comma-separated real drives (default: all in --datasets)")
    ap.add_argument("--no-localizer", action="store_true", help="map RMSE only")
    ap.add_argument("--json", help="also write the raw figures here")
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                    help="mapper option for every run, the default's too (repeatable)")
    args = ap.parse_args()
    if not os.path.isdir(args.datasets):
        print(f"sensitivity: no datasets at {args.datasets}: nothing to measure", file=sys.stderr)
        return 0
    os.makedirs(args.results, exist_ok=True)
    drives = args.only.split(",") if args.only else drives_in(args.datasets)
    variants = [("default", list(args.set))] + [
        (f"{key}{step:+g}", list(args.set) + [f"{key}={value * (1 + step):.10g}"]) for key, value in NUDGES for step in STEPS]
    table = {}
    print("| drive | map RMSE: default / median / min-max of the nudges [m] | localization RMSE: default / median / min-max [m] |")
    print("|---|---|---|")
    for drive in drives:
        runs = {label: run_drive(args.datasets, drive, args.results, label, sets, not args.no_localizer)
                for label, sets in variants}
        table[drive] = runs
        cells = []
        for i in (0, 1):
            nudged = [v[i] for label, v in runs.items() if label != "default"]
            if any(x != x for x in nudged):  # nan: a run failed or was not made
                cells.append("-")
                continue
            cells.append(f"{runs['default'][i]:.3f} / {statistics.median(nudged):.3f} / "
                         f"{min(nudged):.3f}-{max(nudged):.3f}")
        print(f"| {drive} | {cells[0]} | {cells[1]} |", flush=True)
    if args.json:
        with open(args.json, "w") as f:
            json.dump({"nudges": [label for label, _ in variants], "drives": table}, f, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
