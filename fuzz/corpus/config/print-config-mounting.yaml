mounting:
  # laser position ahead of the robot origin (log PARAM lines win) [m] ([-20.0, 20.0])
  laser_x_m: 0.0
  # laser position left of the robot origin [m] ([-20.0, 20.0])
  laser_y_m: 0.0
  # laser yaw relative to the robot [rad] ([-3.15, 3.15])
  laser_heading_rad: 0.0
