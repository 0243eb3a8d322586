umbra_add_stage(filter SOURCES motion_model.cpp ukf.cpp DEPS umbra_core)
