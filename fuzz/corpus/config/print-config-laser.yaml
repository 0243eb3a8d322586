laser:
  # returns closer than this are the vehicle itself or noise [m] ([0.0, 10.0])
  min_range_m: 0.1
  # returns at or beyond min(this, the scan's max range) mean no return [m] ([0.5, 1000.0])
  max_range_m: 80.0
