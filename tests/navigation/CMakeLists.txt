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
    test_live_navigation_sim.cpp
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

# Robot-base plugins and the live loop: the loader (robot_plugin.h) against
# fixture libraries, one per way a plugin can be wrong, and against the
# shipped skeleton (examples/robot_plugin); the wall-time control loop
# (live_navigation.h) on the scripted robot and a scripted clock.
foreach(fixture no_symbols missing_destroy wrong_abi failing_create counting)
  add_library(robot_fixture_${fixture} MODULE robot_plugin_fixtures/${fixture}.cpp)
  target_include_directories(robot_fixture_${fixture} PRIVATE ${PROJECT_SOURCE_DIR}/modules/navigation/include)
  target_compile_options(robot_fixture_${fixture} PRIVATE ${EVERMAP_WARNINGS})
  set_target_properties(robot_fixture_${fixture} PROPERTIES PREFIX "lib" CXX_VISIBILITY_PRESET hidden
    LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/robot_plugin_fixtures)
endforeach()
target_link_libraries(robot_fixture_counting PRIVATE mrpt::nav mrpt::kinematics)
evermap_add_test(navigation_live
  SOURCES
    fake_robot.cpp
    test_live_navigation.cpp
    test_robot_plugin.cpp
  DEPS evermap::navigation evermap::test_support mrpt::nav mrpt::kinematics mrpt::maps ${CMAKE_DL_LIBS}
  LABELS navigation)
target_compile_definitions(test_navigation_live PRIVATE
  EVERMAP_ROBOT_FIXTURE_DIR="${CMAKE_CURRENT_BINARY_DIR}/robot_plugin_fixtures"
  EVERMAP_EXAMPLE_PLUGIN="$<TARGET_FILE:my_robot_base>")
add_dependencies(test_navigation_live robot_fixture_no_symbols robot_fixture_missing_destroy robot_fixture_wrong_abi
  robot_fixture_failing_create robot_fixture_counting my_robot_base)
