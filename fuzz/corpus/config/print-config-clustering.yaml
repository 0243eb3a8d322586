clustering:
  # adaptive breakpoint: shallowest incidence angle still seen as one surface [deg] ([1.0, 89.0])
  grazing_angle_deg: 10.0
  # range noise sigma of the laser (breakpoint adds 3 sigma) [m] ([0.0, 1.0])
  range_noise_m: 0.03
  # consecutive points closer than this never split a cluster [m] ([0.0, 10.0])
  min_break_distance_m: 0.1
  # a longer run of beams without return always splits a cluster [beams] ([0.0, 100.0])
  max_missing_beams: 2
  # clusters with fewer points are removed (paper: 5) [points] ([1.0, 1000.0])
  min_points: 5
