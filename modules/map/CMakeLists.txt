# The hybrid topological-metric map (architecture.md, `map`): node table
# with adaptive spherical views, pose graph and its Ceres optimiser, map
# bundle I/O, teach / daily update / localisation.
evermap_add_module(map
  SOURCES
    src/adaptive_view.cpp
    src/hybrid_map.cpp
    src/pose2d.cpp
  PUBLIC_DEPS
    evermap::core
    evermap::memory
    evermap::vision
    Eigen3::Eigen
)
