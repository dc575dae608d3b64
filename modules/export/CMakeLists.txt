# Exports for inspection (architecture.md, `export`): files for people and
# other tools from the hybrid map (JSON, .3Dscene, PNG top view, .graph), a
# place's temporal map (.bt, PNG slice and dynamics, .3Dscene), the
# simulated world (.3Dscene, floor plan PNG) and a panorama's features.
# The modules it exports never include it.
set(EVERMAP_EXPORT_SCENE_SOURCES
  src/map_scene_export.cpp
  src/scene_encoding.cpp
  src/temporal_scene_export.cpp
  src/world_scene_export.cpp
)
evermap_add_module(export
  SOURCES
    ${EVERMAP_EXPORT_SCENE_SOURCES}
    src/confusion_png.cpp
    src/feature_drawing.cpp
    src/feature_place_drawing.cpp
    src/image_file.cpp
    src/legend.cpp
    src/map_export_options.cpp
    src/map_json_export.cpp
    src/map_png_export.cpp
    src/plot.cpp
    src/plot_layout.cpp
    src/plot_ticks.cpp
    src/temporal_bt_export.cpp
    src/temporal_png_export.cpp
    src/world_plan_export.cpp
  PUBLIC_DEPS
    evermap::core
    evermap::map
    evermap::sim
    evermap::temporal
    evermap::vision
  PRIVATE_DEPS
    mrpt::opengl
    octomap
    opencv_core
    opencv_imgproc
    opencv_imgcodecs
    nlohmann_json::nlohmann_json
)

# MRPT 2.5's opengl classes (CBox, CSetOfLines, CPointCloudColoured, ...)
# require 32-byte alignment that their make_shared-based Create() does not
# guarantee; UBSan flags the inline MRPT code instantiated where they are
# built and serialised. Those are exactly the files above, the only ones of
# evermap that include MRPT opengl headers: exempt only them from that check.
if(EVERMAP_SANITIZERS MATCHES "undefined")
  set_source_files_properties(${EVERMAP_EXPORT_SCENE_SOURCES} PROPERTIES COMPILE_OPTIONS -fno-sanitize=alignment)
endif()
