cmake_minimum_required(VERSION 3.22)
# C is needed: PCL's config pulls VTK, which wants MPI's C target.
project(umbra VERSION 0.1.0 LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(UMBRA_WERROR "Treat compiler warnings as errors" OFF)
option(UMBRA_BUILD_TESTS "Build the test suite" ON)
option(UMBRA_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(UMBRA_FUZZ "Build libFuzzer targets (needs clang)" OFF)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake /usr/share/cmake/geographiclib)

include(UmbraHelpers)
include(UmbraDependencies)

add_subdirectory(common)
add_subdirectory(mapper)
add_subdirectory(localizer)
add_subdirectory(tools)
if(UMBRA_FUZZ)
  add_subdirectory(fuzz)
endif()

if(UMBRA_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
