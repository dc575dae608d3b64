evermap_add_test(io
  SOURCES
    test_rawlog_corruption.cpp
    test_rawlog_datasets.cpp
    test_rawlog_reader.cpp
  DEPS evermap::io evermap::core evermap::test_support mrpt::obs
  LABELS io)
