# Shared-library plugins, built into build/lib/:
#   libevermap_sim_sensor.so  the simulator as an MRPT driver, for
#                             `rawlog-grabber -p build/lib/libevermap_sim_sensor.so live.ini`
#   libevermap_sim_base.so    the simulator's robot base, for
#                             `evermap navigate --live ... --robot-plugin build/lib/libevermap_sim_base.so`
add_subdirectory(sim_sensor)
add_subdirectory(sim_base)
