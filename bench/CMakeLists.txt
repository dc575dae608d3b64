evermap_add_benchmark(core SOURCES bench_core.cpp DEPS evermap::core)
evermap_add_benchmark(io SOURCES bench_io.cpp DEPS evermap::io)
target_compile_definitions(bench_io PRIVATE EVERMAP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
