# The one executable, build/bin/adsbtrack, and the Google Benchmark targets.
add_executable(adsbtrack
  main.cc
  commands.cc
  cli_flags.cc
  cli_filter.cc
  cli_simulate.cc
  cli_plot.cc
  cli_tune.cc
  cli_train.cc
  cli_bench.cc
  cli_gate.cc
  figures_loader.cc
  git_revision.cc
  harness.cc
  regression_gate.cc
)
target_compile_definitions(adsbtrack PRIVATE
  ADSBTRACK_GIT_REVISION="${ADSBTRACK_GIT_REVISION}")
# No OpenCV here: the figures come from the plugin built alongside (plots/figures_plugin.h).
target_link_libraries(adsbtrack PRIVATE adsbtrack_tuning adsbtrack_data adsbtrack_core gflags
                      glog::glog ${CMAKE_DL_LIBS} adsbtrack_warnings)
add_dependencies(adsbtrack adsbtrack_figures)
adsbtrack_depend_on_isa_modules(adsbtrack)

if(ADSBTRACK_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  # The full RNN-enhanced IMM-KF per measurement (provider + filter), against the empirical one.
  add_executable(rnn_filter_benchmark rnn_filter_benchmark.cc)
  target_link_libraries(rnn_filter_benchmark PRIVATE adsbtrack_tuning benchmark::benchmark
                        adsbtrack_warnings adsbtrack_inlining)
  # One IMM step and a 10^5-step flight (steps per second).
  add_executable(imm_benchmark imm_benchmark.cc)
  target_link_libraries(imm_benchmark PRIVATE adsbtrack_core benchmark::benchmark
                        adsbtrack_warnings adsbtrack_inlining)
  adsbtrack_depend_on_isa_modules(imm_benchmark)
  # Network inference cost per measurement (LSTM step, heads), double and float.
  add_executable(rnn_benchmark rnn_benchmark.cc)
  target_link_libraries(rnn_benchmark PRIVATE adsbtrack_core benchmark::benchmark
                        adsbtrack_warnings)
  # One oracle solve (multi-start LM through the Jet filter) of a 1000-step flight.
  add_executable(oracle_benchmark oracle_benchmark.cc)
  target_link_libraries(oracle_benchmark PRIVATE adsbtrack_tuning benchmark::benchmark
                        adsbtrack_warnings)
  adsbtrack_depend_on_isa_modules(oracle_benchmark)
endif()
