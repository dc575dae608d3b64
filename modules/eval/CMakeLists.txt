# Evaluation against ground truth (architecture.md, `eval`): the only module
# that reads the ground-truth side channel of an observation source. Error
# rates, result tables, closed-loop navigation runs in the simulator and,
# later, the experiment runners.
evermap_add_module(eval
  SOURCES
    src/episodic_experiment.cpp
    src/episodic_plots.cpp
    src/episodic_report.cpp
    src/episodic_schedule.cpp
    src/episodic_summary.cpp
    src/episodic_tables.cpp
    src/feature_localisation.cpp
    src/order_evaluation.cpp
    src/place_labels.cpp
    src/recorded_patrol.cpp
    src/run_capture.cpp
    src/sim_navigation.cpp
    src/table1_checkpoint.cpp
    src/table1_experiment.cpp
    src/table1_report.cpp
    src/taught_path.cpp
    src/temporal_localisation.cpp
  PUBLIC_DEPS
    evermap::core
    evermap::export
    evermap::io
    evermap::map
    evermap::navigation
    evermap::sim
    evermap::spectral
    evermap::temporal
  PRIVATE_DEPS
    mrpt::obs
    nlohmann_json::nlohmann_json
    Threads::Threads
)
