# Exports: of a hybrid map (JSON, .3Dscene, PNG, .graph), of a place's
# temporal map (.bt, PNGs, .3Dscene), of the simulated world, feature drawing.
evermap_add_test(export
  SOURCES
    test_feature_drawing.cpp
    test_map_export.cpp
    test_plot.cpp
    test_temporal_export.cpp
    test_world_export.cpp
  DEPS evermap::export evermap::test_support evermap::test_store_fixtures evermap::test_synthetic_place
       nlohmann_json::nlohmann_json mrpt::opengl octomap
       opencv_core opencv_imgcodecs
  LABELS export)
# Loading scenes back instantiates MRPT opengl code (see modules/export).
if(EVERMAP_SANITIZERS MATCHES "undefined")
  set_source_files_properties(test_map_export.cpp test_temporal_export.cpp test_world_export.cpp PROPERTIES COMPILE_OPTIONS -fno-sanitize=alignment)
endif()
