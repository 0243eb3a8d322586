# Project-wide build helpers.

add_library(umbra_warnings INTERFACE)
target_compile_options(umbra_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wcast-align
  -Woverloaded-virtual -Wnull-dereference -Wdouble-promotion -Wformat=2
  $<$<BOOL:${UMBRA_WERROR}>:-Werror>)

add_library(umbra_sanitize INTERFACE)
if(UMBRA_SANITIZE OR UMBRA_FUZZ)
  target_compile_options(umbra_sanitize INTERFACE
    -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  target_link_options(umbra_sanitize INTERFACE -fsanitize=address,undefined)
endif()
if(UMBRA_FUZZ)
  # libFuzzer's coverage in every library the fuzz targets link (fuzz/CMakeLists.txt).
  target_compile_options(umbra_sanitize INTERFACE -fsanitize=fuzzer-no-link)
endif()

# umbra_add_stage(NAME SOURCES ... [DEPS ...] [PRIVATE_DEPS ...])
# One static library per data-flow stage under common/NAME, target umbra_NAME.
# Headers are included as "NAME/header.hpp" (include root: common/).
function(umbra_add_stage name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(umbra_${name} STATIC ${ARG_SOURCES})
  target_include_directories(umbra_${name} PUBLIC ${PROJECT_SOURCE_DIR}/common)
  target_link_libraries(umbra_${name}
    PUBLIC Eigen3::Eigen ${ARG_DEPS}
    PRIVATE umbra_warnings umbra_sanitize ${ARG_PRIVATE_DEPS})
  set_target_properties(umbra_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()

# umbra_add_program(NAME SOURCES ... DEPS ...): an executable in build/bin.
function(umbra_add_program name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} umbra_warnings umbra_sanitize)
endfunction()
