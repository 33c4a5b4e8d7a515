# Core suites: models, KF, IMM, geodesy, readers of the project's own formats, CLI.
adsbtrack_add_test(core_imm_reference_test
  SOURCES core/imm_reference_test.cc
  LIBS adsbtrack_core)
adsbtrack_add_test(core_imm_textbook_test SOURCES core/imm_textbook_test.cc LIBS adsbtrack_core)
adsbtrack_add_test(core_motion_model_test SOURCES core/motion_model_test.cc LIBS adsbtrack_core)
adsbtrack_add_test(core_imm_filter_test SOURCES core/imm_filter_test.cc LIBS adsbtrack_core)
adsbtrack_add_test(core_jet_test SOURCES core/jet_test.cc LIBS adsbtrack_core Ceres::ceres)
adsbtrack_add_test(core_geodesy_test SOURCES core/geodesy_test.cc LIBS adsbtrack_core)
adsbtrack_add_test(core_filter_cli_test SOURCES core/filter_cli_test.cc LIBS adsbtrack_core)
adsbtrack_add_test(core_filter_stream_test SOURCES core/filter_stream_test.cc LIBS adsbtrack_core)
adsbtrack_add_test(core_feed_stream_test SOURCES core/feed_stream_test.cc LIBS adsbtrack_core)
adsbtrack_add_test(core_track_filter_test SOURCES core/track_filter_test.cc LIBS adsbtrack_core)
adsbtrack_add_test(core_estimate_csv_test SOURCES core/estimate_csv_test.cc LIBS adsbtrack_core)
adsbtrack_add_test(core_kf6d_test SOURCES core/kf6d_test.cc LIBS adsbtrack_core)
adsbtrack_add_test(core_real_dev_default_test SOURCES core/real_dev_default_test.cc
  LIBS adsbtrack_core)
adsbtrack_add_test(core_online_track_noise_test SOURCES core/online_track_noise_test.cc
  LIBS adsbtrack_core)
adsbtrack_add_test(core_track_noise_estimate_test SOURCES core/track_noise_estimate_test.cc
  LIBS adsbtrack_core)
adsbtrack_add_test(core_velocity_bias_test SOURCES core/velocity_bias_test.cc LIBS adsbtrack_core)
adsbtrack_add_test(core_csv_readers_test SOURCES core/csv_readers_test.cc LIBS adsbtrack_core)
adsbtrack_add_test(core_two_halves_test SOURCES core/two_halves_test.cc LIBS adsbtrack_core)
adsbtrack_add_test(core_row_progress_test SOURCES core/row_progress_test.cc LIBS adsbtrack_core)
adsbtrack_add_test(core_small_ldlt_test SOURCES core/small_ldlt_test.cc LIBS adsbtrack_core)
adsbtrack_add_test(core_imm_dispatch_test SOURCES core/imm_dispatch_test.cc LIBS adsbtrack_core)
adsbtrack_depend_on_isa_modules(core_imm_dispatch_test)
adsbtrack_add_test(core_huge_page_allocator_test
  SOURCES core/huge_page_allocator_test.cc
  LIBS adsbtrack_core)
adsbtrack_add_test(core_cli_help_test SOURCES core/cli_help_test.cc LIBS adsbtrack_core)
add_dependencies(core_cli_help_test adsbtrack)
adsbtrack_add_test(core_imm_smoother_test SOURCES core/imm_smoother_test.cc LIBS adsbtrack_core)
