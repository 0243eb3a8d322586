gps:
  # weakest GGA fix quality accepted (rtk_fixed | rtk_float | dgps | gps)
  weakest_quality: rtk_float
  # fixes with a larger HDOP are not used ([0.1, 100.0])
  max_hdop: 2.0
  # fixes with fewer satellites are not used [count] ([0.0, 64.0])
  min_satellites: 5
  # 1-sigma horizontal error of an RTK fixed fix [m] ([1e-04, 100.0])
  sigma_rtk_fixed_m: 0.02
  # ... of an RTK float fix [m] ([1e-04, 100.0])
  sigma_rtk_float_m: 0.3
  # ... of a DGPS fix [m] ([1e-04, 100.0])
  sigma_dgps_m: 0.8
  # ... of a plain GPS fix [m] ([1e-04, 1000.0])
  sigma_gps_m: 3.0
  # fixes: each fix constrains a frame's position; poses: entry and exit window poses anchor their frames; paper: entry pose anchors, eq. (3)-(4) ties the exit to it (fixes | poses | paper)
  mode: fixes
  # GPS antenna position in the robot frame [x forward, y left] [m] (2 numbers [x, y])
  antenna_in_robot_m: [0.0, 0.0]
  # a fix farther in time from every map frame is not used [s] ([0.0, 60.0])
  max_time_to_frame_s: 2.5
  # fixes further apart start a new GPS window [s] ([0.0, 1e+06])
  window_gap_s: 20.0
  # a window must span this much travel to give a heading [m] ([0.0, 1000.0])
  min_window_extent_m: 2.0
  # fixes farther than this from their window's rigid fit to the odometry track are multipath [sigma] ([1.0, 1000.0])
  outlier_sigmas: 5.0
  # ... and farther than this [m] ([0.0, 1000.0])
  min_outlier_m: 0.5
  # Cauchy kernel on the GPS constraints [sigma] ([0.01, 1000.0])
  robust_scale: 10.0
