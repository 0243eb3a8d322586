# One GoogleTest executable per stage: tests/<stage>/*_test.cpp -> <stage>_tests.
# Real-data tests read ../shared/datasets (see UMBRA_DATASETS) and skip with a
# message when it is absent.
find_package(GTest REQUIRED)
include(GoogleTest)

set(UMBRA_DATASETS "${PROJECT_SOURCE_DIR}/../shared/datasets" CACHE PATH
    "Folder of the real benchmark drives (read only; tests skip without it)")

# umbra_add_test_suite(STAGE DEPS ... [LABELS ...])
function(umbra_add_test_suite stage)
  cmake_parse_arguments(ARG "" "" "DEPS;LABELS;PROGRAMS" ${ARGN})
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${stage}/*_test.cpp)
  if(NOT srcs)
    return()
  endif()
  add_executable(${stage}_tests ${srcs})
  target_include_directories(${stage}_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${stage}_tests PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main
                        umbra_warnings umbra_sanitize)
  target_compile_definitions(${stage}_tests PRIVATE
    UMBRA_DATASETS="${UMBRA_DATASETS}"
    UMBRA_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    UMBRA_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
  foreach(program ${ARG_PROGRAMS})
    if(TARGET ${program})
      add_dependencies(${stage}_tests ${program})
    endif()
  endforeach()
  gtest_discover_tests(${stage}_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${stage};${ARG_LABELS}")
endfunction()

umbra_add_test_suite(core DEPS umbra_core)
umbra_add_test_suite(config DEPS umbra_config umbra_app)

add_test(NAME layering COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/layering_check.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(layering PROPERTIES LABELS "layout")

# Each later stage registers its suite here as it appears.
include(${CMAKE_CURRENT_SOURCE_DIR}/suites.cmake OPTIONAL)
