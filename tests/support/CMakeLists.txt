# Libraries shared by the test programs (and nothing else): each test folder
# links the fixtures it needs instead of compiling another folder's sources.

# evermap_add_test_library(<name> SOURCES ... DEPS ...): the static library
# evermap_<name> (alias evermap::<name>); its headers are in this folder.
function(evermap_add_test_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_library(evermap_${name} STATIC ${ARG_SOURCES})
  add_library(evermap::${name} ALIAS evermap_${name})
  target_include_directories(evermap_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(evermap_${name} PUBLIC ${ARG_DEPS})
  target_compile_options(evermap_${name} PRIVATE ${EVERMAP_WARNINGS})
  target_compile_features(evermap_${name} PUBLIC cxx_std_20)
endfunction()

# Temporary directories, file and command helpers (test_files.h) and the
# messages of expected errors (error_messages.h).
evermap_add_test_library(test_support
  SOURCES test_files.cpp error_messages.cpp
  DEPS evermap::core GTest::gtest ZLIB::ZLIB)
target_compile_definitions(evermap_test_support PRIVATE
  EVERMAP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  EVERMAP_BINARY_DIR="${PROJECT_BINARY_DIR}")

# A plain-observation rawlog rewritten as action / sensory-frame pairs
# (rawlog_forms.h).
evermap_add_test_library(test_rawlog_forms
  SOURCES rawlog_forms.cpp
  DEPS evermap::test_support evermap::io mrpt::obs)

# Panorama-like images from the photos of mrpt-common (panorama_fixtures.h).
evermap_add_test_library(test_panoramas
  SOURCES panorama_fixtures.cpp
  DEPS evermap::test_support evermap::vision opencv_core opencv_imgproc opencv_imgcodecs)

# Keyframes of simulator runs with their ground truth (sim_keyframes.h).
evermap_add_test_library(test_sim_keyframes
  SOURCES sim_keyframes.cpp
  DEPS evermap::test_support evermap::map evermap::sim evermap::io mrpt::obs)

# Synthetic hybrid maps for the map store, export and benchmark programs
# (store_fixtures.h).
evermap_add_test_library(test_store_fixtures
  SOURCES store_fixtures.cpp
  DEPS evermap::map)

# A synthetic temporal place with a known schedule (synthetic_place.h, header only).
add_library(evermap_test_synthetic_place INTERFACE)
add_library(evermap::test_synthetic_place ALIAS evermap_test_synthetic_place)
target_include_directories(evermap_test_synthetic_place INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(evermap_test_synthetic_place INTERFACE evermap::temporal)
