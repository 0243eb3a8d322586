umbra_add_stage(filter SOURCES motion_model.cpp DEPS umbra_core)
