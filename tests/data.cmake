# data/: the fixed-wing simulator, missions, the ADS-B observation model, `simulate`.
adsbtrack_add_test(fixed_wing_test SOURCES data/fixed_wing_test.cc LIBS adsbtrack_data)
adsbtrack_add_test(mission_test SOURCES data/mission_test.cc LIBS adsbtrack_data)
adsbtrack_add_test(adsb_observation_test SOURCES data/adsb_observation_test.cc
                   LIBS adsbtrack_data)
adsbtrack_add_test(dataset_test SOURCES data/dataset_test.cc LIBS adsbtrack_data)
adsbtrack_add_test(traffic_preset_test SOURCES data/traffic_preset_test.cc LIBS adsbtrack_data)
