evermap_add_test(spectral
  SOURCES
    test_door_data.cpp
    test_model_file.cpp
    test_nonuniform_model.cpp
    test_order_selection.cpp
    test_outlier_set.cpp
    test_spectral_array.cpp
    test_timeline.cpp
    test_uniform_model.cpp
  DEPS evermap::spectral evermap::test_support
  LABELS spectral)
