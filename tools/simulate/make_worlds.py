#!/usr/bin/env python3
"""Writes the simulator's shipped worlds (config/worlds/).

    tools/simulate/make_worlds.py tunnel   > config/worlds/tunnel.yaml
    tools/simulate/make_worlds.py carpark  > config/worlds/carpark.yaml
    tools/simulate/make_worlds.py cityloop > config/worlds/cityloop.yaml
    tools/simulate/make_worlds.py longroute [--km 10] > config/worlds/longroute.yaml
    tools/simulate/make_worlds.py street-movers --street config/worlds/street.yaml \\
        --map-gt DIR/street-map.gt.tum --loc-gt DIR/street-loc.gt.tum > config/worlds/street-movers.yaml

Each world is drawn from a fixed random seed, so the output is the same every run.
street-movers needs the street's ground truth (`simulate --world
config/worlds/street.yaml --out DIR`; it does not depend on the seed) to time the
crossing pedestrians and cars so that none of them meets the vehicle, and it
checks every mover against the street's static geometry. The YAML files are what
ships; this script is how they were made (edit it, not the files, and rerun).
Standard library only, plus PyYAML for reading street.yaml.
"""
import argparse
import math
import random
import sys


# --------------------------------------------------------------------------- output


def num(v):
    s = f"{v:.2f}"
    return "0.00" if s == "-0.00" else s


def pt(p):
    return f"[{num(p[0])}, {num(p[1])}]"


def pts(ps):
    return "[" + ", ".join(pt(p) for p in ps) + "]"


class Geometry:
    """Static geometry in sections, each with a comment."""

    def __init__(self):
        self.polygons, self.circles, self.foliage = [], [], []

    def section(self, kind, comment):
        getattr(self, kind).append(("#", comment))

    def polygon(self, points, closed=True):
        self.polygons.append(("p", points, closed))

    def box(self, cx, cy, length, width, heading=0.0):
        self.polygon(box_corners(cx, cy, length, width, heading))

    def circle(self, c, r):
        self.circles.append(("c", c, r))

    def leaves(self, c=None, r=None, points=None, rate=0.5):
        self.foliage.append(("f", c, r, points, rate))

    def write(self, out, indent="  "):
        out.append("geometry:")
        for key, items in (("polygons", self.polygons), ("circles", self.circles), ("foliage", self.foliage)):
            if not items:
                continue
            out.append(f"{indent}{key}:")
            for item in items:
                if item[0] == "#":
                    out += [f"{indent}  # {line}" for line in item[1].split("\n")]
                elif item[0] == "p":
                    closed = "" if item[2] else "closed: false, "
                    out.append(f"{indent}  - {{{closed}points: {pts(item[1])}}}")
                elif item[0] == "c":
                    out.append(f"{indent}  - {{center: {pt(item[1])}, radius_m: {num(item[2])}}}")
                else:
                    _, c, r, ps, rate = item
                    shape = f"points: {pts(ps)}" if ps else f"center: {pt(c)}, radius_m: {num(r)}"
                    out.append(f"{indent}  - {{{shape}, return_rate_per_m: {num(rate)}}}")


def box_corners(cx, cy, length, width, heading=0.0):
    """Counter-clockwise corners of a box centred on (cx, cy), length along heading."""
    c, s = math.cos(heading), math.sin(heading)
    out = []
    for a, b in ((-0.5, -0.5), (0.5, -0.5), (0.5, 0.5), (-0.5, 0.5)):
        x, y = a * length, b * width
        out.append((cx + c * x - s * y, cy + s * x + c * y))
    return out


# --------------------------------------------------------------------------- streets


class Frame:
    """A straight street: along (a) from p0 towards p1, lateral (d) to the left."""

    def __init__(self, p0, p1):
        self.p0 = p0
        dx, dy = p1[0] - p0[0], p1[1] - p0[1]
        self.length = math.hypot(dx, dy)
        self.t = (dx / self.length, dy / self.length)
        self.n = (-self.t[1], self.t[0])
        self.heading = math.atan2(dy, dx)

    def at(self, a, d):
        return (self.p0[0] + a * self.t[0] + d * self.n[0], self.p0[1] + a * self.t[1] + d * self.n[1])

    def poly(self, corners):
        return [self.at(a, d) for a, d in corners]


def building_outline(rng, a0, width, near, depth, side):
    """Footprint in street coordinates: a rectangle, some with a recessed entrance or
    a wing that comes forward (as in street.yaml). side +1 left, -1 right."""
    far = near + depth
    a1 = a0 + width
    kind = rng.random()
    if kind < 0.25 and width > 18:  # recessed entrance in the middle of the facade
        m0, m1 = a0 + 0.4 * width, a0 + 0.6 * width
        r = near + rng.choice([1.5, 2.5])
        ring = [(a0, near), (m0, near), (m0, r), (m1, r), (m1, near), (a1, near), (a1, far), (a0, far)]
    elif kind < 0.45 and width > 12:  # a wing 1.5 m nearer the street
        m = a0 + rng.uniform(0.3, 0.6) * width
        ring = [(a0, near - 1.5), (m, near - 1.5), (m, near), (a1, near), (a1, far), (a0, far)]
    else:
        ring = [(a0, near), (a1, near), (a1, far), (a0, far)]
    return [(a, side * d) for a, d in ring]


def line_street(geo, rng, frame, a_from, a_to, sides=(1, -1), gaps=(), setback=(11.0, 16.0), max_far=35.0,
                trees=True, cars=True, hedges=True):
    """Buildings, trunks, crowns, hedges and parked cars along both sides of a straight
    street between a_from and a_to (street coordinates); `gaps` are (a0, a1) cross
    streets kept clear of buildings and cars."""
    def in_gap(a0, a1, margin=0.0):
        return any(a1 > g0 - margin and a0 < g1 + margin for g0, g1 in gaps)

    for side in sides:
        a = a_from + rng.uniform(0.0, 4.0)
        while True:
            width = rng.uniform(12.0, 40.0)
            if a + width > a_to:
                break
            if in_gap(a, a + width):
                a = max(g1 for g0, g1 in gaps if a + width > g0 and a < g1) + rng.uniform(1.0, 3.0)
                continue
            near = rng.uniform(*setback)
            depth = rng.uniform(10.0, max(10.5, min(25.0, max_far - near)))
            geo.polygon(frame.poly(building_outline(rng, a, width, near, depth, side)))
            a += width + rng.uniform(3.0, 12.0)
    if trees:
        for side in sides:
            a = a_from + rng.uniform(2.0, 10.0)
            while a < a_to:
                if not in_gap(a, a, 3.0):
                    c = frame.at(a, side * rng.uniform(9.2, 9.8))
                    geo.circle(c, rng.uniform(0.15, 0.34))
                    if rng.random() < 0.35:
                        geo.leaves(c=c, r=rng.uniform(1.2, 2.0), rate=rng.uniform(0.2, 0.6))
                a += rng.uniform(11.0, 17.0)
    if hedges:
        for side in sides:
            a = a_from + rng.uniform(5.0, 40.0)
            while a + 8.0 < a_to:
                length = rng.uniform(8.0, 24.0)
                if not in_gap(a, a + length, 2.0) and a + length < a_to:
                    d0, d1 = (11.0, 12.0) if side > 0 else (-12.0, -11.0)
                    geo.leaves(points=frame.poly([(a, d0), (a + length, d0), (a + length, d1), (a, d1)]),
                               rate=rng.uniform(0.6, 1.4))
                a += length + rng.uniform(40.0, 110.0)
    if cars:
        for side in sides:
            a = a_from + rng.uniform(5.0, 30.0)
            while a + 4.5 < a_to:
                if not in_gap(a, a + 4.5, 4.0):
                    d = side * 5.6
                    c = frame.at(a + 2.25, d)
                    geo.box(c[0], c[1], 4.5, 1.8, frame.heading)
                a += rng.uniform(20.0, 80.0)


# --------------------------------------------------------------------------- yaml head


SENSORS = """\
# Sensors: the defaults, as documented key by key in street.yaml (the paper's SICK
# LMS 291: 80 m, 180 degrees at 0.5 degree, 4 cm and 0.2 degree noise; odometry with
# a 1% scale error; RTK GPS at 1 Hz inside the windows, no fix outside).
laser: {max_range_m: 80.0, fov_deg: 180.0, resolution_deg: 0.5, range_noise_m: 0.04, angle_noise_deg: 0.2}
mounting: {x_m: 0.0, y_m: 0.0, yaw_deg: 0.0}
odometry:
  scale_error: 0.01
  turn_bias_rad_per_m: 5.0e-5
  ds_variance_m2_per_m: 1.0e-4
  ds_variance_m2_per_rad: 1.0e-4
  dr_variance_rad2_per_m: 1.0e-6
  dr_variance_rad2_per_rad: 1.0e-4
gps:
  rate_hz: 1.0
  sigma_horizontal_m: 0.02
  sigma_vertical_m: 0.03
  fix: {quality: 4, satellites: 12, hdop: 0.8}
  blocked: {satellites: 2, hdop: 99.9}
"""


def generated_by(name):
    return (f"# Generated by tools/simulate/make_worlds.py {name} (fixed seed): edit the script, not\n"
            f"# this file, and rerun it. Keys are documented in street.yaml.\n")


# --------------------------------------------------------------------------- tunnel


TUNNEL_LENGTH = 400.0
TUNNEL_HALF_WIDTH = 5.0
NICHES = ((75.0, 1), (225.0, -1), (375.0, 1))  # lamp niches: x, side


def tunnel_wall(side):
    """The wall of one side from the west cut to the east cut, with its lamp niches
    (1.5 m wide, 0.5 m deep recesses)."""
    y = side * TUNNEL_HALF_WIDTH
    p = [(-30.0, y)]
    for x, s in NICHES:
        if s == side:
            p += [(x - 0.75, y), (x - 0.75, y + side * 0.5), (x + 0.75, y + side * 0.5), (x + 0.75, y)]
    p.append((TUNNEL_LENGTH + 30.0, y))
    return p


def tunnel():
    rng = random.Random(5001)
    geo = Geometry()
    geo.section("polygons", "The tunnel: two smooth walls 10 m apart from x = -30 to 430 (the cut-and-cover\n"
                            "ramps, then 400 m under the hill from the portal at x = 0 to the one at x = 400),\n"
                            "each with lamp niches 150 m apart (x = 75 and 375 north, 225 south). Between\n"
                            "x = 75 and 145 and between 225 and 295 nothing ahead within 80 m breaks the walls:\n"
                            "a scan there pins the lateral position and the heading, not the position along x.")
    for side in (1, -1):
        geo.polygon(tunnel_wall(side), closed=False)
    geo.section("polygons", "Portal headwalls (the hill's face above each portal), seen only from outside.")
    for x in (0.0, TUNNEL_LENGTH):
        for side in (1, -1):
            geo.polygon([(x, side * TUNNEL_HALF_WIDTH), (x, side * 30.0)], closed=False)
    geo.section("polygons", "Streets at both ends: buildings, parked cars (x < -30 and x > 430).")
    line_street(geo, rng, Frame((-200.0, 0.0), (0.0, 0.0)), 0.0, 168.0)
    line_street(geo, rng, Frame((432.0, 0.0), (650.0, 0.0)), 0.0, 218.0)

    out = [
        "# tunnel.yaml -- a long straight road tunnel: a street with buildings, 400 m under a",
        "# hill between two smooth walls 10 m apart with a lamp niche every 150 m, and a street",
        "# again. GPS is blocked from the end of the entry window to the start of the exit",
        "# window; inside, the geometry constrains the vehicle across the axis and in heading",
        "# but, over long stretches, not along it (the degenerate case of ICP).",
        "#",
        "#   build/bin/simulate --world config/worlds/tunnel.yaml --out DIR [--seed N]",
        "#",
        "# Frames: x east (the tunnel's axis), y north, metres from `origin`.",
        generated_by("tunnel").rstrip("\n"),
        "",
        "name: tunnel",
        "",
        "# A realistic place (the Huangpu river tunnels, Shanghai); the tunnel is synthetic.",
        "origin: {latitude_deg: 31.2385, longitude_deg: 121.4950, altitude_m: 10.0}",
        "",
        SENSORS.rstrip("\n"),
        "",
        "# Both drives go east in the south lane (y about -1.75) from the west street through",
        "# the tunnel to the east street. The mapping drive has GPS over its first and last",
        "# 20 m (on the streets); the localization drive at its entry only.",
        "drives:",
        "  map:",
        "    start_time_s: 100.0",
        "    laser_rate_hz: 3.0",
        "    gps_entry_m: 20.0",
        "    gps_exit_m: 20.0",
        "    speed_profile: [[0, 2.5], [40, 4.0], [700, 4.0], [760, 2.5]]",
        "    path:",
        "      waypoints: [[-190, 0], [610, 0]]",
        "      lateral_offset_m: -1.75",
        "      wave: {amplitude_m: 0.4, wavelength_m: 150.0, phase_deg: 0.0}",
        "  loc:",
        "    start_time_s: 100.0",
        "    laser_rate_hz: 5.0",
        "    gps_entry_m: 20.0",
        "    gps_exit_m: 0.0",
        "    speed_profile: [[0, 3.0], [50, 4.5], [720, 4.5]]",
        "    path:",
        "      waypoints: [[-190, 0], [610, 0]]",
        "      lateral_offset_m: -1.4",
        "      wave: {amplitude_m: 0.6, wavelength_m: 130.0, phase_deg: 60.0}",
        "",
    ]
    geo.write(out)
    return "\n".join(out) + "\n"


# --------------------------------------------------------------------------- car park


PARK_W, PARK_H = 104.0, 64.0          # outer walls
ROWS = ((0.0, 5.0, 1), (11.0, 16.0, 1), (16.0, 21.0, -1), (27.0, 32.0, 1), (32.0, 37.0, -1),
        (43.0, 48.0, 1), (48.0, 53.0, -1), (59.0, 64.0, -1))  # bay rows: y0, y1, where the nose points
PILLAR_ROWS = (16.0, 32.0, 48.0)
PILLAR_XS = [8.0 * k for k in range(1, 12)]  # 8 .. 88


def carpark():
    rng = random.Random(5002)
    geo = Geometry()
    geo.section("polygons", "Perimeter wall (parapet at the laser's height) with the entrance on the west side\n"
                            "(y = 5 to 11, aisle 1), an open polyline from one side of the gap to the other.")
    geo.polygon([(0.0, 5.0), (0.0, 0.0), (PARK_W, 0.0), (PARK_W, PARK_H), (0.0, PARK_H), (0.0, 11.0)], closed=False)
    geo.section("polygons", "Ramp to the upper deck along the east wall (x = 97 to 104): its side wall, and where\n"
                            "the rising ramp floor crosses the laser's plane (y = 14) a wall across it.")
    geo.polygon([(97.0, 6.0), (97.0, 60.0)], closed=False)
    geo.polygon([(97.0, 14.0), (PARK_W, 14.0)], closed=False)
    geo.section("polygons", "Stair and lift cores in two corners.")
    geo.polygon([(0.0, 59.0), (6.0, 59.0), (6.0, PARK_H), (0.0, PARK_H)])
    geo.polygon([(90.0, 0.0), (96.0, 0.0), (96.0, 5.0), (90.0, 5.0)])
    geo.section("polygons", "Pillars: 0.6 m squares every 8 m along the three lines between back-to-back bay rows\n"
                            "(y = 16, 32, 48; x = 8 to 88), three 2.5 m bays between two pillars.")
    for y in PILLAR_ROWS:
        for x in PILLAR_XS:
            geo.box(x, y, 0.6, 0.6)
    geo.section("polygons", "Parked cars (4.5 x 1.8 m, nose in) in about 70% of the 5 m deep bays of the eight\n"
                            "rows; aisles 1-4 (6 m) at y = 5-11, 21-27, 37-43, 53-59, cross aisles at x = 0-7\n"
                            "and 89-96.")
    for y0, y1, nose in ROWS:
        for k in range(10):
            for b in range(3):
                if rng.random() > 0.7:
                    continue
                x = 8.0 * (k + 1) + 0.3 + 2.5 * b + 1.25 + rng.uniform(-0.15, 0.15)
                inset = rng.uniform(0.2, 0.5)
                y = (y1 - inset - 2.25) if nose > 0 else (y0 + inset + 2.25)
                geo.box(x, y, 4.5, 1.8, math.pi / 2 + math.radians(rng.uniform(-3.0, 3.0)))
    geo.section("polygons", "Outside: the street along x = -14, buildings on its far (west) side.")
    line_street(geo, rng, Frame((-14.0, -120.0), (-14.0, 160.0)), 0.0, 280.0, sides=(1,), cars=False)
    geo.section("circles", "Trees on the car park's side of the street.")
    for y in range(-110, 150, 14):
        if not (-6 <= y <= 22):
            geo.circle((-4.5 + rng.uniform(-0.3, 0.3), y + rng.uniform(-2.0, 2.0)), rng.uniform(0.18, 0.3))

    route = ("[[-14, -75], [-14, 8], [92.5, 8], [92.5, 24], [3.5, 24], [3.5, 40], [92.5, 40], "
             "[92.5, 56], [3.5, 56], [3.5, 8], [-14, 8], [-14, 85]]")
    out = [
        "# carpark.yaml -- a covered car park: a 104 x 64 m deck with a pillar every 8 m along",
        "# the lines between back-to-back bay rows, about 170 parked cars, a ramp and two",
        "# stair cores, entered from a street through a gap in its west wall. The drive goes",
        "# in, along all four aisles (a serpentine through the cross aisles), back down the",
        "# west cross aisle and out; GPS is blocked under the deck.",
        "#",
        "#   build/bin/simulate --world config/worlds/carpark.yaml --out DIR [--seed N]",
        "#",
        "# Frames: x east, y north, metres from `origin` (the deck's south-west corner).",
        generated_by("carpark").rstrip("\n"),
        "",
        "name: carpark",
        "",
        "# A realistic place (Xuhui, Shanghai); the car park is synthetic.",
        "origin: {latitude_deg: 31.1950, longitude_deg: 121.4370, altitude_m: 12.0}",
        "",
        SENSORS.rstrip("\n"),
        "",
        "# Both drives: north along the street, right into the entrance (y = 8), east along",
        "# aisle 1, up and west along aisle 2, east along 3, west along 4, south down the west",
        "# cross aisle, out the entrance and north along the street; 4 m corners, keeping",
        "# right. Slow, as in a car park. GPS over the first and last 20 m (on the street) for",
        "# the mapping drive, the first 20 m for the localization drive.",
        "drives:",
        "  map:",
        "    start_time_s: 100.0",
        "    laser_rate_hz: 3.0",
        "    gps_entry_m: 20.0",
        "    gps_exit_m: 20.0",
        "    speed_profile: [[0, 3.0], [70, 2.2], [560, 2.2], [600, 3.0]]",
        "    path:",
        f"      waypoints: {route}",
        "      corner_radius_m: 4.0",
        "      lateral_offset_m: -1.0",
        "  loc:",
        "    start_time_s: 100.0",
        "    laser_rate_hz: 5.0",
        "    gps_entry_m: 20.0",
        "    gps_exit_m: 0.0",
        "    speed_profile: [[0, 3.0], [70, 2.5], [560, 2.5], [600, 3.0]]",
        "    path:",
        f"      waypoints: {route}",
        "      corner_radius_m: 4.0",
        "      lateral_offset_m: -0.5",
        "      wave: {amplitude_m: 0.4, wavelength_m: 37.0, phase_deg: 30.0}",
        "",
    ]
    geo.write(out)
    return "\n".join(out) + "\n"


# --------------------------------------------------------------------------- city loop


LOOP = ((0.0, 0.0), (540.0, 0.0), (600.0, 200.0), (420.0, 340.0), (0.0, 320.0))
LOOP_CROSS_STREETS = {  # side index -> along positions (centre) of 20 m cross streets; "in" also cuts the block
    0: ((180.0, "out"), (330.0, "both")),
    1: ((105.0, "out"),),
    2: ((115.0, "both"),),
    3: ((150.0, "out"), (280.0, "both")),
    4: ((160.0, "out"),),
}


def cityloop():
    rng = random.Random(5003)
    geo = Geometry()
    geo.section("polygons", "The block's buildings (inner side, left of the direction of travel) and those across\n"
                            "the street (outer side), side by side from the corner at (0, 0) counter-clockwise.\n"
                            "Intersections at the five corners and cross streets (20 m) keep clear of buildings.")
    n = len(LOOP)
    for i in range(n):
        frame = Frame(LOOP[i], LOOP[(i + 1) % n])
        crosses = LOOP_CROSS_STREETS.get(i, ())
        out_gaps = [(a - 10.0, a + 10.0) for a, _ in crosses]
        in_gaps = [(a - 10.0, a + 10.0) for a, which in crosses if which == "both"]
        line_street(geo, rng, frame, 32.0, frame.length - 32.0, sides=(1,), gaps=in_gaps, max_far=30.0)
        line_street(geo, rng, frame, 32.0, frame.length - 32.0, sides=(-1,), gaps=out_gaps, max_far=38.0)

    waypoints = "[" + ", ".join(pt(p).replace(".00", "") for p in LOOP) + "]"
    out = [
        "# cityloop.yaml -- a city block loop of about 1.7 km: five straight streets round one",
        "# block, buildings on both sides, trees, foliage, parked cars, cross streets and five",
        "# intersections. The mapping drive goes round 1.15 times (the loop closes over its",
        "# first 250 m again); the localization drive once, on another line.",
        "#",
        "#   build/bin/simulate --world config/worlds/cityloop.yaml --out DIR [--seed N]",
        "#",
        "# Frames: x east, y north, metres from `origin`.",
        generated_by("cityloop").rstrip("\n"),
        "",
        "name: cityloop",
        "",
        "# A realistic place (Xuhui, Shanghai); the block is synthetic.",
        "origin: {latitude_deg: 31.2060, longitude_deg: 121.4420, altitude_m: 14.0}",
        "",
        SENSORS.rstrip("\n"),
        "",
        "# Closed paths (closed: true): the waypoints are the loop's corners, every corner is",
        "# rounded (20 m), the drive starts and ends where the loop passes waypoint 0 (here the",
        "# middle of that corner's arc) and goes round `laps` times, the wave running on",
        "# across the seam. Counter-clockwise, in the outer lane. GPS: the first and last 20 m",
        "# of the mapping drive (the last 20 m are 0.15 laps past the start), the first 20 m",
        "# of the localization drive.",
        "drives:",
        "  map:",
        "    start_time_s: 100.0",
        "    laser_rate_hz: 3.0",
        "    gps_entry_m: 20.0",
        "    gps_exit_m: 20.0",
        "    speed_profile: [[0, 3.0], [40, 4.5], [1900, 4.5], [1930, 3.0]]",
        "    path:",
        f"      waypoints: {waypoints}",
        "      closed: true",
        "      laps: 1.15",
        "      corner_radius_m: 20.0",
        "      lateral_offset_m: -1.75",
        "      wave: {amplitude_m: 1.2, wavelength_m: 90.0, phase_deg: 0.0}",
        "  loc:",
        "    start_time_s: 100.0",
        "    laser_rate_hz: 5.0",
        "    gps_entry_m: 20.0",
        "    gps_exit_m: 0.0",
        "    speed_profile: [[0, 3.0], [50, 4.0], [1700, 4.0]]",
        "    path:",
        f"      waypoints: {waypoints}",
        "      closed: true",
        "      laps: 1.0",
        "      corner_radius_m: 20.0",
        "      lateral_offset_m: -1.0",
        "      wave: {amplitude_m: 1.5, wavelength_m: 110.0, phase_deg: 90.0}",
        "",
    ]
    geo.write(out)
    return "\n".join(out) + "\n"


# --------------------------------------------------------------------------- long route


ROUTE_STREET_M = 2500.0   # one long street of the serpentine
ROUTE_SPACING_M = 250.0   # between neighbouring streets: far beyond the laser's 80 m
ROUTE_GPS_EVERY_M = 5000.0


def longroute(km):
    """A long route with little revisiting: a serpentine of parallel streets
    ROUTE_STREET_M long and ROUTE_SPACING_M apart (no street sees another's buildings),
    joined at alternate ends, buildings, trees, hedges and parked cars along them, a GPS
    window every ROUTE_GPS_EVERY_M of path."""
    rng = random.Random(7001)
    geo = Geometry()
    length, spacing = ROUTE_STREET_M, ROUTE_SPACING_M
    streets = max(1, int(math.ceil(km * 1000.0 / (length + spacing))))
    waypoints = [(-40.0, 0.0)]
    for i in range(streets):
        y = i * spacing
        x1 = length if i % 2 == 0 else 0.0
        waypoints.append((x1, y))  # the street from (x0, y): the previous connector ends there
        if i + 1 < streets:
            waypoints.append((x1, y + spacing))
    last = waypoints[-1]
    waypoints[-1] = (last[0] + (40.0 if streets % 2 == 1 else -40.0), last[1])
    geo.section("polygons", "Along every street, both sides; along each connector, its outer side.")
    for i in range(streets):
        y = i * spacing
        frame = Frame((0.0, y), (length, y))
        line_street(geo, rng, frame, 32.0, length - 32.0, sides=(1, -1), max_far=38.0)
        if i + 1 < streets:
            x = length if i % 2 == 0 else 0.0
            side = -1 if i % 2 == 0 else 1  # outside the serpentine
            connector = Frame((x, y), (x, y + spacing))
            line_street(geo, rng, connector, 40.0, spacing - 40.0, sides=(side,), max_far=38.0)
    path_m = streets * length + (streets - 1) * spacing
    out = [
        f"# longroute.yaml -- a long route with little revisiting: {streets} parallel streets of",
        f"# {length / 1000:.1f} km, {spacing:.0f} m apart, driven one after the other as a serpentine (about",
        f"# {path_m / 1000:.0f} km), buildings, trees, foliage and parked cars on both sides; RTK GPS at the",
        f"# entry, every {ROUTE_GPS_EVERY_M / 1000:.0f} km (20 m windows) and at the exit. For the mapper on long",
        "# drives (issue 11): tools/scripts/scaling.py --route-km 100 makes a longer one.",
        "#",
        "#   build/bin/simulate --world config/worlds/longroute.yaml --out DIR [--seed N]",
        "#",
        "# Frames: x east, y north, metres from `origin`.",
        generated_by(f"longroute --km {km:g}").rstrip("\n"),
        "",
        "name: longroute",
        "",
        "# A realistic place (Xuhui, Shanghai); the streets are synthetic.",
        "origin: {latitude_deg: 31.2060, longitude_deg: 121.4420, altitude_m: 14.0}",
        "",
        SENSORS.rstrip("\n"),
        "",
        "# The localization drive: the first street only, on another line.",
        "drives:",
        "  map:",
        "    start_time_s: 100.0",
        "    laser_rate_hz: 3.0",
        "    gps_entry_m: 20.0",
        "    gps_exit_m: 20.0",
        f"    gps_every_m: {num(ROUTE_GPS_EVERY_M)}",
        "    gps_window_m: 20.0",
        "    speed_profile: [[0, 3.0], [40, 4.5]]",
        "    path:",
        f"      waypoints: {pts(waypoints)}",
        "      corner_radius_m: 20.0",
        "      lateral_offset_m: -1.75",
        "      wave: {amplitude_m: 1.2, wavelength_m: 90.0, phase_deg: 0.0}",
        "  loc:",
        "    start_time_s: 100.0",
        "    laser_rate_hz: 5.0",
        "    gps_entry_m: 20.0",
        "    gps_exit_m: 0.0",
        "    speed_profile: [[0, 3.0], [50, 4.0]]",
        "    path:",
        f"      waypoints: {pts([(-40.0, 0.0), (length - 40.0, 0.0)])}",
        "      lateral_offset_m: -1.0",
        "      wave: {amplitude_m: 1.5, wavelength_m: 110.0, phase_deg: 90.0}",
        "",
    ]
    geo.write(out)
    return "\n".join(out) + "\n"


# --------------------------------------------------------------------------- street movers


def offset_polyline(waypoints, radius, offset, step=0.25):
    """Dense points of a path as sim::Path draws it (corners rounded by arcs of
    `radius`, then `offset` to the left), with their arc lengths."""
    base = [waypoints[0]]
    heading = []
    for i in range(1, len(waypoints) - 1):
        p0, p1, p2 = waypoints[i - 1], waypoints[i], waypoints[i + 1]
        h0 = math.atan2(p1[1] - p0[1], p1[0] - p0[0])
        h1 = math.atan2(p2[1] - p1[1], p2[0] - p1[0])
        alpha = (h1 - h0 + math.pi) % (2 * math.pi) - math.pi
        t = radius * math.tan(abs(alpha) / 2)
        a = (p1[0] - t * math.cos(h0), p1[1] - t * math.sin(h0))
        base.append(a)
        sign = 1 if alpha > 0 else -1
        c = (a[0] - sign * radius * math.sin(h0), a[1] + sign * radius * math.cos(h0))
        for k in range(1, 41):
            h = h0 + alpha * k / 40
            base.append((c[0] + sign * radius * math.sin(h), c[1] - sign * radius * math.cos(h)))
    base.append(waypoints[-1])
    dense = []
    for (x0, y0), (x1, y1) in zip(base, base[1:]):
        n = max(1, int(math.hypot(x1 - x0, y1 - y0) / step))
        h = math.atan2(y1 - y0, x1 - x0)
        for k in range(n):
            f = k / n
            dense.append((x0 + f * (x1 - x0) - offset * math.sin(h), y0 + f * (y1 - y0) + offset * math.cos(h), h))
    dense.append((base[-1][0] - offset * math.sin(h), base[-1][1] + offset * math.cos(h), h))
    s = [0.0]
    for (x0, y0, _), (x1, y1, _) in zip(dense, dense[1:]):
        s.append(s[-1] + math.hypot(x1 - x0, y1 - y0))
    return dense, s


class MoverSketch:
    """A mover as the world file gives it, with an approximate pose(t) for the checks."""

    def __init__(self, shape, waypoints, speed, start, repeat, radius=20.0, offset=0.0, comment=None):
        self.shape, self.waypoints, self.speed, self.start, self.repeat = shape, waypoints, speed, start, repeat
        self.radius, self.offset, self.comment = radius, offset, comment
        self.dense, self.s = offset_polyline(waypoints, radius, offset)

    def pose(self, t):
        tau = t - self.start
        if tau < 0:
            return None
        one_way = self.s[-1] / self.speed
        if self.repeat == "once" and tau > one_way:
            return None
        if self.repeat == "back_and_forth":
            phase = tau % (2 * one_way)
            tau = phase if phase <= one_way else 2 * one_way - phase
        d = min(tau * self.speed, self.s[-1])
        lo, hi = 0, len(self.s) - 1
        while hi - lo > 1:
            mid = (lo + hi) // 2
            lo, hi = (mid, hi) if self.s[mid] <= d else (lo, mid)
        return self.dense[lo]

    def clearance(self, x, y, h, px, py):
        """Distance from point (px, py) to the mover's shape at pose (x, y, h)."""
        if self.shape == "circle":
            return math.hypot(px - x, py - y) - 0.3
        c, s = math.cos(h), math.sin(h)
        u, v = c * (px - x) + s * (py - y), -s * (px - x) + c * (py - y)
        du, dv = max(abs(u) - 2.25, 0.0), max(abs(v) - 0.9, 0.0)
        return math.hypot(du, dv) if (du > 0 or dv > 0) else -min(2.25 - abs(u), 0.9 - abs(v))

    def reach(self):
        return 0.3 if self.shape == "circle" else math.hypot(2.25, 0.9)

    def yaml(self):
        size = "shape: circle, radius_m: 0.3" if self.shape == "circle" else "shape: box, length_m: 4.5, width_m: 1.8"
        path = f"waypoints: {pts(self.waypoints)}"
        if len(self.waypoints) > 2:
            path += f", corner_radius_m: {num(self.radius)}"
        if self.offset:
            path += f", lateral_offset_m: {num(self.offset)}"
        return (f"  - {{{size}, path: {{{path}}}, speed_profile: [[0, {num(self.speed)}]], "
                f"start_time_s: {num(self.start)}, repeat: {self.repeat}}}")


def segment_distance(p, a, b):
    ax, ay = b[0] - a[0], b[1] - a[1]
    L2 = ax * ax + ay * ay
    f = 0.0 if L2 == 0 else max(0.0, min(1.0, ((p[0] - a[0]) * ax + (p[1] - a[1]) * ay) / L2))
    return math.hypot(p[0] - a[0] - f * ax, p[1] - a[1] - f * ay)


class StreetChecks:
    def __init__(self, street_yaml, map_gt, loc_gt):
        import yaml  # PyYAML: only this part of the script needs it
        with open(street_yaml) as f:
            world = yaml.safe_load(f)
        g = world["geometry"]
        self.segments = []
        for p in g["polygons"]:
            q = p["points"]
            self.segments += list(zip(q, q[1:]))
            if p.get("closed", True):
                self.segments.append((q[-1], q[0]))
        self.trunks = [(c["center"], c["radius_m"]) for c in g["circles"]]
        self.drives = [self.read_tum(map_gt), self.read_tum(loc_gt)]

    @staticmethod
    def read_tum(path):
        out = []
        with open(path) as f:
            for line in f:
                v = line.split()
                if len(v) == 8:
                    out.append((float(v[0]), float(v[1]), float(v[2])))
        return out

    def static_clear(self, mover, margin=0.15):
        """The mover's whole path keeps clear of walls, buildings, parked cars, trunks."""
        for x, y, h in mover.dense[::4]:
            near = [(a, b) for a, b in self.segments
                    if min(a[0], b[0]) - 6 < x < max(a[0], b[0]) + 6 and min(a[1], b[1]) - 6 < y < max(a[1], b[1]) + 6]
            for a, b in near:
                if mover.shape == "circle":
                    if segment_distance((x, y), a, b) < 0.3 + margin:
                        return False
                else:
                    for k in range(11):  # sample the segment against the box
                        f = k / 10
                        px, py = a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1])
                        if mover.clearance(x, y, h, px, py) < margin:
                            return False
            for c, r in self.trunks:
                if math.hypot(x - c[0], y - c[1]) < r + mover.reach() + margin:
                    return False
        return True

    def vehicle_clear(self, mover, margin):
        """At every scan of both drives the vehicle (its laser origin) is outside the
        mover by more than margin."""
        for drive in self.drives:
            for t, x, y in drive:
                pose = mover.pose(t)
                if pose and mover.clearance(pose[0], pose[1], pose[2], x, y) < margin:
                    return False
        return True

    def drive_time(self, drive, x_at):
        """First time the drive passes x = x_at."""
        for t, x, y in self.drives[drive]:
            if x >= x_at:
                return t
        return self.drives[drive][-1][0]


STREET_FRAMES = ((Frame((0.0, 0.0), (380.0, 0.0)), (-35.0, 330.0)),
                 (Frame((380.0, 0.0), (700.0, 90.0)), (70.0, 260.0)),
                 (Frame((700.0, 90.0), (1000.0, 90.0)), (50.0, 330.0)))


def street_movers(street_yaml, map_gt, loc_gt):
    rng = random.Random(5004)
    chk = StreetChecks(street_yaml, map_gt, loc_gt)
    walkers, crossers, cars = [], [], []
    while len(walkers) < 28:  # sidewalks: back and forth along 30-80 m
        frame, (a_lo, a_hi) = STREET_FRAMES[rng.randrange(3)]
        d = rng.choice((8.4, 10.4, -8.4, -10.4))
        length = rng.uniform(30.0, 80.0)
        a0 = rng.uniform(a_lo, a_hi - length)
        ends = [frame.at(a0, d), frame.at(a0 + length, d)]
        if rng.random() < 0.5:
            ends.reverse()
        m = MoverSketch("circle", ends, rng.uniform(1.0, 1.5), rng.uniform(0.0, 50.0), "back_and_forth")
        if chk.static_clear(m) and chk.vehicle_clear(m, 1.0):
            walkers.append(m)
    while len(crossers) < 4:  # across the street, once, ahead of the mapping vehicle
        frame, (a_lo, a_hi) = STREET_FRAMES[rng.randrange(3)]
        a = rng.uniform(a_lo + 10.0, a_hi - 10.0)
        ends = [frame.at(a, -10.4), frame.at(a, 10.4)]
        if rng.random() < 0.5:
            ends.reverse()
        x_seen = frame.at(a - 45.0, 0.0)[0]
        start = chk.drive_time(0, x_seen) + rng.uniform(-4.0, 4.0)
        m = MoverSketch("circle", ends, rng.uniform(1.1, 1.4), start, "once")
        if chk.static_clear(m) and chk.vehicle_clear(m, 1.5):
            crossers.append(m)
    westbound = [(1150.0, 90.0), (700.0, 90.0), (380.0, 0.0), (-150.0, 0.0)]
    while len(cars) < 9:  # oncoming traffic in the north lane, every ~40 s
        start = 40.0 + 40.0 * len(cars) + rng.uniform(-8.0, 8.0)
        m = MoverSketch("box", westbound, rng.uniform(8.0, 12.0), start, "once", radius=80.0, offset=-1.9)
        if chk.vehicle_clear(m, 0.4) and chk.static_clear(m):
            cars.append(m)
    cross = []
    for bend, heading in (((380.0, 0.0), math.radians(97.86)), ((700.0, 90.0), math.radians(97.86))):
        for direction in (1, -1):
            while True:
                c, s = direction * math.cos(heading), direction * math.sin(heading)
                ends = [(bend[0] - 80.0 * c, bend[1] - 80.0 * s), (bend[0] + 80.0 * c, bend[1] + 80.0 * s)]
                speed = rng.uniform(7.0, 10.0)
                t_cross = chk.drive_time(0, bend[0] - 40.0 + rng.uniform(-15.0, 10.0))
                m = MoverSketch("box", ends, speed, t_cross - 80.0 / speed, "once", offset=-1.9)
                if chk.vehicle_clear(m, 1.0) and chk.static_clear(m):
                    cross.append(m)
                    break
    out = [
        "# street-movers.yaml -- the street of street.yaml with people and traffic: 28",
        "# pedestrians walking up and down the sidewalks, 4 crossing the street ahead of the",
        "# mapping vehicle, 9 oncoming cars in the north lane and 4 cars crossing at the two",
        "# bends. The static world and both drives are street.yaml's (`base:`), so the static",
        "# and the moving street differ only where a mover hides what is behind it: every",
        "# other beam gets the same noise (for the check 'with moving objects, map and",
        "# localization error no worse than 1.5 x the static figure').",
        "#",
        "#   build/bin/simulate --world config/worlds/street-movers.yaml --out DIR [--seed N]",
        "#",
        "# Movers are seen by the laser at each scan's timestamp and nowhere else: not in the",
        "# ground truth, not in any map of the static world. Each mover: shape circle",
        "# (radius_m, default 0.3; speed default 1.2 m/s) or box (length_m 4.5 x width_m 1.8,",
        "# along its heading; speed default 8 m/s); path: waypoints, closed, corner_radius_m,",
        "# lateral_offset_m (no wave); speed_profile as for a drive; start_time_s (log time it",
        "# sets off from its path's start; before that it is not there); repeat: once (it",
        "# leaves at the end; the default), back_and_forth (turns round at each end, forever)",
        "# or loop (closed paths: round and round).",
        "# Generated by tools/simulate/make_worlds.py street-movers (fixed seed), which times",
        "# the crossings from the street's ground truth so that no mover meets the vehicle and",
        "# keeps every mover clear of walls, parked cars and trunks.",
        "",
        "base: street.yaml",
        "name: street-movers",
        "",
        "movers:",
        "  # Pedestrians on the sidewalks (between the parked cars and the trees at 8.4 m from",
        "  # the centre line, between the trees and the hedges at 10.4 m), back and forth.",
    ]
    out += [m.yaml() for m in walkers]
    out.append("  # Pedestrians crossing the street once, ahead of the mapping vehicle.")
    out += [m.yaml() for m in crossers]
    out.append("  # Oncoming cars, westbound in the north lane, 8-12 m/s, from beyond the east end to")
    out.append("  # beyond the west end.")
    out += [m.yaml() for m in cars]
    out.append("  # Cars on the cross streets at the two bends, one each way, timed to cross ahead.")
    out += [m.yaml() for m in cross]
    return "\n".join(out) + "\n"


# --------------------------------------------------------------------------- main


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("world", choices=["tunnel", "carpark", "cityloop", "longroute", "street-movers"])
    ap.add_argument("--km", type=float, default=10.0, help="length of the long route (longroute)")
    ap.add_argument("--street", help="street.yaml (street-movers)")
    ap.add_argument("--map-gt", help="street-map.gt.tum (street-movers)")
    ap.add_argument("--loc-gt", help="street-loc.gt.tum (street-movers)")
    a = ap.parse_args()
    if a.world == "street-movers":
        if not (a.street and a.map_gt and a.loc_gt):
            ap.error("street-movers needs --street, --map-gt and --loc-gt")
        sys.stdout.write(street_movers(a.street, a.map_gt, a.loc_gt))
    elif a.world == "longroute":
        sys.stdout.write(longroute(a.km))
    else:
        sys.stdout.write({"tunnel": tunnel, "carpark": carpark, "cityloop": cityloop}[a.world]())


if __name__ == "__main__":
    main()
