# tuning/: oracle, joint fit, likelihood, the RNN's training maths and trainer.
adsbtrack_add_test(tuning_test
  SOURCES
    tuning/adam_test.cc
    tuning/bfgs_polish_test.cc
    tuning/likelihood_fit_test.cc
    tuning/multi_start_test.cc
    tuning/oracle_test.cc
    tuning/perturbation_cloud_test.cc
    tuning/rmse_dispatch_test.cc
    tuning/rmse_objective_test.cc
    tuning/rnn_backward_test.cc
    tuning/rnn_trainer_features_test.cc
    tuning/rnn_trainer_gradient_test.cc
    tuning/rnn_trainer_test.cc
    tuning/search_settings_test.cc
    tuning/tune_result_test.cc
  LIBS adsbtrack_tuning)
adsbtrack_depend_on_isa_modules(tuning_test)
