evermap_add_test(e2e
  SOURCES
    test_cli.cpp
    test_rawlog_info_cli.cpp
    test_spectral_cli.cpp
  DEPS evermap::test_support nlohmann_json::nlohmann_json
  LABELS e2e)
add_dependencies(test_e2e evermap_cli)
