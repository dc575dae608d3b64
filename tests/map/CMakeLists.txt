# Node table, adaptive views and the pipelines (teach, update, localise).
evermap_add_test(map_pipeline
  SOURCES
    test_adaptive_view.cpp
    test_map_options.cpp
    test_source_forms.cpp
    test_teach_input.cpp
    test_view_transfer.cpp
  DEPS evermap::map evermap::test_support evermap::test_rawlog_forms evermap::sim evermap::io mrpt::obs
  LABELS map)

# The pipelines on ten simulated days (teach, daily updates, localisation).
# Its tests share one fixture built once per process (SetUpTestSuite): the
# recorded days are the expensive part, so the whole program is one ctest
# entry instead of one process (and one recording) per test.
evermap_add_executable(test_map_pipeline_sim
  SOURCES test_pipeline_sim.cpp
  DEPS evermap::map evermap::test_sim_keyframes GTest::gtest GTest::gtest_main)
add_test(NAME PipelineSim COMMAND test_map_pipeline_sim WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
set_tests_properties(PipelineSim PROPERTIES LABELS "map;long")

# Pose graph, Ceres optimiser, .graph files, the map bundle.
evermap_add_test(map_store
  SOURCES
    test_bundle_corruption.cpp
    test_bundle_kill.cpp
    test_graph_file.cpp
    test_graph_optimiser.cpp
    test_map_bundle.cpp
  DEPS evermap::map evermap::test_support evermap::test_store_fixtures nlohmann_json::nlohmann_json
  LABELS map)
# The history tests in test_map_bundle.cpp encode old formats with the codec.
target_include_directories(test_map_store PRIVATE ${PROJECT_SOURCE_DIR}/modules/map/src)

# The daily update fed one keyframe at a time (daily_update_stream.h)
# against ApplyDailyUpdate on the shipped route days.
evermap_add_test(map_update_stream
  SOURCES test_daily_update_stream.cpp
  DEPS evermap::map evermap::test_support evermap::test_sim_keyframes
  LABELS map)
