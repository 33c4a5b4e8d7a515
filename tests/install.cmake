# The installed CMake package, its example consumer and the installed Python package
# (tests/install/install_test.sh): run against this build tree's install.
# Not in the sanitized or fuzz builds: their static libraries need the sanitizer runtime
# that a plain consumer does not link.
if(ADSBTRACK_SANITIZE OR ADSBTRACK_FUZZ)
  return()
endif()
if(ADSBTRACK_BUILD_PYTHON)
  set(adsbtrack_install_test_python ${Python_EXECUTABLE} ${ADSBTRACK_INSTALL_PYTHONDIR})
endif()
add_test(NAME install_package
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/install_test.sh ${PROJECT_SOURCE_DIR}
                 ${CMAKE_BINARY_DIR} ${adsbtrack_install_test_python})
set_tests_properties(install_package PROPERTIES TIMEOUT 600)
