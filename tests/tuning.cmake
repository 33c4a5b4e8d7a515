# Oracle / joint-fit / likelihood tuning of the IMM-KF parameters (tuning/).
adsbtrack_add_test(tuning_rmse_objective_test SOURCES tuning/rmse_objective_test.cc
                   LIBS adsbtrack_tuning)
adsbtrack_add_test(tuning_multi_start_test SOURCES tuning/multi_start_test.cc
                   LIBS adsbtrack_tuning)
adsbtrack_add_test(tuning_bfgs_polish_test SOURCES tuning/bfgs_polish_test.cc
                   LIBS adsbtrack_tuning)
adsbtrack_add_test(tuning_oracle_test SOURCES tuning/oracle_test.cc LIBS adsbtrack_tuning)
adsbtrack_add_test(tuning_rmse_dispatch_test SOURCES tuning/rmse_dispatch_test.cc
                   LIBS adsbtrack_tuning)
adsbtrack_depend_on_isa_modules(tuning_rmse_dispatch_test)
adsbtrack_add_test(tuning_perturbation_cloud_test SOURCES tuning/perturbation_cloud_test.cc
  LIBS adsbtrack_tuning)
adsbtrack_add_test(tuning_likelihood_test SOURCES tuning/likelihood_test.cc
                   LIBS adsbtrack_tuning)
adsbtrack_add_test(tuning_cli_tune_test SOURCES tuning/cli_tune_test.cc LIBS adsbtrack_tuning)
add_dependencies(tuning_cli_tune_test adsbtrack)
