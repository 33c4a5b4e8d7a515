# plots/: the drawing layer, the figures and `adsbtrack plot`.
adsbtrack_add_test(plots_ticks_test SOURCES plots/ticks_test.cc LIBS adsbtrack_plots)
adsbtrack_add_test(plots_axes_test SOURCES plots/axes_test.cc LIBS adsbtrack_plots)
adsbtrack_add_test(plots_figures_test SOURCES plots/figures_test.cc LIBS adsbtrack_plots)
adsbtrack_add_test(plots_plot_command_test SOURCES plots/plot_command_test.cc
                   LIBS adsbtrack_plots)
if(TARGET adsbtrack)
  add_dependencies(plots_plot_command_test adsbtrack)
endif()
adsbtrack_add_test(plots_study_figures_test SOURCES plots/study_figures_test.cc
                   LIBS adsbtrack_plots)
adsbtrack_add_test(plots_plot_estimates_test SOURCES plots/plot_estimates_test.cc
                   LIBS adsbtrack_plots)
if(TARGET adsbtrack)
  add_dependencies(plots_plot_estimates_test adsbtrack adsbtrack_figures)
endif()
