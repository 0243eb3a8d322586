umbra_add_stage(localization
  SOURCES frame_index.cpp map_cloud.cpp search_grid.cpp map_matcher.cpp recovery.cpp submap.cpp tracking_search.cpp heading_search.cpp map_wide_search.cpp place_descriptor.cpp initialization.cpp process_model.cpp localizer.cpp comparison.cpp
  DEPS umbra_core umbra_registration umbra_filter umbra_scan umbra_eval)
