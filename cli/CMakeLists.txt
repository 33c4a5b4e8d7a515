# The command-line front end: the one executable, build/bin/adsbtrack. main.cc dispatches
# to the command table (commands.cc); each command's flags and run function live in
# cli_<command>.cc, the flags that several commands share in cli_flags.cc.
add_executable(adsbtrack
  main.cc
  commands.cc
  cli_flags.cc
  stop_signals.cc
  cli_filter.cc
  filter_connect.cc
  cli_track.cc
  cli_simulate.cc
  cli_plot.cc
  cli_tune.cc
  cli_train.cc
  cli_bench.cc
  cli_gate.cc
  cli_study.cc
  cli_crossval.cc
)
# No OpenCV here: the figures come from the plugin built alongside (plots/figures_plugin.h).
target_link_libraries(adsbtrack PRIVATE adsbtrack_bench adsbtrack_gate adsbtrack_figures_loader
                      adsbtrack_tuning adsbtrack_data adsbtrack_core gflags glog::glog
                      ${CMAKE_DL_LIBS} adsbtrack_warnings)
add_dependencies(adsbtrack adsbtrack_figures)
adsbtrack_depend_on_isa_modules(adsbtrack)
