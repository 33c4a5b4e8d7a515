# adsbtrack: IMM-KF / RNN-enhanced IMM-KF UAV tracking from ADS-B, with the oracle
# tuning, the benchmark harness and off-screen figures. Debian packages only.
cmake_minimum_required(VERSION 3.22)
project(adsbtrack VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(ADSBTRACK_BUILD_TESTS "Build the GoogleTest suites" ON)
option(ADSBTRACK_BUILD_BENCHMARKS "Build the Google Benchmark targets" ON)
option(ADSBTRACK_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ADSBTRACK_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
option(ADSBTRACK_NATIVE "Tune our targets for the building CPU (-march=native): the filter's
  12x12 products vectorise with AVX2/FMA; results are then reproducible on that CPU kind" OFF)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Ceres 2.1 REQUIRED)
find_package(glog REQUIRED)
find_package(gflags REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs calib3d)
# cmake/FindGeographicLib.cmake: the imported target GeographicLib::GeographicLib.
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
find_package(GeographicLib 2 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Threads REQUIRED)

# Warnings on our targets only (never global flags): every target of ours links
# adsbtrack_warnings, and nothing else is in it.
add_library(adsbtrack_warnings INTERFACE)
target_compile_options(adsbtrack_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast -Wcast-align
  -Wunused -Woverloaded-virtual -Wnull-dereference -Wdouble-promotion -Wformat=2)

# How the whole project is compiled: the instruction set (ADSBTRACK_NATIVE) and the
# instrumentation (ADSBTRACK_SANITIZE, ADSBTRACK_FUZZ). These are properties of the build, not
# of a target, so they are directory options that every target below inherits (every
# translation unit here is ours); a project that includes this one with add_subdirectory
# does not get them.
if(ADSBTRACK_NATIVE)
  include(CheckCXXCompilerFlag)
  check_cxx_compiler_flag(-march=native ADSBTRACK_HAVE_MARCH_NATIVE)
  if(ADSBTRACK_HAVE_MARCH_NATIVE)
    add_compile_options(-march=native)
    # GCC 12 reports false -Wmaybe-uninitialized inside its own AVX-512 intrinsics headers
    # whenever Eigen vectorises exp/tanh (GCC bug 105593, fixed in GCC 13).
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
      target_compile_options(adsbtrack_warnings INTERFACE -Wno-maybe-uninitialized)
    endif()
  endif()
endif()
# AddressSanitizer and UndefinedBehaviorSanitizer; with ADSBTRACK_FUZZ also libFuzzer's
# coverage instrumentation (without it the fuzzer is blind inside the readers). One build can
# have both: the suites then run instrumented (the ASan runtime provides the coverage
# callbacks), and only the fuzz executables link libFuzzer's main (tests/fuzz.cmake).
if(ADSBTRACK_FUZZ AND NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "ADSBTRACK_FUZZ needs clang (libFuzzer): configure with CXX=clang++")
endif()
if(ADSBTRACK_SANITIZE OR ADSBTRACK_FUZZ)
  set(adsbtrack_sanitizers address,undefined)
  if(ADSBTRACK_FUZZ)
    set(adsbtrack_sanitizers fuzzer-no-link,${adsbtrack_sanitizers})
  endif()
  add_compile_options(-fsanitize=${adsbtrack_sanitizers} -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# The targets whose hot path is the templated filter: the tuning library (ceres::Jet<double,
# 12>: the tuners, the RNN trainer), RunImm on double (core/track/run_imm.cc) and the filter
# benchmarks. Every Jet operation is a 12-vector Eigen expression; under GCC's default growth
# limits the inliner stops inside the filter's long functions and leaves those expressions as
# out-of-line calls. Raising the limits inlines them: faster Jacobian passes, training and
# IMM steps, for longer compiles of these translation units (docs/performance.md, "Design
# decisions the figures justify"). Inlining does not change the arithmetic (no -ffast-math, no
# FMA in the portable ISA): same bits.
set(ADSBTRACK_INLINING_OPTIONS "")
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set(ADSBTRACK_INLINING_OPTIONS
    --param=max-inline-insns-single=2000 --param=max-inline-insns-auto=500
    --param=large-function-growth=2000 --param=inline-unit-growth=2000)
endif()
add_library(adsbtrack_inlining INTERFACE)
target_compile_options(adsbtrack_inlining INTERFACE ${ADSBTRACK_INLINING_OPTIONS})

# The git revision recorded in model files and results.
execute_process(COMMAND git rev-parse --short=12 HEAD
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} OUTPUT_VARIABLE ADSBTRACK_GIT_REVISION
  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT ADSBTRACK_GIT_REVISION)
  set(ADSBTRACK_GIT_REVISION "unknown")
endif()

add_subdirectory(core)
add_subdirectory(data)
add_subdirectory(tuning)
add_subdirectory(plots)
add_subdirectory(bench)
add_subdirectory(cli)

# The Python module (python/): on by default when pybind11 is found. Debian's interpreter
# (/usr/bin/python3, the one python3-numpy and python3-pandas install into) unless
# Python_EXECUTABLE says otherwise: a python3 earlier on PATH may lack them.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 CONFIG QUIET)
option(ADSBTRACK_BUILD_PYTHON "Build the Python module (pybind11, numpy, pandas)" ${pybind11_FOUND})
if(ADSBTRACK_BUILD_PYTHON)
  add_subdirectory(python)
endif()

# cmake --install: executable, libraries, headers and the CMake package.
include(${CMAKE_CURRENT_SOURCE_DIR}/cmake/install.cmake)

if(ADSBTRACK_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
