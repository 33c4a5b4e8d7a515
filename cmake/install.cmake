# `cmake --install build --prefix P`: the executable (P/bin), the figures plugin and the
# instruction-set modules where the executable looks for them (P/lib, its ../lib), the
# libraries and public headers (P/include/adsbtrack/<folder>/*.h, included as
# "core/track/flight.h"), and the CMake package P/lib/cmake/adsbtrack (adsbtrackConfig.cmake,
# adsbtrackConfigVersion.cmake, the exported targets adsbtrack::core, ::data, ::tuning, and
# FindGeographicLib.cmake, with which the config finds GeographicLib).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set_target_properties(adsbtrack_core PROPERTIES EXPORT_NAME core)
set_target_properties(adsbtrack_data PROPERTIES EXPORT_NAME data)
set_target_properties(adsbtrack_tuning PROPERTIES EXPORT_NAME tuning)

install(TARGETS adsbtrack RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The executable finds these in ../lib (core/isa/isa.h, plots/figures_loader.h): always
# "lib", not the multiarch CMAKE_INSTALL_LIBDIR.
get_property(adsbtrack_isa_modules GLOBAL PROPERTY ADSBTRACK_ISA_MODULES)
install(TARGETS adsbtrack_figures ${adsbtrack_isa_modules} LIBRARY DESTINATION lib)
install(TARGETS adsbtrack_core adsbtrack_data adsbtrack_tuning
        EXPORT adsbtrackTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/adsbtrack)

# The public headers: the entry points of the exported libraries below and every header of
# the project they include (cmake/install_headers.cmake, at install time). Internal headers
# are not installed.
set(ADSBTRACK_PUBLIC_HEADERS
  core/pipeline/filter_job.h   # FilterTracks: `filter` on loaded tracks
  core/io/load_tracks.h        # LoadTracks: any supported recording
  core/io/params_json.h        # the parameters JSON (`tune` writes, `filter --params` reads)
  core/rnn/model_file.h        # the RNN model file (`train` writes)
  core/isa/isa.h               # SetModuleDirectory(ADSBTRACK_MODULE_DIR)
  data/dataset.h               # adsbtrack::data: the simulated dataset
  data/traffic_preset.h        # and its presets
  tuning/tune_job.h            # adsbtrack::tuning: `tune` on loaded inputs
  tuning/tune_result.h         # the tuners' options and result
  tuning/rnn_trainer.h)        # `train`
foreach(header ${ADSBTRACK_PUBLIC_HEADERS})
  if(NOT EXISTS ${PROJECT_SOURCE_DIR}/${header})
    message(FATAL_ERROR "cmake/install.cmake: public header ${header} does not exist")
  endif()
endforeach()
install(CODE "set(ADSBTRACK_SOURCE_DIR \"${PROJECT_SOURCE_DIR}\")
  set(ADSBTRACK_PUBLIC_HEADERS \"${ADSBTRACK_PUBLIC_HEADERS}\")
  set(ADSBTRACK_HEADER_DIR \"${CMAKE_INSTALL_INCLUDEDIR}/adsbtrack\")
  include(\"${PROJECT_SOURCE_DIR}/cmake/install_headers.cmake\")")

set(ADSBTRACK_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/adsbtrack)
install(EXPORT adsbtrackTargets NAMESPACE adsbtrack:: DESTINATION ${ADSBTRACK_CMAKE_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/adsbtrackConfig.cmake.in
  ${CMAKE_BINARY_DIR}/adsbtrackConfig.cmake
  INSTALL_DESTINATION ${ADSBTRACK_CMAKE_DIR}
  PATH_VARS CMAKE_INSTALL_BINDIR)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/adsbtrackConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/adsbtrackConfig.cmake
              ${CMAKE_BINARY_DIR}/adsbtrackConfigVersion.cmake
              ${PROJECT_SOURCE_DIR}/cmake/FindGeographicLib.cmake
        DESTINATION ${ADSBTRACK_CMAKE_DIR})
