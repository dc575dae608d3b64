# Build with: CXX=clang++-14 cmake -S . -B build-fuzz -DEVERMAP_FUZZERS=ON
# Run e.g.:   build-fuzz/fuzz/fuzz_container -max_total_time=60 \
#               -artifact_prefix=build-fuzz/artifacts/ build-fuzz/corpus/
# (corpora and crash inputs stay in the ignored build-fuzz/; minimise a
# finding into a regression input under tests/data/ that a test replays).
evermap_add_fuzzer(container SOURCES fuzz_container.cpp DEPS evermap::core)
evermap_add_fuzzer(ini SOURCES fuzz_ini.cpp DEPS evermap::core)
evermap_add_fuzzer(timeline SOURCES fuzz_timeline.cpp DEPS evermap::spectral)
evermap_add_fuzzer(model SOURCES fuzz_model.cpp DEPS evermap::spectral)
evermap_add_fuzzer(rawlog SOURCES fuzz_rawlog.cpp DEPS evermap::io)
evermap_add_fuzzer(view SOURCES fuzz_view.cpp DEPS evermap::vision)
