# The desired heading (eq. 1-2) and the trajectory metrics (eq. 5-7).
evermap_add_test(navigation
  SOURCES
    test_trajectory_metrics.cpp
    test_visual_heading.cpp
  DEPS evermap::navigation evermap::test_support
  LABELS navigation)
