# Visual teach & repeat (architecture.md, `navigation`): the route guide
# (global localisation, node progression, the desired heading of eq. 1-2 with
# a lateral correction), the closed-loop navigator and the reactive drive
# strategies on CRobot2NavInterface, and the metrics of a driven trajectory.
# Never depends on sim or app, never reads ground truth.
evermap_add_module(navigation
  SOURCES
    src/live_navigation.cpp
    src/navigation_config.cpp
    src/node_measurement.cpp
    src/paper_avoidance.cpp
    src/ptg_avoidance.cpp
    src/ptg_avoidance_options.cpp
    src/ptg_navigator_config.cpp
    src/robot_plugin.cpp
    src/robot_link.cpp
    src/route.cpp
    src/route_guide.cpp
    src/route_navigator.cpp
    src/run_metrics.cpp
    src/sonar_sectors.cpp
    src/trajectory_metrics.cpp
    src/visual_heading.cpp
  PUBLIC_DEPS
    evermap::core
    evermap::io
    evermap::map
    evermap::vision
  PRIVATE_DEPS
    mrpt::config
    mrpt::kinematics
    mrpt::maps
    mrpt::nav
    mrpt::obs
    ${CMAKE_DL_LIBS}
)
