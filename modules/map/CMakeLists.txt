# The hybrid topological-metric map (architecture.md, `map`): node table
# with adaptive spherical views, pose graph and its Ceres optimiser, map
# bundle I/O, teach / daily update / localisation.

# Value types: poses, graph, node table, adaptive views.
set(EVERMAP_MAP_TYPE_SOURCES
  src/adaptive_view.cpp
  src/day_runs.cpp
  src/hybrid_map.cpp
)

# Pose-graph optimisation (Ceres), .graph files (MRPT), the map bundle.
set(EVERMAP_MAP_STORE_SOURCES
  src/graph_file.cpp
  src/graph_optimiser.cpp
  src/manifest.cpp
  src/map_bundle.cpp
  src/node_codec.cpp
)

# Pipelines: keyframes from a source, teach, daily update, localisation.
set(EVERMAP_MAP_PIPELINE_SOURCES
  src/daily_update.cpp
  src/daily_update_stream.cpp
  src/keyframe_reader.cpp
  src/localiser.cpp
  src/map_options.cpp
  src/teach.cpp
  src/view_similarity.cpp
  src/view_transfer.cpp
)

evermap_add_module(map
  SOURCES
    ${EVERMAP_MAP_TYPE_SOURCES}
    ${EVERMAP_MAP_STORE_SOURCES}
    ${EVERMAP_MAP_PIPELINE_SOURCES}
  PUBLIC_DEPS
    evermap::core
    evermap::io
    evermap::memory
    evermap::vision
    Eigen3::Eigen
  PRIVATE_DEPS
    # store
    Ceres::ceres
    mrpt::graphs
    nlohmann_json::nlohmann_json
    Threads::Threads
    # pipelines
    mrpt::obs
)
