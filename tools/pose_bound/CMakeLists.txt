umbra_add_program(pose_bound SOURCES main.cpp DEPS umbra_sim umbra_io umbra_app umbra_geo)
