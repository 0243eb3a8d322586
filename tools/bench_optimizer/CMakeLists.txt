umbra_add_program(bench_optimizer SOURCES main.cpp DEPS umbra_optimization umbra_app)
