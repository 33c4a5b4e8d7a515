# Google Benchmark targets (build/bin/*_benchmark); docs/performance.md quotes their figures.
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
# The live tracker from a loopback socket: lines/s, read -> written latency at 10,000
# lines/s, memory over an hour of accelerated replay (docs/performance.md, "Live tracking").
add_executable(track_benchmark track_benchmark.cc)
target_link_libraries(track_benchmark PRIVATE adsbtrack_core benchmark::benchmark
                      adsbtrack_warnings adsbtrack_inlining)

# The IMM smoother: its backward pass per step and filter --smooth's whole run.
add_executable(imm_smoother_benchmark imm_smoother_benchmark.cc)
target_link_libraries(imm_smoother_benchmark PRIVATE adsbtrack_core benchmark::benchmark
                      adsbtrack_warnings adsbtrack_inlining)

# The OpenSky and SBS-1 file readers on 10^5 lines from memory (lines per second).
add_executable(reader_benchmark reader_benchmark.cc)
target_link_libraries(reader_benchmark PRIVATE adsbtrack_core benchmark::benchmark
                      adsbtrack_warnings adsbtrack_inlining)
