evermap_add_test(temporal
  SOURCES
    test_feature_place.cpp
    test_feature_place_file.cpp
    test_feature_place_map.cpp
    test_localisation.cpp
    test_map_file.cpp
    test_real_data.cpp
    test_registration.cpp
    test_spectral_octree.cpp
  DEPS evermap::temporal evermap::io evermap::sim evermap::eval evermap::test_support evermap::test_synthetic_place mrpt::obs opencv_core opencv_imgcodecs
  LABELS temporal)
