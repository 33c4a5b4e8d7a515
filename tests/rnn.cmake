# The noise-parameter network: inference (core/rnn) and training maths (tuning).
adsbtrack_add_test(rnn_network_test SOURCES rnn/network_test.cc LIBS adsbtrack_core)
adsbtrack_add_test(rnn_sigma_mapping_test SOURCES rnn/sigma_mapping_test.cc
                   LIBS adsbtrack_core Ceres::ceres)
adsbtrack_add_test(rnn_model_file_test SOURCES rnn/model_file_test.cc LIBS adsbtrack_core)
adsbtrack_add_test(rnn_backward_test SOURCES rnn/rnn_backward_test.cc LIBS adsbtrack_tuning)
adsbtrack_add_test(rnn_adam_test SOURCES rnn/adam_test.cc LIBS adsbtrack_tuning)
# RNN-enhanced filter: the online provider, end-to-end training, the train command.
adsbtrack_add_test(rnn_provider_test SOURCES rnn/rnn_provider_test.cc LIBS adsbtrack_tuning)
adsbtrack_add_test(rnn_train_gradient_test SOURCES rnn/rnn_train_gradient_test.cc
                   LIBS adsbtrack_tuning)
adsbtrack_add_test(rnn_train_run_test SOURCES rnn/rnn_train_run_test.cc LIBS adsbtrack_tuning)
adsbtrack_add_test(rnn_features_test SOURCES rnn/rnn_features_test.cc LIBS adsbtrack_tuning)
adsbtrack_add_test(rnn_track_scaling_test SOURCES rnn/track_scaling_test.cc LIBS adsbtrack_tuning)
adsbtrack_add_test(rnn_train_cli_test SOURCES rnn/rnn_train_cli_test.cc LIBS adsbtrack_tuning)
add_dependencies(rnn_train_cli_test adsbtrack)
