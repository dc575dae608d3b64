evermap_add_test(io
  SOURCES
    test_live_config.cpp
    test_live_source.cpp
    test_observation_source.cpp
    test_rawlog_corruption.cpp
    test_rawlog_datasets.cpp
    test_rawlog_fuzz_regressions.cpp
    test_rawlog_reader.cpp
  DEPS evermap::io evermap::core evermap::test_support evermap::test_rawlog_forms mrpt::obs
  LABELS io)
