umbra_add_program(scan_cost SOURCES main.cpp DEPS umbra_io umbra_optimization umbra_eval)
