# adsbtrack_data: the fixed-wing guidance-model simulator, missions and autopilot, the ADS-B
# observation model, the flight CSV writer and `adsbtrack simulate`'s dataset writer.
add_library(adsbtrack_data STATIC
  adsb_observation.cc
  aircraft_class.cc
  dataset.cc
  fixed_wing.cc
  flight_csv_writer.cc
  mission.cc
  scenario.cc
  traffic_preset.cc
)
target_include_directories(adsbtrack_data PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                                                 $<INSTALL_INTERFACE:include/adsbtrack>)
target_compile_features(adsbtrack_data PUBLIC cxx_std_17)
target_link_libraries(adsbtrack_data PUBLIC adsbtrack_core glog::glog PRIVATE $<BUILD_INTERFACE:adsbtrack_warnings>)
# Position-independent: the Python module (python/) links it into a shared object.
set_target_properties(adsbtrack_data PROPERTIES POSITION_INDEPENDENT_CODE ON)
# The committed dataset must regenerate byte for byte whatever -march the tree is built
# with: no fused multiply-add contraction in the simulator (with -march=native, GCC would
# otherwise contract a*b+c into FMA and change the last bits of the trajectories).
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(adsbtrack_data PRIVATE -ffp-contract=off)
endif()
