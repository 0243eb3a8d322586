# Test suites per stage; a suite without sources is skipped.
# PROGRAMS: executables a suite runs end to end (built before it).
umbra_add_test_suite(geo DEPS umbra_geo)
umbra_add_test_suite(io DEPS umbra_io umbra_geo)
umbra_add_test_suite(sim DEPS umbra_sim umbra_io PROGRAMS simulate)
umbra_add_test_suite(eval DEPS umbra_eval umbra_viz umbra_io PROGRAMS evaluate)
umbra_add_test_suite(optimization DEPS umbra_optimization)
umbra_add_test_suite(scan DEPS umbra_scan)
umbra_add_test_suite(registration DEPS umbra_registration umbra_scan)
umbra_add_test_suite(mapio DEPS umbra_io umbra::pcl_io PROGRAMS umbra-map)
umbra_add_test_suite(filter DEPS umbra_filter)
umbra_add_test_suite(localization DEPS umbra_localization umbra_scan umbra_io PROGRAMS localizer mapper)
umbra_add_test_suite(mapping DEPS umbra_mapping umbra_scan)
umbra_add_test_suite(faults DEPS umbra_io umbra_sim umbra_geo LABELS faults PROGRAMS mapper localizer simulate umbra-map evaluate)
