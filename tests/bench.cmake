# bench/: the harness's statistics, methods and report, and the CI regression gate.
adsbtrack_add_test(bench_test
  SOURCES
    bench/gate/regression_gate_test.cc
    bench/harness/bootstrap_test.cc
    bench/harness/crossval_test.cc
    bench/harness/harness_test.cc
    bench/harness/methods_test.cc
  LIBS adsbtrack_bench adsbtrack_gate adsbtrack_tuning adsbtrack_core)
