# Build helpers shared by every folder. One way to declare a component, an executable,
# a test and a benchmark, so flags, output folders and labels are set in one place.

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(GROOVE_SOURCE_ROOT ${CMAKE_SOURCE_DIR})

set(GROOVE_EXCLUDE_DIRS "" CACHE STRING
  "Folders (relative to the source root, e.g. hal/sim;tests/unit/sim) left out of a partial build")

# Instrumented builds, each configured in its own folder; the default build is not affected.
#   GROOVE_SANITIZE  every target with ASan + UBSan (any compiler); a report aborts the program.
#   GROOVE_FUZZ      clang only: every target with libFuzzer coverage + ASan + UBSan, so the
#                    fuzzers of tests/fuzz see inside the libraries they call (they add
#                    -fsanitize=fuzzer when they link).
# Called from the top level before any target is declared.
function(groove_enable_instrumentation)
  set(sanitizers address,undefined)
  if(GROOVE_FUZZ)
    if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
      message(FATAL_ERROR "GROOVE_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++ "
                          "(the compiler here is ${CMAKE_CXX_COMPILER_ID})")
    endif()
    set(sanitizers fuzzer-no-link,${sanitizers})
    # The generated *TypeObject.h has `using namespace eprosima::fastrtps::types;`, whose
    # operator==(T, const ReturnCode_t&) makes clang's C++20 reversed-operator lookup ambiguous in
    # fastcdr/Cdr.h when Cdr.h comes after it (gcc accepts it). Cdr.h first in every file avoids it.
    add_compile_options(-include fastcdr/Cdr.h)
  elseif(NOT GROOVE_SANITIZE)
    return()
  endif()
  add_compile_options(-fsanitize=${sanitizers} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endfunction()

# Adds every immediate child folder of PARENT that has a CMakeLists.txt, in name order.
function(groove_add_subdirectories parent)
  file(RELATIVE_PATH parent_from_root ${GROOVE_SOURCE_ROOT} ${CMAKE_CURRENT_SOURCE_DIR}/${parent})
  file(GLOB children LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/${parent}
       ${CMAKE_CURRENT_SOURCE_DIR}/${parent}/*)
  list(SORT children)
  foreach(child IN LISTS children)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${parent}/${child}/CMakeLists.txt
       AND NOT "${parent_from_root}/${child}" IN_LIST GROOVE_EXCLUDE_DIRS)
      add_subdirectory(${parent}/${child})
    endif()
  endforeach()
endfunction()

function(groove_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  if(GROOVE_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# groove_add_component(<name> SOURCES ... [DEPS ...] [PRIVATE_DEPS ...])
# Creates library groove_<name> (alias groove::<name>) with include/ as its public header root.
# Header-only components pass no SOURCES.
function(groove_add_component name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
  if(ARG_SOURCES)
    add_library(groove_${name} STATIC ${ARG_SOURCES})
    target_include_directories(groove_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
    target_link_libraries(groove_${name} PUBLIC ${ARG_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
    groove_set_warnings(groove_${name})
  else()
    add_library(groove_${name} INTERFACE)
    target_include_directories(groove_${name} INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
    target_link_libraries(groove_${name} INTERFACE ${ARG_DEPS})
  endif()
  add_library(groove::${name} ALIAS groove_${name})
endfunction()

# groove_add_executable(<name> SOURCES ... [DEPS ...]): a program in build/bin/.
function(groove_add_executable name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS})
  groove_set_warnings(${name})
endfunction()

# groove_add_unit_test(<name> SOURCES ... [DEPS ...] [LABELS ...]): a GoogleTest program whose
# cases CTest lists one by one, labelled `unit` (plus LABELS).
function(groove_add_unit_test name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;DEPS;LABELS" ${ARGN})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 120)
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest_main GTest::gmock)
  target_compile_definitions(${name} PRIVATE
    GROOVE_SOURCE_DIR="${GROOVE_SOURCE_ROOT}" GROOVE_BINARY_DIR="${CMAKE_BINARY_DIR}"
    GROOVE_TEST_DATA_DIR="${GROOVE_SOURCE_ROOT}/tests/data")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  groove_set_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST
    PROPERTIES LABELS "unit;${ARG_LABELS}" TIMEOUT ${ARG_TIMEOUT}
               ENVIRONMENT "FASTRTPS_DEFAULT_PROFILES_FILE=${GROOVE_SOURCE_ROOT}/deploy/dds/localhost.xml")
endfunction()

# groove_add_benchmark(<name> SOURCES ... [DEPS ...]): a Google Benchmark program that
# `make bench` (target `bench`) runs.
function(groove_add_benchmark name)
  if(NOT GROOVE_BUILD_BENCHMARKS)
    return()
  endif()
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  find_package(benchmark REQUIRED)
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE GROOVE_SOURCE_DIR="${GROOVE_SOURCE_ROOT}")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
  groove_set_warnings(${name})
  groove_add_bench_command(${name} COMMAND $<TARGET_FILE:${name}> --benchmark_repetitions=5
                           --benchmark_report_aggregates_only=true DEPENDS ${name})
endfunction()

# groove_add_bench_command(<label> COMMAND ... [DEPENDS targets...]): one more step of `make bench`.
function(groove_add_bench_command label)
  cmake_parse_arguments(ARG "" "" "COMMAND;DEPENDS" ${ARGN})
  set_property(GLOBAL APPEND PROPERTY GROOVE_BENCH_STEPS ${label})
  set_property(GLOBAL PROPERTY GROOVE_BENCH_COMMAND_${label} "${ARG_COMMAND}")
  set_property(GLOBAL APPEND PROPERTY GROOVE_BENCH_DEPENDS ${ARG_DEPENDS})
endfunction()

function(groove_finalize_benchmarks)
  get_property(steps GLOBAL PROPERTY GROOVE_BENCH_STEPS)
  get_property(deps GLOBAL PROPERTY GROOVE_BENCH_DEPENDS)
  set(commands COMMAND ${CMAKE_COMMAND} -E echo "groove benchmarks: ${steps}")
  foreach(step IN LISTS steps)
    get_property(cmd GLOBAL PROPERTY GROOVE_BENCH_COMMAND_${step})
    list(APPEND commands COMMAND ${CMAKE_COMMAND} -E echo "== bench: ${step}" COMMAND ${cmd})
  endforeach()
  add_custom_target(bench ${commands} DEPENDS ${deps} USES_TERMINAL
    WORKING_DIRECTORY ${CMAKE_BINARY_DIR} VERBATIM)
endfunction()
