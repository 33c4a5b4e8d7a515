# Robustness suites: one test per class of hostile input (tests/robustness/robustness_test.cc),
# mostly through the adsbtrack binary.
adsbtrack_add_test(robustness_test
  SOURCES robustness/robustness_test.cc
  LIBS adsbtrack_plots adsbtrack_core)
add_dependencies(robustness_test adsbtrack)
