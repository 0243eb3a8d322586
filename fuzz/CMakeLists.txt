# libFuzzer targets (clang only, -DUMBRA_FUZZ=ON): the CARMEN parser, the YAML
# configuration loader and the map decoder. With UMBRA_FUZZ every umbra library is
# built with AddressSanitizer, UBSan and libFuzzer's coverage (umbra_sanitize,
# cmake/UmbraHelpers.cmake). Build and run them with tools/scripts/fuzz.sh.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "UMBRA_FUZZ needs clang: configure with CC=clang CXX=clang++ (tools/scripts/fuzz.sh)")
endif()

# umbra_add_fuzzer(NAME DEPS ...): fuzz/NAME.cpp with LLVMFuzzerTestOneInput -> bin/NAME.
function(umbra_add_fuzzer name)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  add_executable(${name} ${name}.cpp)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} umbra_warnings umbra_sanitize)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

umbra_add_fuzzer(fuzz_carmen DEPS umbra_io)
umbra_add_fuzzer(fuzz_config DEPS umbra_mapper_app umbra_config)
umbra_add_fuzzer(fuzz_map DEPS umbra_io ZLIB::ZLIB)

# Writes fuzz/corpus/map (committed); not a fuzzer.
add_executable(make_map_seeds make_map_seeds.cpp)
target_include_directories(make_map_seeds PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(make_map_seeds PRIVATE umbra_io ZLIB::ZLIB umbra_warnings umbra_sanitize)
