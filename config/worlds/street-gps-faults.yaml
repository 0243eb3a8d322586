# street-gps-faults.yaml -- the street of street.yaml with a GPS receiver that lies: a
# multipath jump in the mapping drive's entry window and another in its exit window
# (the position off by tens of metres while the fix still says "RTK fixed", 12
# satellites, HDOP 0.8), and a stretch of float fixes in the middle of the street. The
# world and both drives are street.yaml's (`base:`); only the mapping drive's GPS
# lines differ, and only at the faulted fixes: the faults draw from their own noise
# stream, so every other fix and every scan is the same as in street.yaml at that seed.
#
#   build/bin/simulate --world config/worlds/street-gps-faults.yaml --out DIR [--seed N]
#
# A drive's gps_faults: a list, each with
#   kind:   float | multipath | dropout
#   when, exactly one of:
#     fixes: [i, ...]        fix indices, 0 the first, negative from the end (-1 the last)
#     from_m / to_m          arc length along the path, inclusive; negative: back from the
#                            end (from_m: -15 is the last 15 m); from_m defaults to 0, to_m
#                            to the end
#     from_s / to_s          the same in seconds since the first scan
#   float:     quality (default 5, [1, 8]), satellites (9), hdop (1.6), sigma_horizontal_m
#              (0.3, per axis), sigma_vertical_m (0.6): the reported codes and the noise,
#              which replaces the nominal noise of those fixes
#   multipath: offset_m (required, [1, 1000]), direction_deg (0 east, counter-clockwise;
#              left out: drawn once per fault from the seed); the fix reports the good
#              fix's quality, satellites and HDOP (gps.fix), with the nominal noise on top
#   dropout:   no fix (quality 0, as gps.blocked), e.g. over the whole exit window
# When faults overlap the last one in the list decides. A fault may cover fixes outside
# the GPS windows too (a float fix where the nominal receiver has none).

base: street.yaml
name: street-gps-faults

drives:
  map:
    gps_faults:
      # The fourth fix of the entry window (s about 7 m) jumps 25 m in a direction
      # drawn from the seed.
      - {kind: multipath, fixes: [3], offset_m: 25.0}
      # The third fix from the end (in the exit window) jumps 35 m to the north-west.
      - {kind: multipath, fixes: [-3], offset_m: 35.0, direction_deg: 135.0}
      # Float fixes where the street opens up after the first bend (s 480-540 m).
      - {kind: float, from_m: 480.0, to_m: 540.0, sigma_horizontal_m: 0.4, hdop: 1.4}
