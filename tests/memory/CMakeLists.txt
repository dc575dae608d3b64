evermap_add_test(memory
  SOURCES
    test_feature_memory.cpp
    test_memory_codec.cpp
    test_memory_long_run.cpp
  DEPS evermap::memory evermap::test_support
  LABELS memory)
