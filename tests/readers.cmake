# Real-feed readers: OpenSky, SBS-1, the segmenter and its spool, format detection.
adsbtrack_add_test(readers_test
  SOURCES
    ${CMAKE_CURRENT_LIST_DIR}/readers/feed_format_test.cc
    ${CMAKE_CURRENT_LIST_DIR}/readers/feed_segmenter_test.cc
    ${CMAKE_CURRENT_LIST_DIR}/readers/json_test.cc
    ${CMAKE_CURRENT_LIST_DIR}/readers/opensky_reader_test.cc
    ${CMAKE_CURRENT_LIST_DIR}/readers/sbs_reader_test.cc
    ${CMAKE_CURRENT_LIST_DIR}/readers/segment_spool_test.cc
  LIBS adsbtrack_core)
