# Evaluation against ground truth (architecture.md, `eval`): the only module
# that reads the ground-truth side channel of an observation source. Error
# rates, result tables and, later, the experiment runners.
evermap_add_module(eval
  SOURCES
    src/order_evaluation.cpp
    src/place_labels.cpp
    src/temporal_localisation.cpp
  PUBLIC_DEPS
    evermap::core
    evermap::io
    evermap::spectral
    evermap::temporal
  PRIVATE_DEPS
    mrpt::obs
)
