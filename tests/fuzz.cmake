# Fuzzing: the per-reader entry points (tests/fuzz/fuzz_targets.h), the regression replay of
# every seed and recorded crash (always built and run by CTest), and, with ADSBTRACK_FUZZ=ON
# and clang, one libFuzzer executable per reader, build/bin/fuzz_<target> (.ci/fuzz runs them).
set(ADSBTRACK_FUZZ_TARGETS
  flight_csv cartesian_csv opensky sbs params_json dataset_manifest model_file load_tracks
  results_json axis_ticks line_splitter feed_stream
  estimate_figures avr beast live_avr live_beast live_auto feed_recorder)

add_library(adsbtrack_fuzz_targets STATIC ${CMAKE_CURRENT_LIST_DIR}/fuzz/fuzz_targets.cc)
target_link_libraries(adsbtrack_fuzz_targets PUBLIC adsbtrack_core adsbtrack_gate adsbtrack_plots
                      PRIVATE adsbtrack_warnings)

adsbtrack_add_test(fuzz_regression_test
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/fuzz/fuzz_regression_test.cc
  LIBS adsbtrack_fuzz_targets)

if(ADSBTRACK_FUZZ)
  # Every target of ours carries the coverage instrumentation and the sanitizers
  # (CMakeLists.txt); libFuzzer's main (-fsanitize=fuzzer) only the fuzz executables.
  foreach(target ${ADSBTRACK_FUZZ_TARGETS})
    add_executable(fuzz_${target} ${CMAKE_CURRENT_LIST_DIR}/fuzz/${target}_fuzzer.cc)
    target_link_libraries(fuzz_${target} PRIVATE adsbtrack_fuzz_targets adsbtrack_warnings)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  endforeach()
  add_custom_target(adsbtrack_fuzzers)
  foreach(target ${ADSBTRACK_FUZZ_TARGETS})
    add_dependencies(adsbtrack_fuzzers fuzz_${target})
  endforeach()
endif()
