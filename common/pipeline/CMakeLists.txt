# pipeline/: glue shared by the programs, where I/O meets the algorithms.
file(GLOB pipeline_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
umbra_add_stage(pipeline SOURCES ${pipeline_sources}
  DEPS umbra_io umbra_config umbra_geo umbra_scan umbra_registration umbra_mapping umbra_viz)
