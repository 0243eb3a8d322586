umbra_add_stage(mapping SOURCES keyframes.cpp drives.cpp motion_prior.cpp gps_anchor.cpp gps_report.cpp registration_agreement.cpp loop_candidates.cpp
  network.cpp front_end.cpp place_grid.cpp frame_budget.cpp loop_closer.cpp map_builder.cpp placement.cpp
  solve_policy.cpp covariance_calibration.cpp covariance_calibration_sandwich.cpp
  self_check.cpp
  DEPS umbra_core umbra_registration umbra_optimization umbra_filter umbra_eval)
