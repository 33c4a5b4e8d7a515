# The layering check of core/ (cmake/check_layers.cmake) fails on a violation.
add_test(NAME check_layers
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cmake/check_layers_test.sh ${PROJECT_SOURCE_DIR})

# CMakePresets.json's sanitize and fuzz presets configure what .ci/sanitize and .ci/fuzz do.
add_test(NAME cmake_presets
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cmake/presets_test.sh ${PROJECT_SOURCE_DIR})
