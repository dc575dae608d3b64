evermap_add_test(vision
  SOURCES
    panorama_fixtures.cpp
    test_equirect_camera.cpp
    test_features.cpp
    test_matching.cpp
    test_observation_view.cpp
    test_relative_pose.cpp
    test_relative_pose_panoramas.cpp
    test_spherical_view.cpp
    test_view_shortlist.cpp
    test_yaw_histogram.cpp
    test_yaw_panoramas.cpp
  DEPS evermap::vision evermap::test_support opencv_core opencv_imgproc opencv_imgcodecs
    mrpt::obs mrpt::img
  LABELS vision)
