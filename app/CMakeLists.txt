evermap_add_executable(evermap_cli OUTPUT_NAME evermap
  SOURCES
    app_context.cpp
    experiment_command.cpp
    experiment_table1_command.cpp
    live_command.cpp
    live_update.cpp
    localisation_output.cpp
    localise_command.cpp
    main.cpp
    map_command.cpp
    map_input.cpp
    map_inspect_command.cpp
    map_update_common.cpp
    navigate_command.cpp
    navigate_live.cpp
    navigation_report.cpp
    orders_arg.cpp
    pipeline_configs.cpp
    places_command.cpp
    rawlog_command.cpp
    rawlog_report.cpp
    spectral_command.cpp
    spectral_common.cpp
    sim_command.cpp
    sim_common.cpp
    sim_record_command.cpp
    source_arg.cpp
    temporal_command.cpp
    spectral_eval.cpp
    vision_command.cpp
  DEPS
    evermap::core
    evermap::io
    evermap::spectral
    evermap::vision
    evermap::map
    evermap::export
    evermap::sim
    evermap::temporal
    evermap::eval
    evermap::navigation
    mrpt::obs
    opencv_core opencv_imgproc opencv_imgcodecs
    CLI11::CLI11
    nlohmann_json::nlohmann_json)
target_compile_definitions(evermap_cli PRIVATE EVERMAP_VERSION="${PROJECT_VERSION}")
set_target_properties(evermap_cli PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
