umbra_add_program(scan_cost SOURCES main.cpp network_start.cpp DEPS umbra_io umbra_geo umbra_optimization umbra_eval)
