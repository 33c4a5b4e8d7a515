# plots/: the drawing layer and the figures.
adsbtrack_add_test(plots_test
  SOURCES
    plots/axes_test.cc
    plots/estimate_figures_test.cc
    plots/estimate_index_test.cc
    plots/estimate_rows_test.cc
    plots/figures_test.cc
    plots/map_frame_test.cc
    plots/study_figures_test.cc
    plots/tick_formats_test.cc
    plots/ticks_test.cc
    plots/units_test.cc
  LIBS adsbtrack_plots)
