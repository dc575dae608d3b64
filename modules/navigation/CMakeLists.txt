# Visual teach & repeat (architecture.md, `navigation`): the desired heading
# from the nodes' views and the metrics of a driven trajectory, so far; the
# path follower and the reactive avoidance on CRobot2NavInterface come next
# (issue 14). Never depends on sim or app, never reads ground truth.
evermap_add_module(navigation
  SOURCES
    src/trajectory_metrics.cpp
    src/visual_heading.cpp
  PUBLIC_DEPS
    evermap::core
)
