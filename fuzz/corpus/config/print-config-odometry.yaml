odometry:
  # odometry translation error (1 sigma) per metre travelled [m/m] ([0.0, 10.0])
  translation_sigma_per_m: 0.03
  # odometry heading error per radian turned [rad/rad] ([0.0, 10.0])
  rotation_sigma_per_rad: 0.05
  # odometry heading error per metre travelled [rad/m] ([0.0, 10.0])
  rotation_sigma_per_m: 0.005
  # floor per increment [m] ([0.0, 10.0])
  min_translation_sigma_m: 0.01
  # floor per increment [rad] ([0.0, 1.0])
  min_rotation_sigma_rad: 0.002
  # scans and fixes farther in time from any odometry message are dropped [s] ([0.0, 3600.0])
  max_gap_s: 5.0
