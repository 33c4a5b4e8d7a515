# cli/: every command through the adsbtrack binary (ADSBTRACK_BINARY), and the robustness
# suite, one test per class of hostile input.
adsbtrack_add_test(cli_test
  SOURCES
    cli/cli_crossval_test.cc
    cli/cli_filter_connect_test.cc
    cli/cli_filter_modes_test.cc
    cli/cli_filter_outputs_test.cc
    cli/cli_filter_real_dev_test.cc
    cli/cli_filter_test.cc
    cli/cli_help_test.cc
    cli/cli_plot_estimates_test.cc
    cli/cli_plot_test.cc
    cli/cli_study_test.cc
    cli/cli_train_test.cc
    cli/cli_track_test.cc
    cli/cli_tune_test.cc
    cli/robustness_io_test.cc
    cli/robustness_test.cc
  LIBS adsbtrack_tuning adsbtrack_plots adsbtrack_core)
add_dependencies(cli_test adsbtrack)
if(TARGET adsbtrack_figures)
  add_dependencies(cli_test adsbtrack_figures)
endif()
