umbra_add_stage(core SOURCES pose2.cpp)
