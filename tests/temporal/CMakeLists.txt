evermap_add_test(temporal
  SOURCES
    test_localisation.cpp
    test_map_file.cpp
    test_real_data.cpp
    test_registration.cpp
    test_spectral_octree.cpp
  DEPS evermap::temporal evermap::sim evermap::test_support mrpt::obs opencv_core opencv_imgcodecs
  LABELS temporal)
