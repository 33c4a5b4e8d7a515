# The Python module's tests (tests/python, pytest from Debian's python3-pytest), run with
# the interpreter the module was built for and the package from build/python.
if(ADSBTRACK_BUILD_PYTHON)
  add_test(NAME python_module
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python_module PROPERTIES
    TIMEOUT 600
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;ADSBTRACK_BINARY=$<TARGET_FILE:adsbtrack>;ADSBTRACK_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endif()
