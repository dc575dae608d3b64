evermap_add_test(e2e
  SOURCES
    test_cli.cpp
    test_map_cli.cpp
    test_rawlog_info_cli.cpp
    test_sim_cli.cpp
    test_spectral_cli.cpp
    test_temporal_cli.cpp
    test_vision_cli.cpp
    ../vision/panorama_fixtures.cpp
  DEPS evermap::test_support nlohmann_json::nlohmann_json
    evermap::vision opencv_core opencv_imgproc opencv_imgcodecs
  LABELS e2e)
add_dependencies(test_e2e evermap_cli)
