optimizer:
  # Lu-Milios re-linearisation rounds at most [count] ([1.0, 100.0])
  max_rounds: 10
  # converged when no pose moves more than this in a round ... [m] ([1e-12, 1.0])
  convergence_translation_m: 1e-06
  # ... nor turns more than this [rad] ([1e-14, 1.0])
  convergence_heading_rad: 1e-08
  # marginal covariance of every map frame (true | false)
  compute_covariances: true
