icp:
  # error metric: the paper's point_to_point closed form, or point_to_line (point_to_point | point_to_line)
  metric: point_to_line
  # more iterations than this: untrusted (paper: 30) [count] ([1.0, 1000.0])
  max_iterations: 30
  # fewer final correspondences: untrusted (paper: 25) [count] ([3.0, 1e+05])
  min_correspondences: 25
  # correspondence gate and prediction trust test, in sigmas of the prediction [sigma] ([0.5, 20.0])
  gate_sigmas: 3.0
  # smallest correspondence search radius [m] ([0.0, 100.0])
  min_gate_m: 0.25
  # largest correspondence search radius [m] ([0.01, 100.0])
  max_gate_m: 5.0
  # corresponding points' normals must agree within this [deg] ([0.0, 180.0])
  max_normal_angle_deg: 45.0
  # use the paper's M-estimator weights (else all weights 1) (true | false)
  m_estimator: true
  # converged when an iteration moves less than this ... [m] ([1e-09, 1.0])
  convergence_translation_m: 1e-04
  # ... and turns less than this [rad] ([1e-10, 1.0])
  convergence_rotation_rad: 1e-05
  # ... or when a step is shorter than this fraction of the estimate's own sigma [sigma] ([0.0, 1.0])
  convergence_sigma_fraction: 0.01
  # directions with less than this share of the strongest information are unconstrained ([0.0, 1.0])
  degeneracy_ratio: 0.002
  # multiplies the estimated covariance ([0.001, 1e+06])
  covariance_scale: 1.0
  # covariance floor, translation [m] ([0.0, 10.0])
  min_sigma_translation_m: 0.005
  # covariance floor, rotation [rad] ([0.0, 1.0])
  min_sigma_rotation_rad: 5e-04
  # sigma reported along an unconstrained direction [m] ([0.01, 1e+06])
  unconstrained_sigma_m: 100.0
  # final pairs closer than this count as inliers (match verification) [m] ([0.0, 100.0])
  inlier_distance_m: 0.15
