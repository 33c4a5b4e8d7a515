# The live tracker: the online stepper against RunImm, the line accounting, eviction, and
# the loopback load test (a replay server in the test, on 127.0.0.1).
adsbtrack_add_test(live_tracker_test
  SOURCES
    ${CMAKE_CURRENT_LIST_DIR}/live/imm_track_stepper_test.cc
    ${CMAKE_CURRENT_LIST_DIR}/live/live_tracker_test.cc
    ${CMAKE_CURRENT_LIST_DIR}/live/feed_loop_test.cc
  LIBS adsbtrack_core)
