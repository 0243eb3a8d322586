umbra_add_program(bench_read_log SOURCES main.cpp DEPS umbra_io umbra_app)
