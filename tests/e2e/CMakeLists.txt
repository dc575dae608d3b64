evermap_add_test(e2e
  SOURCES
    test_bounded_input_cli.cpp
    test_bundle_lock_cli.cpp
    test_cli.cpp
    test_experiment_cli.cpp
    test_live_cli.cpp
    test_live_sim_cli.cpp
    test_live_update_cli.cpp
    test_live_inputs_cli.cpp
    test_map_cli.cpp
    test_navigate_cli.cpp
    test_navigate_live_cli.cpp
    test_places_cli.cpp
    test_output_policy_cli.cpp
    test_rawlog_info_cli.cpp
    test_signal_cli.cpp
    test_sim_cli.cpp
    test_sim_record_images_cli.cpp
    test_spectral_cli.cpp
    test_table1_cli.cpp
    test_table1_resume_cli.cpp
    test_temporal_cli.cpp
    test_vision_cli.cpp
  DEPS evermap::test_support evermap::test_panoramas evermap::test_store_fixtures evermap::map
    evermap::sim evermap::test_sim_keyframes
    nlohmann_json::nlohmann_json
    evermap::vision evermap::io opencv_core opencv_imgproc opencv_imgcodecs mrpt::opengl mrpt::obs
  LABELS e2e)
add_dependencies(test_e2e evermap_cli evermap_sim_sensor)
# test_temporal_cli.cpp loads a .3Dscene back, instantiating MRPT opengl code
# (see modules/export/CMakeLists.txt).
if(EVERMAP_SANITIZERS MATCHES "undefined")
  set_source_files_properties(test_temporal_cli.cpp PROPERTIES COMPILE_OPTIONS -fno-sanitize=alignment)
endif()
# navigate --live (test_navigate_live_cli.cpp) loads the simulator's robot base and the skeleton plugin.
add_dependencies(test_e2e evermap_sim_base my_robot_base)
