# GoogleTest suites registered with CTest. tests/ mirrors the sources: tests/<path>/<stem>_test.cc
# tests <path>/<stem>.{h,cc}, and tests/cli/ the commands. Each area's suites are listed in
# tests/<area>.cmake, one executable per folder.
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
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

foreach(module core cli data tuning plots bench fuzz layers python install)
  include(${CMAKE_CURRENT_SOURCE_DIR}/${module}.cmake)
endforeach()
