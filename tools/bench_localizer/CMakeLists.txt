# bench_localizer: helpers of tools/scripts/bench_localizer.sh (map with a hole, start
# poses off the ground truth, recovery scores).
umbra_add_program(bench_localizer SOURCES main.cpp crop.cpp start.cpp recovery.cpp
  DEPS umbra_io umbra_app umbra_geo umbra_localization)
