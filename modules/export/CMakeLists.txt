# Exports for inspection (architecture.md, `export`): JSON summary, MRPT
# .3Dscene, PNG top view and .graph of a hybrid map.
evermap_add_module(export
  SOURCES
    src/json_export.cpp
    src/png_export.cpp
    src/scene_export.cpp
  PUBLIC_DEPS
    evermap::core
    evermap::map
  PRIVATE_DEPS
    mrpt::opengl
    opencv_core
    opencv_imgproc
    opencv_imgcodecs
    nlohmann_json::nlohmann_json
)

# MRPT 2.5's opengl classes require 32-byte alignment that their
# make_shared-based Create() does not guarantee; UBSan flags the inline MRPT
# code instantiated here. Exempt only this file from that check.
if(EVERMAP_SANITIZERS MATCHES "undefined")
  set_source_files_properties(src/scene_export.cpp PROPERTIES COMPILE_OPTIONS -fno-sanitize=alignment)
endif()
