#!/usr/bin/env python3
"""A drive's wheel odometry against its ground truth (development tool).

  tools/scripts/odometry_error.py LOG[.gz] GT.tum [GT.tum's LOG ...]

For each CARMEN log (ODOM lines) and its ground truth (TUM, poses at the scans'
timestamps): the odometry's systematic errors, the scale error of its step lengths and
its turn bias per metre (least squares over the steps between consecutive ODOM
messages), and what is left per step once they are taken out, along, across and in
heading, also in units of the mapper's default odometry model (config/mapper.yaml
`odometry`: 3 % of the step along and across, 0.05 rad/rad + 0.005 rad/m in heading, with
floors of 1 cm and 2 mrad). A normalised figure below 1 means the model is wider than the
odometry's real spread. What the mapper does with the odometry is a question of weights;
this tells what the weights should be.
"""
import gzip
import math
import statistics
import sys

MODEL = {"translation_sigma_per_m": 0.03, "rotation_sigma_per_rad": 0.05, "rotation_sigma_per_m": 0.005,
         "min_translation_sigma_m": 0.01, "min_rotation_sigma_rad": 0.002}


def wrap(a):
    return math.atan2(math.sin(a), math.cos(a))


def read_odometry(path):
    opener = gzip.open if path.endswith(".gz") else open
    with opener(path, "rt") as f:
        return [(float(v[7]), float(v[1]), float(v[2]), float(v[3])) for v in (line.split() for line in f)
                if v and v[0] == "ODOM" and len(v) >= 8]


def read_truth(path):
    truth = {}
    with open(path) as f:
        for line in f:
            if line.startswith("#") or not line.strip():
                continue
            v = [float(x) for x in line.split()]
            truth[round(v[0], 3)] = (v[1], v[2], 2 * math.atan2(v[6], v[7]))
    return truth


def step(p0, p1):
    """p1 in p0's frame: along, across, turn."""
    dx, dy = p1[0] - p0[0], p1[1] - p0[1]
    c, s = math.cos(p0[2]), math.sin(p0[2])
    return c * dx + s * dy, -s * dx + c * dy, wrap(p1[2] - p0[2])


def report(log, gt):
    odo, truth = read_odometry(log), read_truth(gt)
    pairs = [(o[1:], truth[round(o[0], 3)]) for o in odo if round(o[0], 3) in truth]
    if len(pairs) < 3:
        raise SystemExit("%s: fewer than 3 odometry messages at the ground truth's timestamps" % log)
    steps = []
    for (o0, g0), (o1, g1) in zip(pairs, pairs[1:]):
        a, b = step(o0, o1), step(g0, g1)
        steps.append((math.hypot(b[0], b[1]), abs(b[2]), a[0] - b[0], a[1] - b[1], wrap(a[2] - b[2])))
    path = sum(s[0] for s in steps)
    scale = sum(s[2] * s[0] for s in steps) / max(sum(s[0] ** 2 for s in steps), 1e-12)
    bias = sum(s[4] for s in steps) / max(path, 1e-12)
    along = [s[2] - scale * s[0] for s in steps]
    across = [s[3] for s in steps]
    turn = [s[4] - bias * s[0] for s in steps]
    sig_t = [max(MODEL["min_translation_sigma_m"], MODEL["translation_sigma_per_m"] * s[0]) for s in steps]
    sig_r = [max(MODEL["min_rotation_sigma_rad"], MODEL["rotation_sigma_per_rad"] * s[1] + MODEL["rotation_sigma_per_m"] * s[0])
             for s in steps]
    rms = lambda v: math.sqrt(sum(x * x for x in v) / len(v))
    print("%s: %d steps (median %.2f m), path %.1f m" % (log, len(steps), statistics.median(s[0] for s in steps), path))
    print("  systematic: scale error %+.2f %%, turn bias %+.5f rad/m (%+.1f deg over the drive)" % (
        100 * scale, bias, math.degrees(bias * path)))
    print("  per step once they are out: along %.1f mm RMS (%.2f of the model's sigma), across %.1f mm (%.2f), "
          "heading %.2f deg (%.2f)" % (1000 * rms(along), rms([e / s for e, s in zip(along, sig_t)]), 1000 * rms(across),
                                        rms([e / s for e, s in zip(across, sig_t)]), math.degrees(rms(turn)),
                                        rms([e / s for e, s in zip(turn, sig_r)])))


def main(argv):
    if len(argv) < 2 or len(argv) % 2 or argv[0] in ("-h", "--help"):
        print(__doc__.strip(), file=sys.stdout if argv and argv[0] in ("-h", "--help") else sys.stderr)
        return 0 if argv and argv[0] in ("-h", "--help") else 2
    for k in range(0, len(argv), 2):
        report(argv[k], argv[k + 1])
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
