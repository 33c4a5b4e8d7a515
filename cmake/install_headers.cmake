# Installs the public headers: ADSBTRACK_PUBLIC_HEADERS (paths relative to
# ADSBTRACK_SOURCE_DIR) and every header of the project they include, directly or not (a quoted
# #include of core/, data/ or tuning/), into ${CMAKE_INSTALL_PREFIX}/ADSBTRACK_HEADER_DIR/<folder>.
# Run at install time (cmake/install.cmake, install(CODE)), so the set follows the sources
# without a configure step. A header that an installed one includes and that does not exist
# fails the install.
set(adsbtrack_installed "")
set(adsbtrack_unscanned ${ADSBTRACK_PUBLIC_HEADERS})
while(adsbtrack_unscanned)
  list(POP_FRONT adsbtrack_unscanned adsbtrack_header)
  # list(FIND), not if(IN_LIST): an install script does not set policy CMP0057.
  list(FIND adsbtrack_installed ${adsbtrack_header} adsbtrack_seen)
  if(adsbtrack_seen GREATER -1)
    continue()
  endif()
  if(NOT EXISTS "${ADSBTRACK_SOURCE_DIR}/${adsbtrack_header}")
    message(FATAL_ERROR "cmake/install_headers.cmake: ${adsbtrack_header}, a public header "
                        "or one it includes, does not exist")
  endif()
  list(APPEND adsbtrack_installed ${adsbtrack_header})
  file(STRINGS "${ADSBTRACK_SOURCE_DIR}/${adsbtrack_header}" adsbtrack_includes
       REGEX "^#include \"(core|data|tuning)/[^\"]+\"")
  foreach(adsbtrack_line ${adsbtrack_includes})
    string(REGEX MATCH "\"([^\"]+)\"" _ "${adsbtrack_line}")
    list(APPEND adsbtrack_unscanned ${CMAKE_MATCH_1})
  endforeach()
endwhile()
foreach(adsbtrack_header ${adsbtrack_installed})
  get_filename_component(adsbtrack_folder ${adsbtrack_header} DIRECTORY)
  file(INSTALL "${ADSBTRACK_SOURCE_DIR}/${adsbtrack_header}"
       DESTINATION "${CMAKE_INSTALL_PREFIX}/${ADSBTRACK_HEADER_DIR}/${adsbtrack_folder}")
endforeach()
