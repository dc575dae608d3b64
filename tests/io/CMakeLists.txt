evermap_add_test(io
  SOURCES
    test_live_config.cpp
    test_live_ffmpeg.cpp
    test_live_panorama_source.cpp
    test_live_source.cpp
    test_observation_source.cpp
    test_rawlog_corruption.cpp
    test_rawlog_datasets.cpp
    test_rawlog_external_images.cpp
    test_rawlog_fuzz_regressions.cpp
    test_rawlog_reader.cpp
    test_rawlog_writer_images.cpp
  DEPS evermap::io evermap::core evermap::test_support evermap::test_rawlog_forms mrpt::obs
  LABELS io)
# test_live_ffmpeg.cpp counts the frames of a video with MRPT's own decoder.
target_link_libraries(test_io PRIVATE mrpt::hwdrivers)
