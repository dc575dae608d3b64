# CEvermapSimSensor (modules/sim/include/evermap/sim/sim_sensor.h) for
# MRPT's rawlog-grabber, which loads driver plugins with -p (dlopen): the
# simulator is linked in whole; loading the library registers the driver.
add_library(evermap_sim_sensor MODULE sim_sensor_plugin.cpp)
target_link_libraries(evermap_sim_sensor PRIVATE evermap::sim mrpt::hwdrivers)
target_compile_options(evermap_sim_sensor PRIVATE ${EVERMAP_WARNINGS})
# The program's own copies of shared libraries win; evermap's static code
# stays private to the plugin.
target_link_options(evermap_sim_sensor PRIVATE "LINKER:--exclude-libs,ALL" "LINKER:--no-undefined")
set_target_properties(evermap_sim_sensor PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
