# Exports of a hybrid map: JSON, .3Dscene, PNG, .graph.
evermap_add_test(export
  SOURCES
    test_map_export.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/../map/store_fixtures.cpp
  DEPS evermap::export evermap::test_support nlohmann_json::nlohmann_json mrpt::opengl opencv_core
       opencv_imgcodecs
  LABELS export)
target_include_directories(test_export PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../map)
# Loading the scene back instantiates MRPT opengl code (see modules/export).
if(EVERMAP_SANITIZERS MATCHES "undefined")
  set_source_files_properties(test_map_export.cpp PROPERTIES COMPILE_OPTIONS -fno-sanitize=alignment)
endif()
