umbra_add_stage(eval SOURCES association.cpp rigid_fit.cpp metrics.cpp DEPS umbra_core)
