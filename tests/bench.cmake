# Bench suites: the CI regression gate.
adsbtrack_add_test(bench_regression_gate_test
  SOURCES bench/regression_gate_test.cc
  LIBS adsbtrack_gate adsbtrack_core)
