umbra_add_program(bench_icp SOURCES main.cpp pcl_nn.cpp
  DEPS umbra_pipeline umbra_registration umbra_mapping umbra_scan umbra_io umbra_app umbra::pcl)
target_include_directories(bench_icp PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(bench_icp PRIVATE UMBRA_DEFAULT_DATASETS="${PROJECT_SOURCE_DIR}/../shared/datasets")
