# System packages only (Debian 12). Every third-party include is SYSTEM so that
# -Werror judges only our code.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(ZLIB REQUIRED)
find_package(GeographicLib REQUIRED)
find_package(CHOLMOD REQUIRED)
find_package(Threads REQUIRED)
# PCL: only the components we use, so VTK and friends stay out of our link lines.
find_package(PCL 1.10 REQUIRED COMPONENTS common kdtree search io sample_consensus filters)

if(NOT TARGET umbra::geographiclib)
  add_library(umbra::geographiclib INTERFACE IMPORTED)
  set_target_properties(umbra::geographiclib PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${GeographicLib_INCLUDE_DIRS}"
    INTERFACE_SYSTEM_INCLUDE_DIRECTORIES "${GeographicLib_INCLUDE_DIRS}"
    INTERFACE_LINK_LIBRARIES "${GeographicLib_LIBRARIES}")
endif()

# Two narrow PCL targets: search structures / filters / sample consensus for the
# algorithms, and PCD I/O (which drags VTK into the link) for the exporters only.
if(NOT TARGET umbra::pcl)
  add_library(umbra::pcl INTERFACE IMPORTED)
  set_target_properties(umbra::pcl PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${PCL_INCLUDE_DIRS}"
    INTERFACE_SYSTEM_INCLUDE_DIRECTORIES "${PCL_INCLUDE_DIRS}"
    INTERFACE_LINK_LIBRARIES "${PCL_COMMON_LIBRARIES};${PCL_KDTREE_LIBRARIES};${PCL_SEARCH_LIBRARIES};${PCL_SAMPLE_CONSENSUS_LIBRARIES};${PCL_FILTERS_LIBRARIES}"
    INTERFACE_COMPILE_OPTIONS "${PCL_DEFINITIONS}")  # "-DX" flags, not bare macro names
  add_library(umbra::pcl_io INTERFACE IMPORTED)
  set_target_properties(umbra::pcl_io PROPERTIES
    INTERFACE_LINK_LIBRARIES "umbra::pcl;${PCL_IO_LIBRARIES}")
endif()

# yaml-cpp 0.7's target does not mark its headers SYSTEM.
if(TARGET yaml-cpp AND NOT TARGET umbra::yaml)
  add_library(umbra::yaml INTERFACE IMPORTED)
  get_target_property(_yaml_inc yaml-cpp INTERFACE_INCLUDE_DIRECTORIES)
  if(NOT _yaml_inc)
    set(_yaml_inc "${YAML_CPP_INCLUDE_DIR}")
  endif()
  set_target_properties(umbra::yaml PROPERTIES
    INTERFACE_SYSTEM_INCLUDE_DIRECTORIES "${_yaml_inc}"
    INTERFACE_LINK_LIBRARIES yaml-cpp)
endif()
