umbra_add_stage(filter
  SOURCES motion_model.cpp chi_square.cpp ukf.cpp odometry_calibration.cpp pose_measurement.cpp calibrated_ukf.cpp
  DEPS umbra_core)
