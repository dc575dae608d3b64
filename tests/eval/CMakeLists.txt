# The experiment runners' pure parts: the episodic schedule and its figures.
evermap_add_test(eval
  SOURCES test_episodic_schedule.cpp
    test_table1_report.cpp
  DEPS evermap::eval evermap::test_support
  LABELS eval)
target_link_libraries(test_eval PRIVATE nlohmann_json::nlohmann_json opencv_core opencv_imgcodecs)
