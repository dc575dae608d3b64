# The experiment runners' pure parts: the episodic schedule and its figures.
evermap_add_test(eval
  SOURCES test_episodic_schedule.cpp
  DEPS evermap::eval evermap::test_support
  LABELS eval)
