# GoogleTest suites registered with CTest. tests/ mirrors the sources: tests/<path>/<stem>_test.cc
# tests <path>/<stem>.{h,cc}, and tests/cli/ the commands. Each area's suites are listed in
# tests/<area>.cmake, one executable per folder.

# A test's time limit. The sanitize tree (.ci/sanitize) instruments every target with ASan,
# UBSan and libFuzzer's coverage, which multiplies the time of the CLI tests that tune or run
# a quick study several times over; there the limit is three times longer.
set(ADSBTRACK_TEST_TIMEOUT_S 600)
if(ADSBTRACK_SANITIZE OR ADSBTRACK_FUZZ)
  set(ADSBTRACK_TEST_TIMEOUT_S 1800)
endif()
function(adsbtrack_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main
                        adsbtrack_warnings)
  # Test code at -O1 in Release builds: these Eigen-heavy files compile in markedly less time
  # (docs/performance.md, "CI"), and the library under test keeps -O3.
  # Without -march the results are the same bits: GCC reorders no floating point without
  # -ffast-math and baseline x86-64 has no FMA to contract into (with ADSBTRACK_NATIVE it
  # has, so there the tests keep the library's level).
  if(NOT ADSBTRACK_NATIVE)
    target_compile_options(${name} PRIVATE $<$<CONFIG:Release>:-O1>)
  endif()
  target_compile_definitions(${name} PRIVATE
    ADSBTRACK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    ADSBTRACK_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared"
    ADSBTRACK_BINARY="$<TARGET_FILE:adsbtrack>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT ${ADSBTRACK_TEST_TIMEOUT_S})
endfunction()

foreach(module core cli data tuning plots bench fuzz layers python install)
  include(${CMAKE_CURRENT_SOURCE_DIR}/${module}.cmake)
endforeach()
