# The Python module's tests (tests/python, pytest from Debian's python3-pytest), run with
# the interpreter the module was built for and the package from build/python.
if(ADSBTRACK_BUILD_PYTHON)
  # The module's tests (the CLI's results; traffic-shaped frames; the arguments against the
  # CLI's flags), and the Dask driver's (a LocalCluster and two small studies), each a test
  # of its own so that CTest runs them side by side.
  foreach(suite module:test_adsbtrack frames:test_traffic_frames arguments:test_arguments
                distributed:test_distributed)
    string(REPLACE ":" ";" suite ${suite})
    list(GET suite 0 name)
    list(GET suite 1 file)
    add_test(NAME python_${name}
             COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider
                     ${CMAKE_CURRENT_SOURCE_DIR}/python/${file}.py)
  endforeach()
  set_tests_properties(python_module python_frames python_arguments python_distributed PROPERTIES
    TIMEOUT 600
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;ADSBTRACK_BINARY=$<TARGET_FILE:adsbtrack>;ADSBTRACK_SOURCE_DIR=${PROJECT_SOURCE_DIR}")

  # The analysis scripts of bench/analysis (numpy and pandas only).
  add_test(NAME python_analysis_coverage_by_noise
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/bench/analysis/test_coverage_by_noise.py)
  set_tests_properties(python_analysis_coverage_by_noise PROPERTIES
    TIMEOUT 120 ENVIRONMENT "ADSBTRACK_SOURCE_DIR=${PROJECT_SOURCE_DIR}")

  # `pip install .` into a fresh venv, offline (setup.py, pyproject.toml); skipped (77) without
  # python3-venv. Not in the sanitized or fuzz builds, whose module needs their runtimes.
  if(NOT (ADSBTRACK_SANITIZE OR ADSBTRACK_FUZZ))
    add_test(NAME python_pip_install
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/python/pip_install_test.sh
                     ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR} ${Python_EXECUTABLE})
    set_tests_properties(python_pip_install PROPERTIES TIMEOUT 900 SKIP_RETURN_CODE 77)
  endif()
endif()
