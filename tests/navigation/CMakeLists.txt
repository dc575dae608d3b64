# The desired heading (eq. 1-2), the trajectory metrics (eq. 5-7) and the
# paper's sonar avoidance on a scripted robot (fake_robot.h, reusable).
evermap_add_test(navigation
  SOURCES
    fake_robot.cpp
    test_fake_robot.cpp
    test_navigation_config.cpp
    test_paper_avoidance.cpp
    test_route.cpp
    test_trajectory_metrics.cpp
    test_visual_heading.cpp
  DEPS evermap::navigation evermap::test_support mrpt::nav mrpt::kinematics mrpt::maps
  LABELS navigation)

# PtgAvoidance through MRPT's navigator on the simulated robot: a second
# binary, so the pure navigation tests above never link the simulator.
evermap_add_test(navigation_sim
  SOURCES
    test_heading_rendered.cpp
    test_ptg_avoidance.cpp
    test_route_guide.cpp
  DEPS evermap::navigation evermap::sim evermap::test_support evermap::test_sim_keyframes mrpt::nav
  LABELS navigation sim)

# Closed loop in the simulator: the shipped teach run's map, the 10-node
# route driven by RouteNavigator (eval/sim_navigation.h). One fixture for the
# suite, so the program is one ctest entry.
evermap_add_executable(test_navigation_closed_loop
  SOURCES test_closed_loop.cpp
  DEPS evermap::eval evermap::navigation evermap::test_sim_keyframes evermap::test_support GTest::gtest GTest::gtest_main)
target_compile_definitions(test_navigation_closed_loop PRIVATE EVERMAP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME NavigationClosedLoop COMMAND test_navigation_closed_loop WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
set_tests_properties(NavigationClosedLoop PROPERTIES LABELS "navigation;sim;long")
