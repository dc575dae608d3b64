# The simulator's robot base as an evermap robot plugin
# (modules/navigation/include/evermap/navigation/robot_plugin_abi.h). It
# holds no simulator: it drives the robot of the shared simulation of the
# program that loads it (shared_simulation_host.h), so the robot the
# navigator drives is the one the program's CEvermapSimSensor renders.
add_library(evermap_sim_base MODULE sim_base_plugin.cpp)
target_include_directories(evermap_sim_base PRIVATE
  ${PROJECT_SOURCE_DIR}/modules/navigation/include
  ${PROJECT_SOURCE_DIR}/modules/sim/include)
target_compile_options(evermap_sim_base PRIVATE ${EVERMAP_WARNINGS})
target_compile_features(evermap_sim_base PRIVATE cxx_std_20)
target_link_options(evermap_sim_base PRIVATE "LINKER:--no-undefined")
set_target_properties(evermap_sim_base PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
