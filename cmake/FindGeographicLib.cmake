# FindGeographicLib: the imported target GeographicLib::GeographicLib (the library and its
# include directory) and GeographicLib_VERSION, from Config.h.
#
# GeographicLib's own CMake package (geographiclib-config.cmake, which defines the same
# target) is used where it is installed. Debian's libgeographiclib-dev ships none, only a
# find module that sets absolute paths in variables; a target that links those would carry
# them into adsbtrack's exported package. The project's CMakeLists.txt and the installed
# adsbtrackConfig.cmake (which installs this file beside itself) both find it here.
if(TARGET GeographicLib::GeographicLib)
  set(GeographicLib_FOUND TRUE)
  return()
endif()

find_package(GeographicLib ${GeographicLib_FIND_VERSION} CONFIG QUIET)
if(GeographicLib_FOUND AND TARGET GeographicLib::GeographicLib)
  return()
endif()

find_path(GeographicLib_INCLUDE_DIR GeographicLib/Config.h)
find_library(GeographicLib_LIBRARY NAMES GeographicLib)
mark_as_advanced(GeographicLib_INCLUDE_DIR GeographicLib_LIBRARY)

if(GeographicLib_INCLUDE_DIR AND EXISTS "${GeographicLib_INCLUDE_DIR}/GeographicLib/Config.h")
  file(STRINGS "${GeographicLib_INCLUDE_DIR}/GeographicLib/Config.h" _geographiclib_version
       REGEX "^#define GEOGRAPHICLIB_VERSION_STRING \"[^\"]+\"")
  string(REGEX REPLACE ".*\"([^\"]+)\".*" "\\1" GeographicLib_VERSION "${_geographiclib_version}")
  unset(_geographiclib_version)
endif()

include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(GeographicLib
  REQUIRED_VARS GeographicLib_LIBRARY GeographicLib_INCLUDE_DIR
  VERSION_VAR GeographicLib_VERSION)

if(GeographicLib_FOUND)
  add_library(GeographicLib::GeographicLib UNKNOWN IMPORTED)
  set_target_properties(GeographicLib::GeographicLib PROPERTIES
    IMPORTED_LOCATION "${GeographicLib_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${GeographicLib_INCLUDE_DIR}")
endif()
