# core/: one suite per folder of core/, each file tests the source of the same stem.
adsbtrack_add_test(core_estimation_test
  SOURCES
    core/estimation/imm_filter_test.cc
    core/estimation/imm_filter_jet_test.cc
    core/estimation/imm_filter_reference_test.cc
    core/estimation/imm_filter_textbook_test.cc
    core/estimation/imm_smoother_test.cc
    core/estimation/small_ldlt_test.cc
    core/estimation/models/motion_model_test.cc
  LIBS adsbtrack_core Ceres::ceres)
adsbtrack_add_test(core_noise_test
  SOURCES
    core/noise/broadcast_noise_test.cc
    core/noise/online_track_noise_test.cc
    core/noise/track_noise_estimate_test.cc
    core/noise/velocity_consistency_test.cc
  LIBS adsbtrack_core)
adsbtrack_add_test(core_track_test
  SOURCES
    core/track/geodesy_test.cc
    core/track/imm_track_stepper_test.cc
    core/track/kf6d_test.cc
    core/track/metrics_test.cc
    core/track/callsign_test.cc
    core/track/run_imm_test.cc
    core/track/imm_smoother_store_test.cc
    core/track/run_imm_smoother_test.cc
  LIBS adsbtrack_core)
adsbtrack_add_test(core_pipeline_test
  SOURCES
    core/pipeline/feed_stream_test.cc
    core/pipeline/filter_stream_test.cc
  LIBS adsbtrack_core)
adsbtrack_add_test(core_io_test
  SOURCES
    core/io/broadcast_log_test.cc
    core/io/dataset_manifest_test.cc
    core/io/estimate_csv_test.cc
    core/io/estimate_export_test.cc
    core/io/utc_time_test.cc
    core/io/feed_format_test.cc
    core/io/feed_reader_test.cc
    core/io/aircraft_clock_guard_test.cc
    core/io/bounded_line_test.cc
    core/io/feed_clock_test.cc
    core/io/feed_segmenter_test.cc
    core/io/file_names_test.cc
    core/io/flight_csv_test.cc
    core/io/ingest_test.cc
    core/io/json_test.cc
    core/io/params_json_test.cc
    core/io/load_arguments_test.cc
    core/io/modes_record_router_test.cc
    core/io/opensky_reader_test.cc
    core/io/sbs_reader_test.cc
    core/io/segment_spool_test.cc
  LIBS adsbtrack_core)
# Raw Mode-S: CRC, CPR, the DF17/18 fields, AVR and Beast framing, the 12 MHz clock, the
# project's encoder, and the real DF17 sample against a reference decoder's positions.
adsbtrack_add_test(core_io_modes_test
  SOURCES
    core/io/modes/accuracy_test.cc
    core/io/modes/altitude_test.cc
    core/io/modes/avr_test.cc
    core/io/modes/beast_test.cc
    core/io/modes/cpr_test.cc
    core/io/modes/crc_test.cc
    core/io/modes/encoder_test.cc
    core/io/modes/feed_decoder_test.cc
    core/io/modes/frame_test.cc
    core/io/modes/message_test.cc
    core/io/modes/modes_decoder_test.cc
    core/io/modes/tick_clock_test.cc
  LIBS adsbtrack_core)
# The live tracker: line accounting, eviction, and the loopback load test (a replay server
# in the test, on 127.0.0.1).
adsbtrack_add_test(core_live_test
  SOURCES
    core/live/feed_input_test.cc
    core/live/feed_loop_test.cc
    core/live/feed_recorder_test.cc
    core/live/live_counts_test.cc
    core/live/live_tracker_test.cc
  LIBS adsbtrack_core)
adsbtrack_add_test(core_rnn_test
  SOURCES
    core/rnn/model_file_test.cc
    core/rnn/network_test.cc
    core/rnn/rnn_noise_provider_test.cc
    core/rnn/sigma_mapping_test.cc
    core/rnn/track_scaling_test.cc
  LIBS adsbtrack_tuning Ceres::ceres)
adsbtrack_add_test(core_isa_test SOURCES core/isa/imm_dispatch_test.cc LIBS adsbtrack_core)
adsbtrack_depend_on_isa_modules(core_isa_test)
adsbtrack_add_test(core_util_test
  SOURCES
    core/util/huge_page_allocator_test.cc
    core/util/range_check_test.cc
    core/util/row_progress_test.cc
    core/util/two_halves_test.cc
  LIBS adsbtrack_core)
