umbra_add_program(line_audit SOURCES main.cpp DEPS umbra_mapper_app umbra_optimization umbra_eval umbra_io umbra_app)
target_include_directories(line_audit PRIVATE ${PROJECT_SOURCE_DIR})
