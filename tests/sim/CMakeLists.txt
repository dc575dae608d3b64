# World layout, schedules, events, world-file errors.
evermap_add_test(sim_world
  SOURCES
    test_world.cpp
    test_world_layout.cpp
  DEPS evermap::sim evermap::test_support
  LABELS sim)

# Ray casting geometry, textures, determinism; desk places that the RGB-D
# camera can tell apart.
evermap_add_test(sim_render
  SOURCES
    test_renderer.cpp
    test_desk_furnishing.cpp
  DEPS evermap::sim evermap::test_support opencv_imgproc opencv_features2d
  LABELS sim)

# Robot, odometry noise, range sensors, recording, navigation interface.
evermap_add_test(sim_robot
  SOURCES
    test_robot.cpp
    test_sensors.cpp
    test_recorder.cpp
    test_sim_source.cpp
    test_mrpt_navigator.cpp
  DEPS evermap::sim evermap::io evermap::test_support mrpt::obs mrpt::maps mrpt::io mrpt::serialization
    mrpt::nav mrpt::config
  LABELS sim)

# Vision on rendered views with known poses (issue 5).
evermap_add_test(sim_vision
  SOURCES test_rendered_views.cpp
  DEPS evermap::sim evermap::vision evermap::test_support opencv_core opencv_imgproc
  LABELS sim vision)

# The simulator as an MRPT driver, the shared simulation and the robot-base
# plugin (issue 17).
evermap_add_test(sim_live
  SOURCES
    test_sim_sensor.cpp
    test_shared_simulation.cpp
  DEPS evermap::sim evermap::io evermap::test_support mrpt::obs mrpt::hwdrivers mrpt::nav mrpt::maps
    mrpt::config mrpt::kinematics
  LABELS sim)
target_include_directories(test_sim_live PRIVATE ${PROJECT_SOURCE_DIR}/modules/navigation/include)
add_dependencies(test_sim_live evermap_sim_base evermap_sim_sensor)
