# The Python package `adsbtrack` (python/adsbtrack/) and its extension module
# adsbtrack/_adsbtrack*.so (pybind11), laid out in build/python so that
#   PYTHONPATH=build/python python3 -c "import adsbtrack"
# works from the build tree, and installed to P/${ADSBTRACK_INSTALL_PYTHONDIR}/adsbtrack.
# NO_EXTRAS: no link-time optimisation (its serial-LTRANS notes would be warnings on our
# target, and the static libraries are not LTO objects); symbols hidden as pybind11 wants.
pybind11_add_module(_adsbtrack NO_EXTRAS adsbtrack_module.cc)
set_target_properties(_adsbtrack PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_link_libraries(_adsbtrack PRIVATE adsbtrack_tuning adsbtrack_data adsbtrack_core
                      adsbtrack_warnings)
set_target_properties(_adsbtrack PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python/adsbtrack)
adsbtrack_depend_on_isa_modules(_adsbtrack)

# Where `cmake --install` puts the package, relative to the prefix. By default the
# interpreter's own platlib (sysconfig's default scheme) when it lies under
# CMAKE_INSTALL_PREFIX: Debian's python3 with the default prefix /usr/local,
# lib/python3.X/dist-packages; a venv's with the venv as prefix, lib/python3.X/site-packages.
# Otherwise lib/python3.X/site-packages. (FindPython's Python_SITEARCH is distutils' answer,
# on Debian /usr/lib/python3/dist-packages, the system packages' directory.) A Debian package
# (prefix /usr) sets lib/python3/dist-packages.
include(GNUInstallDirs)
set(adsbtrack_python_dir lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/site-packages)
execute_process(COMMAND ${Python_EXECUTABLE} -c "import sysconfig; print(sysconfig.get_path('platlib'))"
                OUTPUT_VARIABLE adsbtrack_platlib OUTPUT_STRIP_TRAILING_WHITESPACE
                RESULT_VARIABLE adsbtrack_platlib_status)
if(adsbtrack_platlib_status EQUAL 0)
  cmake_path(IS_PREFIX CMAKE_INSTALL_PREFIX "${adsbtrack_platlib}" NORMALIZE adsbtrack_platlib_in_prefix)
  if(adsbtrack_platlib_in_prefix)
    cmake_path(RELATIVE_PATH adsbtrack_platlib BASE_DIRECTORY ${CMAKE_INSTALL_PREFIX}
               OUTPUT_VARIABLE adsbtrack_python_dir)
  endif()
endif()
set(ADSBTRACK_INSTALL_PYTHONDIR ${adsbtrack_python_dir} CACHE STRING
    "Where cmake --install puts the Python package, relative to the prefix")

# The pure-Python part next to it, and where the instruction-set modules are relative to
# the package directory: build/python/adsbtrack -> build/lib; installed,
# P/${ADSBTRACK_INSTALL_PYTHONDIR}/adsbtrack -> P/lib.
# The executable relative to it likewise (the Dask driver, adsbtrack/distributed.py, runs it):
# build/bin; installed, P/bin.
set(ADSBTRACK_PYTHON_SOURCES adsbtrack/__init__.py adsbtrack/distributed.py adsbtrack/py.typed
                             adsbtrack/_adsbtrack.pyi)
foreach(source ${ADSBTRACK_PYTHON_SOURCES})
  configure_file(${source} ${CMAKE_BINARY_DIR}/python/${source} COPYONLY)
endforeach()
set(ADSBTRACK_LIBRARY_DIR_FROM_PACKAGE "../../lib")
set(ADSBTRACK_BINARY_FROM_PACKAGE "../../bin/adsbtrack")
configure_file(adsbtrack/_paths.py.in ${CMAKE_BINARY_DIR}/python/adsbtrack/_paths.py @ONLY)
file(RELATIVE_PATH ADSBTRACK_LIBRARY_DIR_FROM_PACKAGE
     /prefix/${ADSBTRACK_INSTALL_PYTHONDIR}/adsbtrack /prefix/lib)
file(RELATIVE_PATH ADSBTRACK_BINARY_FROM_PACKAGE
     /prefix/${ADSBTRACK_INSTALL_PYTHONDIR}/adsbtrack /prefix/${CMAKE_INSTALL_BINDIR}/adsbtrack)
configure_file(adsbtrack/_paths.py.in ${CMAKE_BINARY_DIR}/python/install/_paths.py @ONLY)

install(TARGETS _adsbtrack LIBRARY DESTINATION ${ADSBTRACK_INSTALL_PYTHONDIR}/adsbtrack)
install(FILES ${ADSBTRACK_PYTHON_SOURCES} ${CMAKE_BINARY_DIR}/python/install/_paths.py
        DESTINATION ${ADSBTRACK_INSTALL_PYTHONDIR}/adsbtrack)
