cmake_minimum_required(VERSION 3.25)
project(groove VERSION 0.1.0 DESCRIPTION "Whole-body GRF control for torque-controlled quadrupeds" LANGUAGES CXX)

option(GROOVE_BUILD_TESTS "Build unit and multi-process tests" ON)
option(GROOVE_BUILD_BENCHMARKS "Build Google Benchmark programs" ON)
option(GROOVE_WERROR "Treat warnings as errors (on in CI)" OFF)
# Instrumented configurations, each in its own build folder (see cmake/GrooveHelpers.cmake):
option(GROOVE_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer (make test-asan)" OFF)
option(GROOVE_FUZZ "Build the libFuzzer targets of tests/fuzz; needs clang (make fuzz, make fuzz-ci)" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

find_program(GROOVE_CCACHE ccache)
if(GROOVE_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${GROOVE_CCACHE})
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(urdfdom REQUIRED)        # no version: the Debian package ships no version file
find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(SUNDIALS 6.4 REQUIRED COMPONENTS cvode nvecserial sunmatrixdense sunlinsoldense)
find_program(GROOVE_FASTDDSGEN fastddsgen REQUIRED)

include(cmake/GrooveHelpers.cmake)
groove_enable_instrumentation()  # GROOVE_SANITIZE / GROOVE_FUZZ; nothing in the default build

add_subdirectory(idl)
groove_add_subdirectories(components)
groove_add_subdirectories(hal)
groove_add_subdirectories(apps)

if(GROOVE_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()

# The fuzzers: libFuzzer targets with GROOVE_FUZZ, else replays of their inputs (tests/fuzz).
if(GROOVE_FUZZ OR GROOVE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests/fuzz)
endif()

groove_finalize_benchmarks()
