# Fuzz targets: one LLVMFuzzerTestOneInput per file format, run two ways.
#
# CI (any compiler, EVERMAP_TESTS): each target is linked with the seeded
# mutation driver (seeded_mutation_main.cpp) into fuzz_seeded_<name> and
# registered with ctest as Fuzz.<name> (label "fuzz"): it replays every seed
# of fuzz/seeds/<name>/, every file of tests/fuzz-regressions/<name>/ (if
# present), then MUTATIONS deterministic mutants of each seed. The counts
# below keep each test to about a second in the normal build (11 tests,
# 8 s in all on 2 cores) and well under 15 s under ASan+UBSan at -O1; the
# same inputs in both. Run them with `ctest -L fuzz`. On a failure the
# driver names the input and writes it to <build>/fuzz-failure-<name>.bin.
#
# Coverage-guided (clang, EVERMAP_FUZZERS=ON): the libFuzzer executables
# only (their coverage instrumentation needs libFuzzer's runtime, so that
# build has no Fuzz.* ctests).
#   CXX=clang++-14 cmake -S . -B build-fuzz -DEVERMAP_FUZZERS=ON \
#       -DEVERMAP_TESTS=OFF -DEVERMAP_BENCHMARKS=OFF
#   cmake --build build-fuzz --target fuzz_node
#   mkdir -p build-fuzz/corpus/node && cp fuzz/seeds/node/* build-fuzz/corpus/node/
#   build-fuzz/fuzz/fuzz_node -max_total_time=60 \
#       -artifact_prefix=build-fuzz/artifacts/ build-fuzz/corpus/node
# Corpora and crash files stay in the ignored build-fuzz/. Minimise a crash
# (-minimize_crash=1 -runs=10000 <crash file>), fix it, and add the input to
# tests/fuzz-regressions/<name>/ with a line in its README.md: from then on
# Fuzz.<name> replays it in every CI run.

if(EVERMAP_TESTS AND NOT EVERMAP_FUZZERS)
  # The driver's main and mutator, shared by every fuzz_seeded_<name>.
  add_library(evermap_fuzz_driver STATIC seeded_mutation.cpp seeded_mutation_main.cpp)
  target_compile_options(evermap_fuzz_driver PRIVATE ${EVERMAP_WARNINGS})
  target_compile_features(evermap_fuzz_driver PUBLIC cxx_std_20)
  # The mutator itself: deterministic, varied, bounded (ctest SeededMutation.*).
  evermap_add_test(fuzz_mutator SOURCES test_seeded_mutation.cpp seeded_mutation.cpp LABELS fuzz)
endif()

# evermap_fuzz_target(<name> SOURCES ... DEPS ... MUTATIONS <n>
#                     [INCLUDES <dirs>] [REPLAY <dirs>])
# INCLUDES: private header folders of a module (for internal codecs);
# REPLAY: more folders of regression inputs to replay besides
# tests/fuzz-regressions/<name>/.
function(evermap_fuzz_target name)
  cmake_parse_arguments(ARG "" "MUTATIONS" "SOURCES;DEPS;INCLUDES;REPLAY" ${ARGN})
  if(EVERMAP_FUZZERS)
    evermap_add_fuzzer(${name} SOURCES ${ARG_SOURCES} DEPS ${ARG_DEPS})
    target_include_directories(fuzz_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${ARG_INCLUDES})
  elseif(EVERMAP_TESTS)
    set(target fuzz_seeded_${name})
    evermap_add_executable(${target} SOURCES ${ARG_SOURCES} DEPS ${ARG_DEPS} evermap_fuzz_driver)
    target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${ARG_INCLUDES})
    # Every regression input goes through every decoder: tests/fuzz-regressions/
    # (all its target folders) and the rawlog decoder's tests/data/rawlog-fuzz/.
    set(replay --replay ${PROJECT_SOURCE_DIR}/tests/fuzz-regressions
               --replay ${PROJECT_SOURCE_DIR}/tests/data/rawlog-fuzz)
    foreach(dir IN LISTS ARG_REPLAY)
      list(APPEND replay --replay ${dir})
    endforeach()
    add_test(NAME Fuzz.${name}
      COMMAND ${target} --name ${name} --seeds ${CMAKE_CURRENT_SOURCE_DIR}/seeds/${name}
              ${replay} --mutations ${ARG_MUTATIONS}
      WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
    set_tests_properties(Fuzz.${name} PROPERTIES LABELS "fuzz" TIMEOUT 300)
  endif()
endfunction()

set(EVERMAP_MAP_PRIVATE ${PROJECT_SOURCE_DIR}/modules/map/src)

# Formats of core, spectral, vision and io.
evermap_fuzz_target(container SOURCES fuzz_container.cpp DEPS evermap::core MUTATIONS 16000)
evermap_fuzz_target(ini SOURCES fuzz_ini.cpp DEPS evermap::core MUTATIONS 1200)
evermap_fuzz_target(timeline SOURCES fuzz_timeline.cpp DEPS evermap::spectral MUTATIONS 15000)
evermap_fuzz_target(model SOURCES fuzz_model.cpp DEPS evermap::spectral MUTATIONS 10000)
evermap_fuzz_target(view SOURCES fuzz_view.cpp DEPS evermap::vision MUTATIONS 15000)
# Each input forks a decoder process (~100 inputs/s): few mutants.
evermap_fuzz_target(rawlog SOURCES fuzz_rawlog.cpp DEPS evermap::io MUTATIONS 60)

# Formats of the map bundle and of the temporal maps.
evermap_fuzz_target(node SOURCES fuzz_node.cpp DEPS evermap::map
  INCLUDES ${EVERMAP_MAP_PRIVATE} MUTATIONS 4000)
evermap_fuzz_target(manifest SOURCES fuzz_manifest.cpp DEPS evermap::map nlohmann_json::nlohmann_json
  INCLUDES ${EVERMAP_MAP_PRIVATE} MUTATIONS 15000)
evermap_fuzz_target(graph SOURCES fuzz_graph.cpp DEPS evermap::map MUTATIONS 10000)
evermap_fuzz_target(temporal_map SOURCES fuzz_temporal_map.cpp DEPS evermap::temporal MUTATIONS 10000)
evermap_fuzz_target(feature_place SOURCES fuzz_feature_place.cpp DEPS evermap::temporal MUTATIONS 8000)

# The seed corpus generator (run once by hand; see seeds/README.md):
#   cmake --build build --target fuzz_make_seeds && build/fuzz/fuzz_make_seeds fuzz/seeds
if(EVERMAP_TESTS AND NOT EVERMAP_FUZZERS)
  evermap_add_executable(fuzz_make_seeds SOURCES make_seeds.cpp
    DEPS evermap::map evermap::temporal evermap::spectral evermap::vision evermap::io
         evermap::test_store_fixtures evermap::test_synthetic_place mrpt::obs)
  target_include_directories(fuzz_make_seeds PRIVATE ${EVERMAP_MAP_PRIVATE}
    ${PROJECT_SOURCE_DIR}/tests/temporal)
  target_compile_definitions(fuzz_make_seeds PRIVATE EVERMAP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set_target_properties(fuzz_make_seeds PROPERTIES EXCLUDE_FROM_ALL ON)
endif()
