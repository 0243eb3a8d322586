umbra_add_stage(config SOURCES param_set.cpp bind_scan.cpp bind_estimation.cpp bind_localization.cpp
  DEPS umbra_io umbra_scan umbra_registration umbra_filter umbra_geo umbra_mapping umbra_optimization umbra_localization
  PRIVATE_DEPS umbra::yaml)
