#!/usr/bin/env python3
"""The localizer's recovery on the real drives of ../shared/datasets (issue 8).

Two cases on every drive, in the mapper's own map of its -map drive:
  - kidnapped: the -loc drive started far off its first ground-truth pose (six offsets
    of 25-54 m and 0-180 deg, beyond the recovery's +-8 m about the prediction), with
    the default start uncertainty: is the vehicle found, how soon, and is it ever
    matched in a wrong place (more than 1 m off)?
  - unmapped: the map with a hole of 20 / 30 m radius about the -loc drive's truth at
    1/4, 1/2 and 3/4 of its scans (a changed or unmapped stretch), started from GPS:
    the share of scans matched within 1 m, and the scans matched more than 1 m off.
Pass localizer parameters with --set (e.g. --set map_wide.after_widest_rounds=0, the
recovery about the prediction alone) to compare designs. Prints markdown tables.

  tools/scripts/bench_recovery.py [--datasets DIR] [--work DIR] [--only a,b] [--set KEY=VALUE ...]
"""
import argparse
import concurrent.futures
import os
import statistics
import subprocess
import sys
import tempfile

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
BIN = os.path.join(ROOT, "build", "bin")
DRIVES = ["acapulco", "belgioioso", "edmonton", "fhw", "freiburg-101", "freiburg-campus", "intel",
          "acapulco-severe", "edmonton-severe", "fhw-severe"]
KIDNAPS = ["30,0,0", "0,30,90", "-25,10,45", "-30,-20,180", "40,20,-90", "0,-50,20"]
HOLES = [(r, q) for r in (20, 30) for q in (1, 2, 3)]
WRONG_M = 1.0


def out(cmd):
    return subprocess.run(cmd, check=True, capture_output=True, text=True).stdout.strip()


def recovery(data, drive, poses):
    line = out([f"{BIN}/bench_localizer", "recovery", f"{data}/{drive}-loc.gt.tum", f"{data}/{drive}.origin", poses,
                "--wrong", str(WRONG_M)]).split()
    return {line[k]: float(line[k + 1]) for k in range(0, len(line), 2)}


def kidnapped(data, work, drive, offset, sets):
    start = out([f"{BIN}/bench_localizer", "start", f"{data}/{drive}-loc.gt.tum", f"{data}/{drive}.origin",
                 "--offset", offset])
    poses = f"{work}/{drive}-kid{offset.replace(',', '_')}.csv"
    out([f"{BIN}/localizer", "--map", f"{work}/{drive}.map", "--log", f"{data}/{drive}-loc.log.gz",
         "--initial-pose", start, "--poses", poses, "--quiet"] + sets)
    return recovery(data, drive, poses)


def unmapped(data, work, drive, radius, quarter, sets):
    scans = sum(1 for line in open(f"{data}/{drive}-loc.gt.tum") if line.strip() and not line.startswith("#"))
    hole = f"{work}/{drive}-hole{radius}-{quarter}.map"
    out([f"{BIN}/bench_localizer", "crop", "--map", f"{work}/{drive}.map", "--out", hole, "--truth",
         f"{data}/{drive}-loc.gt.tum", "--origin", f"{data}/{drive}.origin", "--index", str(scans * quarter // 4),
         "--radius", str(radius)])
    poses = hole.replace(".map", ".csv")
    try:
        out([f"{BIN}/localizer", "--map", hole, "--log", f"{data}/{drive}-loc.log.gz", "--poses", poses, "--quiet"] + sets)
    except subprocess.CalledProcessError as e:  # a hole as large as the map leaves no frame
        print(f"bench_recovery.py: {drive}, hole {radius} m at {quarter}/4 skipped: {e.stderr.strip()}", file=sys.stderr)
        return None
    return recovery(data, drive, poses)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--datasets", default=os.environ.get("UMBRA_DATASETS", os.path.join(ROOT, "..", "shared", "datasets")))
    ap.add_argument("--work", help="folder for the maps and pose files (default: a new temporary one)")
    ap.add_argument("--only", help="comma-separated drives")
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", help="localizer parameter")
    ap.add_argument("--jobs", type=int, default=2)
    a = ap.parse_args()
    if not os.path.isdir(a.datasets):
        print(f"bench_recovery.py: no datasets at {a.datasets}", file=sys.stderr)
        return 2
    for tool in ("mapper", "localizer", "bench_localizer"):
        if not os.access(f"{BIN}/{tool}", os.X_OK):
            print(f"bench_recovery.py: {BIN}/{tool} is missing (build it first)", file=sys.stderr)
            return 2
    work = a.work or tempfile.mkdtemp(prefix="umbra_bench_recovery.")
    os.makedirs(work, exist_ok=True)
    drives = a.only.split(",") if a.only else DRIVES
    sets = [x for s in a.set for x in ("--set", s)]
    with concurrent.futures.ThreadPoolExecutor(a.jobs) as pool:
        list(pool.map(lambda d: out([f"{BIN}/mapper", "--log", f"{a.datasets}/{d}-map.log.gz", "--out",
                                     f"{work}/{d}.map", "--no-picture", "--quiet"]), drives))
        kid = {(d, o): pool.submit(kidnapped, a.datasets, work, d, o, sets) for d in drives for o in KIDNAPS}
        hol = {(d, h): pool.submit(unmapped, a.datasets, work, d, h[0], h[1], sets) for d in drives for h in HOLES}
        kid = {k: f.result() for k, f in kid.items()}
        hol = {k: f.result() for k, f in hol.items()}
    print(f"Localizer {' '.join(a.set) or '(defaults)'}; work files in {work}\n")
    print("| drive | kidnapped: found | of which wrong (> 1 m) | scans to the first match (median) "
          "| unmapped: matched within 1 m | scans matched > 1 m off |")
    print("|---|---|---|---|---|---|")
    total = [0, 0, 0, 0.0, 0]
    for d in drives:
        runs = [kid[(d, o)] for o in KIDNAPS]
        found = [r for r in runs if r["first_matched"] >= 0]
        wrong = [r for r in found if r["false_matched"] > 0]
        right = [r["first_matched"] for r in found if r["false_matched"] == 0]
        holes = [hol[(d, h)] for h in HOLES if hol[(d, h)] is not None]
        share = sum(r["matched_ok"] for r in holes) / max(1.0, sum(r["scans"] for r in holes))
        false = sum(int(r["false_matched"]) for r in holes)
        print(f"| {d} | {len(found)} of {len(runs)} | {len(wrong)} | {statistics.median(right) if right else '-'} "
              f"| {100 * share:.1f} % | {false} |")
        total[0] += len(found)
        total[1] += len(runs)
        total[2] += len(wrong)
        total[3] += share / len(drives)
        total[4] += false
    print(f"| all | {total[0]} of {total[1]} | {total[2]} | | {100 * total[3]:.1f} % (mean) | {total[4]} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
