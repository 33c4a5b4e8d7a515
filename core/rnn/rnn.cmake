# Network inference for the RNN-enhanced filter: LSTM/FC/PReLU/tanh heads, sigma mapping,
# model file. Included by core/CMakeLists.txt.
target_sources(adsbtrack_core PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/network.cc
  ${CMAKE_CURRENT_LIST_DIR}/model_file.cc
  ${CMAKE_CURRENT_LIST_DIR}/rnn_noise_provider.cc
  ${CMAKE_CURRENT_LIST_DIR}/track_scaling.cc
)
