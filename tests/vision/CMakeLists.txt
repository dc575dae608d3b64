evermap_add_test(vision
  SOURCES
    test_equirect_camera.cpp
    test_features.cpp
    test_matching.cpp
    test_observation_view.cpp
    test_pose_refinement.cpp
    test_relative_pose.cpp
    test_relative_pose_panoramas.cpp
    test_spherical_view.cpp
    test_view_shortlist.cpp
    test_yaw_histogram.cpp
    test_yaw_panoramas.cpp
  DEPS evermap::vision evermap::test_support evermap::test_panoramas opencv_core opencv_imgproc opencv_imgcodecs
    mrpt::obs mrpt::img
  LABELS vision)
# test_pose_refinement.cpp tests the fitters' shared local optimisation, a private header.
target_include_directories(test_vision PRIVATE ${PROJECT_SOURCE_DIR}/modules/vision/src)
