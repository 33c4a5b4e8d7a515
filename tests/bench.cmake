# Bench suites: the CI regression gate.
adsbtrack_add_test(bench_regression_gate_test
  SOURCES bench/regression_gate_test.cc
  LIBS adsbtrack_gate adsbtrack_core)

# The study's statistics, methods and command.
adsbtrack_add_test(bench_bootstrap_test
  SOURCES bench/bootstrap_test.cc
  LIBS adsbtrack_bench)
adsbtrack_add_test(bench_methods_test
  SOURCES bench/methods_test.cc
  LIBS adsbtrack_bench adsbtrack_tuning adsbtrack_core)
adsbtrack_add_test(bench_study_cli_test
  SOURCES bench/study_cli_test.cc
  LIBS adsbtrack_core)
adsbtrack_add_test(bench_results_markdown_test
  SOURCES bench/results_markdown_test.cc
  LIBS adsbtrack_bench adsbtrack_core)
