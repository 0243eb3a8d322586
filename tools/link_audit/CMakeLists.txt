umbra_add_program(link_audit SOURCES main.cpp DEPS umbra_mapper_app umbra_mapping umbra_io umbra_app)
target_include_directories(link_audit PRIVATE ${PROJECT_SOURCE_DIR})
