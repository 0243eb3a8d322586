umbra_add_program(map_figures SOURCES main.cpp figures.cpp DEPS umbra_io umbra_geo umbra_viz umbra_app)
target_include_directories(map_figures PRIVATE ${PROJECT_SOURCE_DIR})
