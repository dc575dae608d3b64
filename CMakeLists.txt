cmake_minimum_required(VERSION 3.22)
project(evermap VERSION 0.1.0 LANGUAGES CXX)

# ---------------------------------------------------------------------------
# Options
# ---------------------------------------------------------------------------
option(EVERMAP_TESTS "Build the GoogleTest suites (run with ctest)" ON)
option(EVERMAP_BENCHMARKS "Build the Google Benchmark programs in bench/" ON)
option(EVERMAP_FUZZERS "Build libFuzzer targets (needs clang and libclang-rt-14-dev)" OFF)
set(EVERMAP_SANITIZERS "" CACHE STRING
    "Semicolon-separated sanitizers for project code, e.g. address;undefined")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

find_program(EVERMAP_CCACHE ccache)
if(EVERMAP_CCACHE)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${EVERMAP_CCACHE}")
endif()

# ---------------------------------------------------------------------------
# Dependencies: all from Debian packages (scripts/setup.sh installs them).
# Found once, here; modules link the imported targets they need.
# ---------------------------------------------------------------------------
find_package(Threads REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(mrpt-config REQUIRED)
find_package(mrpt-system REQUIRED)
find_package(mrpt-io REQUIRED)
find_package(mrpt-serialization REQUIRED)
find_package(mrpt-obs REQUIRED)
find_package(mrpt-maps REQUIRED)
find_package(mrpt-slam REQUIRED)
find_package(mrpt-graphs REQUIRED)
find_package(mrpt-nav REQUIRED)
find_package(mrpt-kinematics REQUIRED)
find_package(mrpt-hwdrivers REQUIRED)
find_package(mrpt-img REQUIRED)
find_package(mrpt-opengl REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs features2d calib3d)
find_package(Ceres REQUIRED)
find_package(octomap REQUIRED)
find_package(opengv REQUIRED)
find_package(embree 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(ZLIB REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)

include(cmake/evermap.cmake)

if(EVERMAP_TESTS)
  find_package(GTest REQUIRED)
  enable_testing()
endif()
if(EVERMAP_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()

add_subdirectory(modules/core)
add_subdirectory(modules/io)
add_subdirectory(modules/spectral)
add_subdirectory(modules/vision)
add_subdirectory(modules/temporal)
add_subdirectory(modules/memory)
add_subdirectory(modules/map)
add_subdirectory(modules/navigation)
add_subdirectory(modules/export)
add_subdirectory(modules/sim)
add_subdirectory(modules/eval)
add_subdirectory(app)
if(EVERMAP_TESTS)
  add_subdirectory(tests)
endif()
if(EVERMAP_BENCHMARKS)
  add_subdirectory(bench)
endif()
# Fuzz targets: seeded-mutation ctests (label "fuzz") with the tests, the
# libFuzzer executables with EVERMAP_FUZZERS (fuzz/CMakeLists.txt).
if(EVERMAP_TESTS OR EVERMAP_FUZZERS)
  add_subdirectory(fuzz)
endif()
