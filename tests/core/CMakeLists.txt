evermap_add_test(core
  SOURCES
    test_atomic_file.cpp
    test_byte_io.cpp
    test_container.cpp
    test_file_lock.cpp
    test_ini.cpp
    test_option_table.cpp
    test_options.cpp
    test_output_policy.cpp
    test_pose2d.cpp
    test_progress.cpp
    test_sha256.cpp
    test_signal_cleanup.cpp
    test_text.cpp
    test_time.cpp
  DEPS evermap::core evermap::test_support
  LABELS core)

evermap_add_test(ini_files
  SOURCES test_ini_files.cpp
  DEPS evermap::core evermap::io evermap::spectral evermap::vision evermap::sim evermap::memory
    evermap::map evermap::navigation evermap::temporal evermap::test_support
  LABELS core)
