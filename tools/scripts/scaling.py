#!/usr/bin/env python3
"""Scaling benchmark of the mapper (issue 11): the simulated city loop
(config/worlds/cityloop.yaml) with its mapping drive going round more often, simulated
by build/bin/simulate and mapped by build/bin/mapper (sensor config
config/sensors/simulated-lms291.yaml) under /usr/bin/time, pinned to one core; the map
frames scored by build/bin/evaluate against the drive's ground truth (no alignment).
Prints one markdown table: laps, path, map frames, mapper wall time, peak memory, map
RMSE and the mapper's own per-stage times (its summary's `time` line). The mapper's CPU
time (user + system) is printed next to its wall time: on a shared machine it is the
figure that does not grow with the other programs' load.

  tools/scripts/scaling.py                       # 1.15, 3.15 and 10.15 laps
  tools/scripts/scaling.py --laps 1.15,3.15 --bin ../main/build/bin
  tools/scripts/scaling.py --km 100              # one drive of about 100 km
  tools/scripts/scaling.py --route-km 100        # a long route with little revisiting instead

--route-km maps the long route world (config/worlds/longroute.yaml, made by
tools/simulate/make_worlds.py longroute --km K: a serpentine of streets, a GPS window
every 5 km) instead of the city loop. Each row also gets the mapper's progress lines
(share of the log read, frames, wall and CPU time, memory) as a memory/time curve
(printed with --curve, kept in --json).

The modified worlds and every output go to a temporary folder (--out to keep them);
nothing generated is meant to be committed.

Speed profile: the world gives its knots in metres along the path and the last speed
holds after the last knot. Its map drive ([0, 3.0], [40, 4.5], [1900, 4.5], [1930, 3.0]
for a 1962 m drive) slows down to 3 m/s just before its end; on a longer drive it would
go on at 3 m/s for every lap after the first, one map frame per metre instead of one per
1.5 m. By default the knots past the first half lap are moved with the drive's end (the
vehicle slows down over the same last metres); --original-speed-profile keeps them.
"""

import argparse
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
WORLD = os.path.join(ROOT, "config", "worlds", "cityloop.yaml")
MAKE_WORLDS = os.path.join(ROOT, "tools", "simulate", "make_worlds.py")
SENSOR = os.path.join(ROOT, "config", "sensors", "simulated-lms291.yaml")


def map_block_span(text):
    """(start, end) of the `map:` drive block in the world file's text."""
    m = re.search(r"^  map:\n", text, re.M)
    if not m:
        raise SystemExit("scaling.py: no `map:` drive in %s" % WORLD)
    end = re.search(r"^  \S", text[m.end():], re.M)
    return m.start(), m.end() + (end.start() if end else len(text) - m.end())


def world_text(base, laps, path_length_m, original_length_m, original_profile):
    """The world file with the map drive's laps (and speed profile) changed."""
    a, b = map_block_span(base)
    block = base[a:b]
    block, n = re.subn(r"(^\s+laps:\s*)[0-9.]+", lambda m: m.group(1) + repr(laps), block, count=1, flags=re.M)
    if n != 1:
        raise SystemExit("scaling.py: no `laps:` in the map drive of %s" % WORLD)
    if not original_profile and path_length_m is not None:
        m = re.search(r"^(\s+speed_profile:\s*)(\[.*\])\s*$", block, re.M)
        if not m:
            raise SystemExit("scaling.py: no one-line `speed_profile:` in the map drive of %s" % WORLD)
        knots = json.loads(m.group(2))
        shift = path_length_m - original_length_m
        knots = [[s + shift if s > 0.5 * original_length_m else s, v] for s, v in knots]
        knots = [[round(s, 1), v] for s, v in knots]
        block = block[:m.start(2)] + json.dumps(knots) + block[m.end(2):]
    return base[:a] + block + base[b:]


def timed(cmd, log, timeout_s=None, pin=True):
    """Runs cmd under /usr/bin/time -v (pinned to core 0); returns a dict with wall_s,
    peak_mb, returncode, stderr, timed_out. On timeout the program itself (the child of
    `time`) gets SIGTERM, so that `time` still reports its peak memory."""
    full = (["taskset", "-c", "0"] if pin and shutil.which("taskset") else []) + ["/usr/bin/time", "-v"] + cmd
    start = time.monotonic()
    proc = subprocess.Popen(full, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    timed_out = False
    try:
        out, err = proc.communicate(timeout=timeout_s)
    except subprocess.TimeoutExpired:
        timed_out = True
        for pid in children(proc.pid):
            os.kill(pid, signal.SIGTERM)
        out, err = proc.communicate()
    wall = time.monotonic() - start
    with open(log, "a") as f:
        f.write("$ " + " ".join(cmd) + "\n" + out + err + "\n")
    peak = re.search(r"Maximum resident set size \(kbytes\): (\d+)", err)
    cpu = sum(float(v) for v in re.findall(r"(?:User|System) time \(seconds\): ([0-9.]+)", err))
    return {"wall_s": wall, "cpu_s": cpu, "peak_mb": int(peak.group(1)) / 1024.0 if peak else float("nan"),
            "returncode": proc.returncode, "stderr": err, "stdout": out, "timed_out": timed_out}


def children(pid):
    """Process ids of the direct children of pid (the program `time` runs)."""
    found = []
    task_dir = "/proc/%d/task" % pid
    for tid in os.listdir(task_dir) if os.path.isdir(task_dir) else []:
        try:
            found += [int(c) for c in open(os.path.join(task_dir, tid, "children")).read().split()]
        except OSError:
            pass
    return found


def simulate(bin_dir, world, out, seed, log):
    r = timed([os.path.join(bin_dir, "simulate"), "--world", world, "--out", out, "--seed", str(seed)], log, pin=False)
    if r["returncode"] != 0:
        raise SystemExit("scaling.py: simulate failed:\n" + r["stderr"][-2000:])
    m = re.search(r"(\d+) scans, path ([0-9.]+) m, ([0-9.]+) s", r["stderr"])
    return {"scans": int(m.group(1)), "path_m": float(m.group(2)), "duration_s": float(m.group(3)),
            "sim_wall_s": r["wall_s"], "sim_peak_mb": r["peak_mb"]}


def summary_value(text, pattern, cast=float):
    m = re.search(pattern, text, re.M)
    return cast(m.group(1)) if m else None


def stage_times(text):
    """{stage: seconds} from the mapper summary's `time` line."""
    m = re.search(r"^\s*time\s+(.*)$", text, re.M)
    if not m:
        return {}
    return {k.strip(): float(v) for k, v in re.findall(r"([A-Za-z+ ]+?) ([0-9.]+)s", m.group(1))}


PROGRESS = re.compile(r"^mapper: .*: (\d+)% read, (\d+) frames from (\d+) scans \((\d+) in all\) after ([0-9.]+) s "
                      r"\(CPU ([0-9.]+) s\), memory ([0-9.]+) MB \(peak ([0-9.]+) MB\)", re.M)


def last_progress(text):
    lines = [l for l in text.splitlines() if re.match(r"^\S[^:]*: +\d+% \(", l) or PROGRESS.match(l)]
    return lines[-1] if lines else ""


def progress_curve(text):
    """The mapper's streaming progress lines: [{read_pct, frames, wall_s, cpu_s, rss_mb, peak_mb}]."""
    return [{"read_pct": int(m.group(1)), "frames": int(m.group(4)), "wall_s": float(m.group(5)),
             "cpu_s": float(m.group(6)), "rss_mb": float(m.group(7)), "peak_mb": float(m.group(8))}
            for m in PROGRESS.finditer(text)]


def curve_table(row, every=10):
    """One line per `every` % of the log read (and the last)."""
    lines = ["| read | frames | wall [s] | CPU [s] | memory [MB] | peak so far [MB] |", "|---|---|---|---|---|---|"]
    last = -every
    curve = row.get("curve", [])
    for k, c in enumerate(curve):
        if c["read_pct"] - last >= every or k + 1 == len(curve):
            last = c["read_pct"]
            lines.append("| %d %% | %d | %.0f | %.0f | %.0f | %.0f |" % (c["read_pct"], c["frames"], c["wall_s"], c["cpu_s"],
                                                                  c["rss_mb"], c["peak_mb"]))
    return "\n".join(lines)


def evaluate(bin_dir, gt, origin, poses, log):
    r = timed([os.path.join(bin_dir, "evaluate"), gt, origin, poses, "--json", "--max-gap", "3"], log, pin=False)
    if r["returncode"] != 0:
        return None
    return json.loads(r["stdout"])["estimates"][0]["absolute"]["position_m"]


def run_case(a, base, laps, lap_length_m, original_length_m, log):
    folder = os.path.join(a.out, "laps-%g" % laps)
    os.makedirs(folder, exist_ok=True)
    name = "longroute" if a.route_km else "cityloop"
    world = os.path.join(folder, name + ".yaml")
    with open(world, "w") as f:
        if a.route_km:
            f.write(subprocess.run([sys.executable, MAKE_WORLDS, "longroute", "--km", repr(a.route_km)], check=True,
                                   stdout=subprocess.PIPE, text=True).stdout)
        else:
            expected = laps * lap_length_m if lap_length_m else None
            f.write(world_text(base, laps, expected, original_length_m, a.original_speed_profile))
    sim = simulate(a.bin, world, folder, a.seed, log)
    prefix = os.path.join(folder, name)
    cmd = [os.path.join(a.bin, "mapper"), "--log", prefix + "-map.log.gz", "--out", prefix + ".map", "--poses",
           prefix + "-map-frames.csv", "--no-picture", "--config", SENSOR]
    what = "the long route" if a.route_km else "%g laps" % laps
    print("scaling.py: %s, %.1f km, mapping ..." % (what, sim["path_m"] / 1000), file=sys.stderr, flush=True)
    r = timed(cmd, log, timeout_s=a.timeout_min * 60 if a.timeout_min > 0 else None)
    row = dict(sim, laps=laps, wall_s=r["wall_s"], cpu_s=r["cpu_s"], peak_mb=r["peak_mb"], timed_out=r["timed_out"],
               ok=r["returncode"] == 0 and not r["timed_out"])
    err = r["stderr"]
    row["frames"] = summary_value(err, r"^\s*frames\s+(\d+) map frames", int)
    row["stages"] = stage_times(err)
    row["incremental_solves"] = summary_value(err, r"(\d+) incremental solves", int)
    row["loops"] = summary_value(err, r"loops (\d+/\d+)", str)
    row["progress"] = last_progress(err)
    row["curve"] = progress_curve(err)
    if row["ok"]:
        row["rmse_m"] = (evaluate(a.bin, prefix + "-map.gt.tum", prefix + ".origin", prefix + "-map-frames.csv", log)
                         or {}).get("rmse")
    elif not r["timed_out"]:
        row["error"] = err.strip().splitlines()[-1] if err.strip() else "exit %d" % r["returncode"]
    print("scaling.py: %s" % json.dumps({k: v for k, v in row.items() if k not in ("stages", "curve")}), file=sys.stderr,
          flush=True)
    return row


def fmt(v, digits=1):
    return "-" if v is None else ("%.*f" % (digits, v))


def table(rows, timeout_min):
    stages = []
    for r in rows:
        stages += [s for s in r["stages"] if s not in stages and s != "total"]
    head = ["laps", "path [km]", "scans", "map frames", "mapper wall [s]", "mapper CPU [s]", "peak memory [MB]", "map RMSE [m]",
            "incremental solves", "loops kept/tried"] + ["%s [s]" % s for s in stages]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for r in rows:
        if r["timed_out"]:
            wall = "unfinished after %g min (%s)" % (timeout_min, r["progress"] or "no progress line")
        elif not r["ok"]:
            wall = "failed: " + r.get("error", "")
        else:
            wall = fmt(r["wall_s"])
        cells = ["%g" % r["laps"], fmt(r["path_m"] / 1000, 2), str(r["scans"]), str(r["frames"] or "-"), wall,
                 fmt(r["cpu_s"]), fmt(r["peak_mb"], 0), fmt(r.get("rmse_m"), 3), str(r["incremental_solves"] or "-"), r["loops"] or "-"]
        cells += [fmt(r["stages"].get(s), 2) for s in stages]
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--laps", default="1.15,3.15,10.15", help="comma-separated laps of the map drive")
    ap.add_argument("--km", type=float, help="instead of --laps: one drive of about this many km")
    ap.add_argument("--route-km", type=float, help="instead of the city loop: the long route world of this many km")
    ap.add_argument("--curve", action="store_true", help="also print each run's memory/time curve")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--timeout-min", type=float, default=20.0, help="stop a mapper run after this long (0: never)")
    ap.add_argument("--bin", default=os.path.join(ROOT, "build", "bin"), help="folder of the programs")
    ap.add_argument("--out", help="keep every file here (default: a temporary folder, removed)")
    ap.add_argument("--original-speed-profile", action="store_true",
                    help="keep the world's speed knots where they are (3 m/s after the first 1930 m)")
    ap.add_argument("--json", help="also write the rows here")
    a = ap.parse_args()
    a.bin = os.path.abspath(a.bin)
    for tool in ["simulate", "mapper", "evaluate"]:
        if not os.access(os.path.join(a.bin, tool), os.X_OK):
            raise SystemExit("scaling.py: %s missing: build first (tools/scripts/build.sh)" % os.path.join(a.bin, tool))
    if not os.path.exists("/usr/bin/time"):
        raise SystemExit("scaling.py: /usr/bin/time missing (apt-get install time)")
    keep = a.out is not None
    a.out = os.path.abspath(a.out) if keep else tempfile.mkdtemp(prefix="umbra-scaling-")
    os.makedirs(a.out, exist_ok=True)
    log = os.path.join(a.out, "scaling.log")
    base = open(WORLD).read()
    original_laps = float(re.search(r"^\s+laps:\s*([0-9.]+)", base[slice(*map_block_span(base))], re.M).group(1))
    # One lap alone gives the lap length; the world's own drive the length its knots are for.
    one = os.path.join(a.out, "one-lap")
    os.makedirs(one, exist_ok=True)
    with open(os.path.join(one, "cityloop.yaml"), "w") as f:
        f.write(world_text(base, 1.0, None, None, True))
    lap_length_m = simulate(a.bin, os.path.join(one, "cityloop.yaml"), one, a.seed, log)["path_m"]
    original_length_m = original_laps * lap_length_m
    laps_list = [round(a.km * 1000.0 / lap_length_m, 2)] if a.km else [float(v) for v in a.laps.split(",")]
    if a.route_km:
        laps_list = [0.0]
    rows = []
    try:
        for laps in laps_list:
            rows.append(run_case(a, base, laps, lap_length_m, original_length_m, log))
    finally:
        if rows:
            if a.route_km:
                print("Long route (seed %d, %g km), mapper pinned to one core:\n" % (a.seed, a.route_km))
            else:
                print("City loop (seed %d), mapper pinned to one core%s:\n" %
                      (a.seed, ", original speed profile" if a.original_speed_profile else ""))
            print(table(rows, a.timeout_min))
            for r in rows if a.curve else []:
                print("\nMemory and time while streaming (%s):\n" % ("%g laps" % r["laps"] if not a.route_km else "route"))
                print(curve_table(r))
        if a.json:
            with open(a.json, "w") as f:
                json.dump(rows, f, indent=1)
        if keep:
            print("\nfiles and log: %s" % a.out)
        else:
            shutil.rmtree(a.out, ignore_errors=True)


if __name__ == "__main__":
    main()
