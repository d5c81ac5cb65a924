cmake_minimum_required(VERSION 3.25)
project(SpudLab VERSION 0.1.0 LANGUAGES CXX)

# SpudLab: identification of jack-up support fixity from 1:210 model tests.
# Folders are one library target each (see docs/ARCHITECTURE.md):
#   core/         spudlab_core         structural model, analyses, DSP, session (no Qt)
#   acquisition/  spudlab_acquisition  oscilloscope import, excitation signals (no Qt)
#   calibration/  spudlab_calibration  static/impact fits, model updating (no Qt)
#   app/          spudlab-cli, spudlab front ends

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(BUILD_TESTING "Build the test suite" ON)
option(SPUDLAB_BUILD_BENCH "Build the Google Benchmark suite" ON)
set(SPUDLAB_SANITIZE "" CACHE STRING "Comma-separated sanitizers, e.g. address,undefined")
option(SPUDLAB_FUZZ "Build the libFuzzer targets of tests/fuzz (clang; instruments every library)" OFF)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(SpudlabHelpers)

# Sanitizer build of the whole project and test suite: any list -fsanitize= takes.
# -fno-sanitize-recover=all makes every report (UBSan's too) end the process, so that a
# report fails its test instead of scrolling past.
if(SPUDLAB_SANITIZE)
  if(SPUDLAB_FUZZ)
    message(FATAL_ERROR "SPUDLAB_FUZZ already builds with address,undefined; leave SPUDLAB_SANITIZE empty")
  endif()
  # Under GCC's __SANITIZE_ADDRESS__ Eigen stops trusting glibc's aligned malloc and uses its
  # handmade aligned allocator, while Debian's unsanitized libceres and libpagmo use plain
  # malloc. An Eigen block allocated on one side and freed on the other is a bad free in
  # this build only: a ceres::Manifold's covariance, pagmo::cmaes's members (its inline
  # destructor runs here). ASan's malloc is 16-byte aligned like glibc's (checked over 5,000
  # sizes), so every translation unit is told so, as the libraries were built.
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
  add_compile_options(-fsanitize=${SPUDLAB_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${SPUDLAB_SANITIZE} -fno-sanitize-recover=all)
endif()
# libFuzzer build (tests/fuzz): libraries get coverage instrumentation and ASan+UBSan;
# only the fuzz executables link libFuzzer's main.
if(SPUDLAB_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "SPUDLAB_FUZZ needs clang (-DCMAKE_CXX_COMPILER=clang++), not ${CMAKE_CXX_COMPILER_ID}")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
add_compile_options(-Wall -Wextra -Wpedantic)
# Nothing here reads errno after a math call; without this flag GCC keeps std::sqrt scalar
# (a call to set errno for negative arguments) and the vectorised loops of the fitness
# evaluations stay scalar. Results are unchanged: IEEE sqrt is the same instruction.
add_compile_options(-fno-math-errno)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)
pkg_check_modules(SNDFILE REQUIRED IMPORTED_TARGET sndfile)
find_package(Ceres REQUIRED)
find_package(Pagmo REQUIRED)
find_package(Threads REQUIRED)

# Where the bundled resources live, for the tests and the uninstalled executables.
set(SPUDLAB_RESOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/resources")
# Where the lab's shared reference files live (real oscilloscope exports, spec).
set(SPUDLAB_SHARED_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared" CACHE PATH "The shared/ folder beside the checkout")

add_subdirectory(core)
add_subdirectory(acquisition)
add_subdirectory(calibration)
add_subdirectory(tools)
add_subdirectory(app)

if(BUILD_TESTING)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(SPUDLAB_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(SPUDLAB_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  endif()
endif()
