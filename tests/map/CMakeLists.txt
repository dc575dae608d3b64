# Node table, adaptive views and the pipelines (teach, update, localise).
evermap_add_test(map_pipeline
  SOURCES
    sim_keyframes.cpp
    test_adaptive_view.cpp
    test_map_options.cpp
    test_pipeline_sim.cpp
    test_view_transfer.cpp
  DEPS evermap::map evermap::test_support evermap::sim evermap::io mrpt::obs
  LABELS map)

# Pose graph, Ceres optimiser, .graph files, the map bundle.
evermap_add_test(map_store
  SOURCES
    store_fixtures.cpp
    test_bundle_corruption.cpp
    test_bundle_kill.cpp
    test_graph_file.cpp
    test_graph_optimiser.cpp
    test_map_bundle.cpp
  DEPS evermap::map evermap::test_support nlohmann_json::nlohmann_json
  LABELS map)
