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
foreach(folder core data tuning)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${folder}/
          DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/adsbtrack/${folder}
          FILES_MATCHING PATTERN "*.h")
endforeach()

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
