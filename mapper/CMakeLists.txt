add_library(umbra_mapper_app STATIC mapper_app.cpp mapper_config.cpp frame_collector.cpp map_assembly.cpp summary.cpp
  drive_set.cpp map_update.cpp log_feed.cpp)
target_include_directories(umbra_mapper_app PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(umbra_mapper_app PUBLIC umbra_pipeline umbra_app umbra_mapping umbra_io umbra_io_rosbag umbra_config
                      PRIVATE umbra_warnings umbra_sanitize)
umbra_add_program(mapper SOURCES main.cpp DEPS umbra_mapper_app)
