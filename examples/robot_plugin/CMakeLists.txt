# A robot-base plugin skeleton for `evermap navigate --live ... --robot-plugin
# libmy_robot_base.so` (the contract: evermap/navigation/robot_plugin_abi.h).
# Copy this folder, fill in the TODOs of serial_link.cpp, and build it on its
# own against the installed MRPT:
#   cmake -S . -B build -DEVERMAP_INCLUDE_DIR=/path/to/evermap/modules/navigation/include
#   cmake --build build        # -> build/libmy_robot_base.so
# Inside evermap's own build (the top-level CMakeLists adds this folder) it
# is built with the project's warnings, so CI keeps it compiling.
cmake_minimum_required(VERSION 3.16)
project(my_robot_base LANGUAGES CXX)

if(NOT TARGET mrpt::nav)
  find_package(mrpt-nav REQUIRED)
  find_package(mrpt-config REQUIRED)
  find_package(mrpt-kinematics REQUIRED)
  find_package(mrpt-maps REQUIRED)
endif()
set(EVERMAP_INCLUDE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../../modules/navigation/include" CACHE PATH
    "Directory holding evermap/navigation/robot_plugin_abi.h")

add_library(my_robot_base MODULE
  base_options.cpp
  loopback_link.cpp
  my_base_robot.cpp
  plugin.cpp
  serial_link.cpp)
target_include_directories(my_robot_base PRIVATE "${EVERMAP_INCLUDE_DIR}")
target_link_libraries(my_robot_base PRIVATE mrpt::nav mrpt::config mrpt::kinematics mrpt::maps)
target_compile_features(my_robot_base PRIVATE cxx_std_17)
# Only the three functions of robot_plugin_abi.h are exported.
set_target_properties(my_robot_base PROPERTIES
  PREFIX "lib"
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
if(DEFINED EVERMAP_WARNINGS)
  target_compile_options(my_robot_base PRIVATE ${EVERMAP_WARNINGS})
else()
  target_compile_options(my_robot_base PRIVATE -Wall -Wextra -Wpedantic)
endif()
