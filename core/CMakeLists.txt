# adsbtrack_core: the numerical core (models, KF, IMM, templated on the scalar), geodesy,
# readers and writers. Heavy Eigen instantiations for double live in few translation units.
add_library(adsbtrack_core STATIC
  io/altitude_source.cc
  io/atomic_file.cc
  io/broadcast_log.cc
  io/csv_table.cc
  io/dataset_manifest.cc
  io/estimate_csv.cc
  io/estimate_export.cc
  io/utc_time.cc
  io/feed_format.cc
  io/feed_reader.cc
  io/feed_report.cc
  io/address_twins.cc
  io/bounded_line.cc
  io/feed_clock.cc
  io/feed_segmenter.cc
  io/file_guard.cc
  io/file_names.cc
  io/flight_csv.cc
  io/ingest.cc
  io/input_file.cc
  io/json.cc
  io/load_arguments.cc
  io/load_tracks.cc
  io/metrics_json.cc
  io/modes_reader.cc
  io/modes_record_router.cc
  io/modes/accuracy.cc
  io/modes/altitude.cc
  io/modes/avr.cc
  io/modes/beast.cc
  io/modes/cpr.cc
  io/modes/crc.cc
  io/modes/encoder.cc
  io/modes/feed_decoder.cc
  io/modes/frame.cc
  io/modes/message.cc
  io/modes/modes_decoder.cc
  io/modes/outcome.cc
  io/modes/tick_clock.cc
  io/opensky_reader.cc
  io/params_json.cc
  io/position_velocity_merger.cc
  io/read_report.cc
  io/sbs_merger.cc
  io/sbs_reader.cc
  io/segment_spool.cc
  io/temporary_files.cc
  live/estimate_line.cc
  live/feed_input.cc
  live/feed_loop.cc
  live/feed_recorder.cc
  live/tcp_connect.cc
  live/live_counts.cc
  live/live_tracker.cc
  live/reconnect_loop.cc
  live/record_loop.cc
  noise/broadcast_noise.cc
  noise/online_track_noise.cc
  noise/cv_axis_likelihood.cc
  noise/track_noise_estimate.cc
  noise/velocity_consistency.cc
  pipeline/block_filter.cc
  pipeline/feed_stream.cc
  pipeline/filter_job.cc
  pipeline/filter_stream.cc
  track/geodesy.cc
  track/kf6d.cc
  track/metrics.cc
  track/run_imm.cc
  track/run_imm_smoother.cc
  track/track_builder.cc
  util/git_revision.cc
  util/range_check.cc
)
# The layers of core/ (cmake/check_layers.cmake): checked at configure time and again before
# every build of adsbtrack_core in which a file of core/ changed; a violation fails the build.
execute_process(COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                        -P ${PROJECT_SOURCE_DIR}/cmake/check_layers.cmake
                RESULT_VARIABLE adsbtrack_layers_status)
if(NOT adsbtrack_layers_status EQUAL 0)
  message(FATAL_ERROR "core/ breaks its layering (cmake/check_layers.cmake)")
endif()
file(GLOB_RECURSE ADSBTRACK_CORE_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.h
     ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/layers.stamp
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DSTAMP=${CMAKE_CURRENT_BINARY_DIR}/layers.stamp
          -P ${PROJECT_SOURCE_DIR}/cmake/check_layers.cmake
  DEPENDS ${ADSBTRACK_CORE_FILES} ${PROJECT_SOURCE_DIR}/cmake/check_layers.cmake
  COMMENT "Checking the layers of core/")
add_custom_target(adsbtrack_layers DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/layers.stamp)
add_dependencies(adsbtrack_core adsbtrack_layers)
target_include_directories(adsbtrack_core PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                                                 $<INSTALL_INTERFACE:include/adsbtrack>)
target_compile_features(adsbtrack_core PUBLIC cxx_std_17)
target_link_libraries(adsbtrack_core
  PUBLIC Eigen3::Eigen GeographicLib::GeographicLib glog::glog Threads::Threads
  PRIVATE $<BUILD_INTERFACE:adsbtrack_warnings>)
# nlohmann-json is header-only and used by io/json.cc alone: nothing of it is in a public
# header, so consumers of the installed package do not need it.
target_link_libraries(adsbtrack_core PRIVATE $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)
# RunImm's, the block filters' and the live tracker's (their steppers) translation units only
# (CMakeLists.txt, adsbtrack_inlining; docs/performance.md): on the readers the raised limits
# expose false -Wnull-dereference reports inside std::vector (params_json.cc).
set_source_files_properties(track/run_imm.cc pipeline/block_filter.cc live/live_tracker.cc PROPERTIES COMPILE_OPTIONS
                            "${ADSBTRACK_INLINING_OPTIONS}")
# The revision compiled in (GitRevision's fallback), in a generated header that only
# util/git_revision.cc includes and that is rewritten only when the revision changes: a new
# commit recompiles that file alone (a per-source definition would sit in the target's
# flags.make, which every object of the target depends on).
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/git_revision_value.h.new
     "#define ADSBTRACK_GIT_REVISION \"${ADSBTRACK_GIT_REVISION}\"\n")
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/generated/core/util)
file(COPY_FILE ${CMAKE_CURRENT_BINARY_DIR}/git_revision_value.h.new
     ${CMAKE_CURRENT_BINARY_DIR}/generated/core/util/git_revision_value.h ONLY_IF_DIFFERENT)
set_source_files_properties(util/git_revision.cc PROPERTIES INCLUDE_DIRECTORIES
                            ${CMAKE_CURRENT_BINARY_DIR}/generated)

# Network inference (LSTM/FC/PReLU) for the RNN-enhanced filter.
include(${CMAKE_CURRENT_SOURCE_DIR}/rnn/rnn.cmake)

# The constant-noise IMM for newer instruction sets, loaded at run time by `filter`.
include(${CMAKE_CURRENT_SOURCE_DIR}/isa/isa.cmake)

# Position-independent: the figures plugin (plots/CMakeLists.txt) links this library into a
# shared module.
set_target_properties(adsbtrack_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
