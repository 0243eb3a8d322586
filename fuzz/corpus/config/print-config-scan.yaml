scan:
  # thin clusters so kept points are at least this far apart (0 = keep all) [m] ([0.0, 10.0])
  min_point_spacing_m: 0.0
