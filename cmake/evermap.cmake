# evermap's one CMake helper: project-wide flags, module libraries, tests,
# benchmarks and executables. Every target lists its sources explicitly.

include_guard(GLOBAL)

set(EVERMAP_WARNINGS -Wall -Wextra -Wpedantic -Werror)

# Sanitizers apply to everything this project compiles and links.
if(EVERMAP_SANITIZERS)
  list(JOIN EVERMAP_SANITIZERS "," _evermap_san)
  add_compile_options(-fsanitize=${_evermap_san} -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${_evermap_san})
  message(STATUS "evermap: sanitizers ${_evermap_san}")
endif()
if(EVERMAP_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "EVERMAP_FUZZERS needs clang (e.g. CXX=clang++-14)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address)
endif()

# Sources linked into every executable (sanitizer runtime defaults).
set(EVERMAP_EXECUTABLE_SOURCES "${CMAKE_CURRENT_LIST_DIR}/sanitizer_defaults.cpp")

function(_evermap_project_target target)
  target_compile_options(${target} PRIVATE ${EVERMAP_WARNINGS})
  target_compile_features(${target} PUBLIC cxx_std_20)
endfunction()

# evermap_add_module(<name> SOURCES ... [PUBLIC_DEPS ...] [PRIVATE_DEPS ...])
# Declares the library evermap_<name> (alias evermap::<name>) whose public
# headers live in modules/<name>/include/evermap/<name>/.
function(evermap_add_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  if(NOT ARG_SOURCES)
    message(FATAL_ERROR "evermap_add_module(${name}): SOURCES is required")
  endif()
  set(target evermap_${name})
  add_library(${target} STATIC ${ARG_SOURCES})
  add_library(evermap::${name} ALIAS ${target})
  target_include_directories(${target}
    PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(${target} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  _evermap_project_target(${target})
endfunction()

# evermap_add_executable(<target> SOURCES ... DEPS ...)
function(evermap_add_executable target)
  cmake_parse_arguments(ARG "" "OUTPUT_NAME" "SOURCES;DEPS" ${ARGN})
  add_executable(${target} ${ARG_SOURCES} ${EVERMAP_EXECUTABLE_SOURCES})
  target_link_libraries(${target} PRIVATE ${ARG_DEPS})
  if(ARG_OUTPUT_NAME)
    set_target_properties(${target} PROPERTIES OUTPUT_NAME ${ARG_OUTPUT_NAME})
  endif()
  _evermap_project_target(${target})
endfunction()

# evermap_add_test(<name> SOURCES ... DEPS ... [LABELS ...])
# One GoogleTest program; every TEST in it is registered with ctest. Tests
# run from the build directory and find shipped files through the
# EVERMAP_SOURCE_DIR / EVERMAP_BINARY_DIR compile definitions.
function(evermap_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;LABELS" ${ARGN})
  set(target test_${name})
  evermap_add_executable(${target} SOURCES ${ARG_SOURCES}
    DEPS ${ARG_DEPS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${target} PRIVATE
    EVERMAP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    EVERMAP_BINARY_DIR="${PROJECT_BINARY_DIR}")
  include(GoogleTest)
  gtest_discover_tests(${target}
    WORKING_DIRECTORY ${PROJECT_BINARY_DIR}
    DISCOVERY_TIMEOUT 120
    PROPERTIES LABELS "${ARG_LABELS}")
endfunction()

# evermap_add_benchmark(<name> SOURCES ... DEPS ...)
function(evermap_add_benchmark name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  evermap_add_executable(bench_${name} SOURCES ${ARG_SOURCES}
    DEPS ${ARG_DEPS} benchmark::benchmark benchmark::benchmark_main)
endfunction()

# evermap_add_fuzzer(<name> SOURCES ... DEPS ...)
function(evermap_add_fuzzer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(fuzz_${name} ${ARG_SOURCES} ${EVERMAP_EXECUTABLE_SOURCES})
  target_link_libraries(fuzz_${name} PRIVATE ${ARG_DEPS})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  _evermap_project_target(fuzz_${name})
endfunction()
