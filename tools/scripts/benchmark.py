#!/usr/bin/env python3
"""One benchmark table for umbra (issue 5).

Runs the mapper on every mapping drive and the localizer on every localization drive
of ../shared/datasets (when present) and of the shipped simulated worlds, scores them
with build/bin/evaluate against ground truth (no alignment), and prints one markdown
table. Beside each result: dead reckoning and map matching without the UKF. For the
real drives also the localizer in a map built from the ground-truth poses
(mapper --trajectory). Writes the pictures (true / dead-reckoned / optimised maps,
localization paths and error over time) into the results folder.

Every program runs pinned to one core (taskset -c 0); wall times are medians of
--repeats runs; peak memory comes from /usr/bin/time.

  tools/scripts/benchmark.py [--results DIR] [--datasets DIR] [--worlds a,b] [--seeds 1,2] [--only a,b] [--repeats N]
"""
import argparse
import csv
import json
import math
import os
import shutil
import statistics
import subprocess
import sys
import time

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
BIN = os.path.join(ROOT, "build", "bin")
SIM_SENSOR = os.path.join(ROOT, "config", "sensors", "simulated-lms291.yaml")
DEFAULT_WORLDS = ["street", "street-movers", "tunnel", "carpark", "cityloop"]


def run(cmd, log_path=None, pin=True):
    """Runs cmd pinned to one core; returns (wall_s, peak_rss_mb). Raises on failure."""
    full = []
    if pin and shutil.which("taskset"):
        full += ["taskset", "-c", "0"]
    time_bin = "/usr/bin/time"
    have_time = os.path.exists(time_bin)
    if have_time:
        full += [time_bin, "-f", "UMBRA_PEAK_KB %M"]
    full += cmd
    start = time.monotonic()
    proc = subprocess.run(full, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    wall = time.monotonic() - start
    if log_path:
        with open(log_path, "a") as f:
            f.write("$ " + " ".join(cmd) + "\n" + proc.stdout + proc.stderr + "\n")
    if proc.returncode != 0:
        raise RuntimeError("failed (%d): %s\n%s" % (proc.returncode, " ".join(cmd), proc.stderr[-2000:]))
    peak = float("nan")
    for line in proc.stderr.splitlines():
        if line.startswith("UMBRA_PEAK_KB"):
            peak = int(line.split()[1]) / 1024.0
    return wall, peak, proc.stdout


def evaluate(gt, origin, estimates, plot=None, title=None, log_path=None):
    """Scores [(label, file)] against gt; returns {label: estimate json}."""
    label, first = estimates[0]
    cmd = [os.path.join(BIN, "evaluate"), gt, origin, first, "--label", label, "--json", "--max-gap", "3"]
    for l, f in estimates[1:]:
        cmd += ["--compare", "%s=%s" % (l, f)]
    if plot:
        cmd += ["--plot", plot]
    if title:
        cmd += ["--title", title]
    _, _, out = run(cmd, log_path, pin=False)
    data = json.loads(out)
    return {e["label"]: e for e in data["estimates"]}


def pose_stats(path):
    """Share of scans matched and latency median / p99 from a localizer pose CSV."""
    status, latency = [], []
    with open(path) as f:
        for row in csv.DictReader(f):
            status.append(row["status"])
            latency.append(float(row["latency_ms"]))
    if not status:
        return 0.0, float("nan"), float("nan"), 0
    latency.sort()
    p99 = latency[min(len(latency) - 1, int(0.99 * len(latency)))]
    return (100.0 * status.count("matched") / len(status), statistics.median(latency), p99, len(status))


def inside_3_sigma(gt_tum, origin, frames_csv):
    """Share of map frames (percent) whose true position lies inside their own 3-sigma
    ellipse (chi-square, 2 dof, 99.73 %: 11.83), from the sigma_x / sigma_y columns.
    Positions from latitude / longitude, east/north of the origin (local tangent plane)."""
    truth = {}
    for line in open(gt_tum):
        if line.startswith("#") or not line.strip():
            continue
        t, x, y = (float(v) for v in line.split()[:3])
        truth[round(t, 3)] = (x, y)
    lat0, lon0 = (float(v) for v in open(origin).read().split()[:2])
    a, f = 6378137.0, 1 / 298.257223563
    e2 = f * (2 - f)
    s = math.sin(math.radians(lat0))
    n_radius, m_radius = a / math.sqrt(1 - e2 * s * s), a * (1 - e2) / (1 - e2 * s * s) ** 1.5
    inside = total = 0
    with open(frames_csv) as fh:
        for row in csv.DictReader(fh):
            t = round(float(row["timestamp"]), 3)
            if t not in truth or not row["latitude"]:
                continue
            x = math.radians(float(row["longitude"]) - lon0) * n_radius * math.cos(math.radians(lat0))
            y = math.radians(float(row["latitude"]) - lat0) * m_radius
            ex, ey = x - truth[t][0], y - truth[t][1]
            sx, sy = max(float(row["sigma_x"]), 1e-6), max(float(row["sigma_y"]), 1e-6)
            total += 1
            inside += (ex / sx) ** 2 + (ey / sy) ** 2 <= 11.83
    return 100.0 * inside / total if total else float("nan")


class Case:
    def __init__(self, name, folder, origin, sensor_args, real):
        self.name, self.folder, self.origin, self.sensor_args, self.real = name, folder, origin, sensor_args, real

    def path(self, suffix):
        return os.path.join(self.folder, self.name + suffix)


def bench_case(case, out, repeats, log):
    label = getattr(case, "label", case.name)
    r = {"name": label}
    prefix = os.path.join(out, label)
    cfg = case.sensor_args
    # Mapper.
    map_path = prefix + ".map"
    cmd = [os.path.join(BIN, "mapper"), "--log", case.path("-map.log.gz"), "--out", map_path, "--poses",
           prefix + "-map-frames.csv", "--dead-reckoning", prefix + "-map-dr.csv", "--picture", prefix + "-map.png",
           "--quiet"] + cfg
    walls, peaks = [], []
    for _ in range(repeats):
        w, p, _ = run(cmd, log)
        walls.append(w)
        peaks.append(p)
    r["mapper_s"], r["mapper_mb"] = statistics.median(walls), max(peaks)
    m = evaluate(case.path("-map.gt.tum"), case.origin,
                 [("mapper", prefix + "-map-frames.csv"), ("dead reckoning", prefix + "-map-dr.csv")],
                 plot=prefix + "-map-eval.png", title=label + " map frames vs ground truth", log_path=log)
    r["map"], r["map_dr"] = m["mapper"]["absolute"], m["dead reckoning"]["absolute"]
    r["map_3sigma_pct"] = inside_3_sigma(case.path("-map.gt.tum"), case.origin, prefix + "-map-frames.csv")
    if getattr(case, "world", None):
        r["bound_m"] = pose_bound(case, prefix + "-map-frames.csv", log)
    run([os.path.join(BIN, "map_figures"), "--map", map_path, "--truth", case.path("-map.gt.tum"), "--truth-origin",
         case.origin, "--dead-reckoning", prefix + "-map-dr.csv", "--out", prefix + "-map-figures.png", "--title",
         label + ": true, dead-reckoned and optimised maps"], log, pin=False)
    # Localizer in the mapper's own map.
    r["loc"] = localize(case, map_path, prefix + "-loc", cfg, repeats, log, r)
    # Localizer in a map from ground-truth poses (real drives: the MRPT comparison).
    if case.real:
        lat, lon, alt = open(case.origin).read().split()[:3]
        gt_map = prefix + "-gt.map"
        run([os.path.join(BIN, "mapper"), "--log", case.path("-map.log.gz"), "--out", gt_map, "--trajectory",
             case.path("-map.gt.tum"), "--trajectory-origin", "%s,%s,%s" % (lat, lon, alt), "--no-picture", "--quiet"]
            + cfg, log)
        r["loc_gt_map"] = localize(case, gt_map, prefix + "-loc-gtmap", cfg, 1, log, None)
    return r


def localize(case, map_path, prefix, cfg, repeats, log, record):
    cmd = [os.path.join(BIN, "localizer"), "--map", map_path, "--log", case.path("-loc.log.gz"), "--poses",
           prefix + ".csv", "--compare-dead-reckoning", prefix + "-dr.csv", "--compare-map-matching",
           prefix + "-mm.csv", "--quiet"] + cfg
    walls, peaks = [], []
    for _ in range(repeats):
        w, p, _ = run(cmd, log)
        walls.append(w)
        peaks.append(p)
    e = evaluate(case.path("-loc.gt.tum"), case.origin,
                 [("localizer", prefix + ".csv"), ("map matching only", prefix + "-mm.csv"),
                  ("dead reckoning", prefix + "-dr.csv")],
                 plot=prefix + ".png", title=os.path.basename(prefix) + ": localization vs ground truth", log_path=log)
    matched, lat_med, lat_p99, scans = pose_stats(prefix + ".csv")
    out = {"ukf": e["localizer"]["absolute"], "mm": e["map matching only"]["absolute"],
           "dr": e["dead reckoning"]["absolute"], "matched_pct": matched, "latency_median_ms": lat_med,
           "latency_p99_ms": lat_p99, "scans": scans, "wall_s": statistics.median(walls), "peak_mb": max(peaks)}
    if record is not None:
        record["localizer_mb"] = max(peaks)
    return out


def pose_bound(case, frames_csv, log):
    """The Cramer-Rao bound of the simulated drive's positions at the map's frames
    (tools/pose_bound): the RMSE no estimator beats with these scans, odometry and fixes."""
    _, _, out = run([os.path.join(BIN, "pose_bound"), "--world", case.world, "--seed", str(case.seed), "--poses",
                     frames_csv], log, pin=False)
    for line in out.splitlines():
        if "poses of" in line:
            return float(line.split(":")[-1].split()[0])
    return None


def simulate(world, folder, log, seed=1):
    os.makedirs(folder, exist_ok=True)
    run([os.path.join(BIN, "simulate"), "--world", os.path.join(ROOT, "config", "worlds", world + ".yaml"), "--out",
         folder, "--seed", str(seed)], log, pin=False)


def fmt(x, digits=3):
    return "-" if x is None or (isinstance(x, float) and math.isnan(x)) else ("%.*f" % (digits, x))


def table(results):
    lines = [
        "| drive | map RMSE / max [m] (dead reckoning RMSE) | localization RMSE / p95 / max [m] | heading RMSE [deg] "
        "| map matching only RMSE / max [m] | dead reckoning RMSE [m] | matched | mapper [s] | latency median / p99 [ms] "
        "| peak memory mapper / localizer [MB] | in a ground-truth map: RMSE / p95 / max [m] | map frames inside 3 sigma "
        "| map RMSE bound (Cramer-Rao) [m] |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in results:
        if "error" in r:
            lines.append("| %s | failed: %s |" % (r["name"], r["error"].splitlines()[0][:120]) + " |" * 11)
            continue
        m, d, l = r["map"]["position_m"], r["map_dr"]["position_m"], r["loc"]
        u, mm, dr = l["ukf"]["position_m"], l["mm"]["position_m"], l["dr"]["position_m"]
        gt = r.get("loc_gt_map")
        gts = ("%s / %s / %s" % (fmt(gt["ukf"]["position_m"]["rmse"]), fmt(gt["ukf"]["position_m"]["p95"]),
                                 fmt(gt["ukf"]["position_m"]["max"])) if gt else "-")
        lines.append("| %s | %s / %s (%s) | %s / %s / %s | %s (map %s) | %s / %s | %s | %s %% | %s | %s / %s | %s / %s | %s | %s %% | %s |" % (
            r["name"], fmt(m["rmse"]), fmt(m["max"]), fmt(d["rmse"], 2), fmt(u["rmse"]), fmt(u["p95"]), fmt(u["max"]),
            fmt(l["ukf"]["heading_deg"]["rmse"], 2), fmt(r["map"]["heading_deg"]["rmse"], 2), fmt(mm["rmse"]),
            fmt(mm["max"]), fmt(dr["rmse"], 2), fmt(l["matched_pct"], 1), fmt(r["mapper_s"], 2),
            fmt(l["latency_median_ms"], 3), fmt(l["latency_p99_ms"], 3), fmt(r["mapper_mb"], 0), fmt(r["localizer_mb"], 0),
            gts, fmt(r.get("map_3sigma_pct"), 1), fmt(r.get("bound_m"))))
    return "\n".join(lines)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--results", default=os.path.join(ROOT, "results"), help="folder for pictures and outputs")
    ap.add_argument("--datasets", default=os.path.join(ROOT, "..", "shared", "datasets"))
    ap.add_argument("--worlds", default=",".join(DEFAULT_WORLDS), help="simulated worlds (config/worlds/NAME.yaml)")
    ap.add_argument("--repeats", type=int, default=3, help="runs per program for the median wall time")
    ap.add_argument("--json", help="also write the raw results here")
    ap.add_argument("--seeds", default="1", help="simulator seeds for every world, e.g. 1,2,3,4,5")
    ap.add_argument("--only", help="comma-separated real drives to run (default: all in --datasets)")
    a = ap.parse_args()
    for tool in ["mapper", "localizer", "evaluate", "simulate", "map_figures", "pose_bound"]:
        if not os.path.exists(os.path.join(BIN, tool)):
            sys.exit("benchmark: %s not built (run tools/scripts/build.sh)" % os.path.join(BIN, tool))
    os.makedirs(a.results, exist_ok=True)
    log = os.path.join(a.results, "benchmark.log")
    open(log, "w").close()
    cases = []
    if os.path.isdir(a.datasets):
        # Every shared drive with a mapping and a localization log, one default configuration.
        names = sorted(f[:-len("-map.log.gz")] for f in os.listdir(a.datasets) if f.endswith("-map.log.gz"))
        for name in names:
            if a.only and name not in a.only.split(","):
                continue
            if os.path.exists(os.path.join(a.datasets, name + "-loc.log.gz")):
                cases.append(Case(name, a.datasets, os.path.join(a.datasets, name + ".origin"), [], True))
    else:
        print("benchmark: %s not found: real drives skipped" % a.datasets, file=sys.stderr)
    for world in [w for w in a.worlds.split(",") if w]:
        if not os.path.exists(os.path.join(ROOT, "config", "worlds", world + ".yaml")):
            print("benchmark: world %s not found: skipped" % world, file=sys.stderr)
            continue
        for seed in [int(x) for x in a.seeds.split(",")]:
            label = world if seed == 1 else "%s-s%d" % (world, seed)
            folder = os.path.join(a.results, "sim", label)
            simulate(world, folder, log, seed)
            name = [f for f in os.listdir(folder) if f.endswith(".origin")][0][:-len(".origin")]
            c = Case(name, folder, os.path.join(folder, name + ".origin"), ["--config", SIM_SENSOR], False)
            c.label = label
            c.world, c.seed = os.path.join(ROOT, "config", "worlds", world + ".yaml"), seed
            cases.append(c)
    results = []
    for c in cases:
        print("benchmark: %s ..." % getattr(c, "label", c.name), file=sys.stderr)
        try:
            r = bench_case(c, a.results, a.repeats, log)
        except Exception as e:  # keep going: one failing drive is a row, not the end
            r = {"name": c.name, "error": str(e)}
        r["name"] = getattr(c, "label", c.name)
        results.append(r)
    print(table(results))
    if a.json:
        with open(a.json, "w") as f:
            json.dump(results, f, indent=1)
    print("\npictures and outputs in %s (log: %s)" % (a.results, log), file=sys.stderr)


if __name__ == "__main__":
    main()
