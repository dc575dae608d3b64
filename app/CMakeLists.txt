evermap_add_executable(evermap_cli OUTPUT_NAME evermap
  SOURCES
    app_context.cpp
    main.cpp
    rawlog_command.cpp
    rawlog_report.cpp
    spectral_command.cpp
    spectral_common.cpp
    spectral_eval.cpp
  DEPS
    evermap::core
    evermap::io
    evermap::spectral
    CLI11::CLI11
    nlohmann_json::nlohmann_json)
target_compile_definitions(evermap_cli PRIVATE EVERMAP_VERSION="${PROJECT_VERSION}")
set_target_properties(evermap_cli PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
