frames:
  # a new map frame after this much travel ... [m] ([0.0, 100.0])
  min_travel_m: 1.0
  # ... or this much turn [deg] ([0.0, 360.0])
  min_turn_deg: 10.0
  # scans with fewer preprocessed points are skipped [points] ([3.0, 1e+05])
  min_points: 30
