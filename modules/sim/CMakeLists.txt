# The simulated office (architecture.md, `sim`): world and schedules,
# Embree ray casting, sensors, robot and recording. Algorithm modules never
# link it.

# World layout, schedules and events (src/world/).
set(EVERMAP_SIM_WORLD_SOURCES
  src/world/box_builder.cpp
  src/world/calendar.cpp
  src/world/day_plan.cpp
  src/world/drift.cpp
  src/world/events.cpp
  src/world/fixtures.cpp
  src/world/layout_areas.cpp
  src/world/layout_desks.cpp
  src/world/layout_parts.cpp
  src/world/layout_structure.cpp
  src/world/object_registry.cpp
  src/world/people.cpp
  src/world/world.cpp
  src/world/world_config.cpp
  src/world/world_model.cpp
)

# Ray casting and procedural textures (src/render/).
set(EVERMAP_SIM_RENDER_SOURCES
  src/render/embree_scene.cpp
  src/render/frame_pool.cpp
  src/render/light_map.cpp
  src/render/ray_cache.cpp
  src/render/renderer.cpp
  src/render/shading.cpp
  src/render/textures.cpp
  src/render/textures_objects.cpp
  src/render/textures_surfaces.cpp
)
# Per-pixel shading is the hot loop of every simulated camera frame.
set_source_files_properties(${EVERMAP_SIM_RENDER_SOURCES} PROPERTIES COMPILE_OPTIONS "-O3;-fno-math-errno;-fno-trapping-math")

# Sensors, robot, recording (src/).
set(EVERMAP_SIM_ROBOT_SOURCES
  src/drive_log.cpp
  src/drive_recorder.cpp
  src/environment.cpp
  src/environment_sensors.cpp
  src/footprint.cpp
  src/nav_interface.cpp
  src/observation_builder.cpp
  src/odometry_noise.cpp
  src/patrol_recorder.cpp
  src/range_sensors.cpp
  src/record_options.cpp
  src/recorder.cpp
  src/renderer_checks.cpp
  src/rig_options.cpp
  src/robot.cpp
  src/route_follower.cpp
  src/sim_panorama_source.cpp
  src/sim_source.cpp
)

# The simulator as an MRPT driver and the shared simulation behind the
# simulated robot base (sim_sensor.h, shared_simulation.h).
set(EVERMAP_SIM_LIVE_SOURCES
  src/shared_simulation.cpp
  src/shared_simulation_host.cpp
  src/shared_simulation_robot.cpp
  src/sim_sensor.cpp
  src/sim_sensor_options.cpp
  src/sim_sensor_stream.cpp
)

evermap_add_module(sim
  SOURCES
    ${EVERMAP_SIM_WORLD_SOURCES}
    ${EVERMAP_SIM_RENDER_SOURCES}
    ${EVERMAP_SIM_ROBOT_SOURCES}
    ${EVERMAP_SIM_LIVE_SOURCES}
  PUBLIC_DEPS
    evermap::core
    evermap::io
    evermap::vision
    Eigen3::Eigen
    opencv_core
    mrpt::nav
  PRIVATE_DEPS
    embree
    opencv_imgproc
    mrpt::config
    mrpt::obs
    mrpt::kinematics
    mrpt::maps
    mrpt::img
    mrpt::hwdrivers
)

# One registry of shared simulations per process: plugins loaded into a
# program (plugins/sim_base) find it through these two C functions of the
# program's own evermap_sim (shared_simulation_host.h), so every executable
# linking evermap_sim keeps and exports them.
foreach(_evermap_host_symbol evermap_sim_host_create_robot evermap_sim_host_destroy_robot)
  target_link_options(evermap_sim INTERFACE
    "LINKER:--undefined=${_evermap_host_symbol}"
    "LINKER:--export-dynamic-symbol=${_evermap_host_symbol}")
endforeach()
