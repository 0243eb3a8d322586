icp:
  max_iterations: 1e9
  gate_sigmas: nan
  metric: [point_to_line]
network:
  sequential:
    long_gaps: [0, x]
