# Google Benchmark targets (build/bin/*_benchmark); docs/performance.md quotes their figures.
find_package(benchmark REQUIRED)

# adsbtrack_benchmark(NAME LIBRARY [INLINING] [ISA]): build/bin/NAME from NAME.cc, linked
# with LIBRARY and Google Benchmark; INLINING adds adsbtrack_inlining, ISA the instruction-set
# modules it loads at run time.
function(adsbtrack_benchmark name library)
  cmake_parse_arguments(PARSE_ARGV 2 arg "INLINING;ISA" "" "")
  add_executable(${name} ${name}.cc)
  target_link_libraries(${name} PRIVATE ${library} benchmark::benchmark adsbtrack_warnings)
  if(arg_INLINING)
    target_link_libraries(${name} PRIVATE adsbtrack_inlining)
  endif()
  if(arg_ISA)
    adsbtrack_depend_on_isa_modules(${name})
  endif()
endfunction()

# The full RNN-enhanced IMM-KF per measurement (provider + filter), against the empirical one.
adsbtrack_benchmark(rnn_filter_benchmark adsbtrack_tuning INLINING)
# One IMM step and a 10^5-step flight (steps per second).
adsbtrack_benchmark(imm_benchmark adsbtrack_core INLINING ISA)
# Network inference cost per measurement (LSTM step, heads), double and float.
adsbtrack_benchmark(rnn_benchmark adsbtrack_core)
# One oracle solve (multi-start LM through the Jet filter) of a 1000-step flight.
adsbtrack_benchmark(oracle_benchmark adsbtrack_tuning ISA)
# The live tracker from a loopback socket: lines/s, read -> written latency at 10,000
# lines/s, memory over an hour of accelerated replay (docs/performance.md, "Live tracking").
adsbtrack_benchmark(track_benchmark adsbtrack_core INLINING)
# The IMM smoother: its backward pass per step and filter --smooth's whole run.
adsbtrack_benchmark(imm_smoother_benchmark adsbtrack_core INLINING)
# The OpenSky and SBS-1 file readers on 10^5 lines from memory (lines per second).
adsbtrack_benchmark(reader_benchmark adsbtrack_core INLINING)
