evermap_add_test(temporal
  SOURCES
    test_feature_place.cpp
    test_feature_place_decision.cpp
    test_feature_place_file.cpp
    test_feature_place_map.cpp
    test_localisation.cpp
    test_map_file.cpp
    test_place_score.cpp
    test_place_feature_frames.cpp
    test_real_data.cpp
    test_registration.cpp
    test_spectral_octree.cpp
  DEPS evermap::temporal evermap::io evermap::sim evermap::eval evermap::test_support evermap::test_synthetic_place mrpt::obs opencv_core opencv_imgcodecs
  LABELS temporal)
target_link_libraries(test_temporal PRIVATE opencv_imgproc)

# Issue 16's simulator test for the image modality: a 3-day patrol, the next
# day localised at orders 0..4. One ctest entry (one recording).
evermap_add_executable(test_feature_places_sim
  SOURCES test_feature_places_sim.cpp
  DEPS evermap::temporal evermap::eval evermap::sim evermap::io evermap::test_support GTest::gtest GTest::gtest_main)
add_test(NAME FeaturePlacesSim COMMAND test_feature_places_sim WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
set_tests_properties(FeaturePlacesSim PROPERTIES LABELS "temporal;sim")
