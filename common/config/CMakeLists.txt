umbra_add_stage(config SOURCES param_set.cpp DEPS umbra_io PRIVATE_DEPS umbra::yaml)
