# adsbtrack_plots: off-screen figures on cv::Mat (OpenCV core, imgproc, imgcodecs,
# calib3d only) and the figure set redrawn from results.json by `adsbtrack plot`.
add_library(adsbtrack_plots STATIC
  axes.cc
  canvas.cc
  estimate_figures.cc
  estimate_index.cc
  estimate_maps.cc
  estimate_rows.cc
  estimate_time_figures.cc
  figures.cc
  map_frame.cc
  results_figures.cc
  study_figures.cc
  ticks.cc
  tick_formats.cc
  trajectory_3d.cc
  units.cc
)
target_include_directories(adsbtrack_plots SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_link_libraries(adsbtrack_plots
  PUBLIC adsbtrack_core ${OpenCV_LIBS}
  PRIVATE adsbtrack_warnings)
set_target_properties(adsbtrack_plots PROPERTIES POSITION_INDEPENDENT_CODE ON)

# libadsbtrack_figures.so, next to build/bin as build/lib: the figures behind a C interface,
# dlopen-ed by `plot` and `bench` (figures_plugin.h says why the executable does not link
# OpenCV). The static libraries' symbols stay hidden inside the module.
add_library(adsbtrack_figures MODULE figures_plugin.cc)
target_link_libraries(adsbtrack_figures PRIVATE adsbtrack_plots adsbtrack_warnings)
target_link_options(adsbtrack_figures PRIVATE -Wl,--exclude-libs,ALL)
# Every symbol resolved at link time, except in clang's sanitized builds: clang links the
# sanitizer runtime into executables only, and the host process provides it to the module.
if(NOT (CMAKE_CXX_COMPILER_ID MATCHES "Clang" AND (ADSBTRACK_SANITIZE OR ADSBTRACK_FUZZ)))
  target_link_options(adsbtrack_figures PRIVATE -Wl,--no-undefined)
endif()
set_target_properties(adsbtrack_figures PROPERTIES
  PREFIX "lib" OUTPUT_NAME adsbtrack_figures
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

# The plugin's loader (figures_loader.h): no OpenCV, linked into the executable, which
# dlopen-s libadsbtrack_figures.so on first use.
add_library(adsbtrack_figures_loader STATIC figures_loader.cc)
target_link_libraries(adsbtrack_figures_loader
  PUBLIC adsbtrack_core
  PRIVATE ${CMAKE_DL_LIBS} adsbtrack_warnings)
