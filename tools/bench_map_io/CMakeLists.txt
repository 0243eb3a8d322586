umbra_add_program(bench_map_io SOURCES main.cpp DEPS umbra_io umbra_app umbra_scan)
