# adsbtrack_tuning: training and tuning maths on top of adsbtrack_core (double only).
# Add further sources to ADSBTRACK_TUNING_SOURCES.
set(ADSBTRACK_TUNING_SOURCES
  adam.cc
  rnn_backward.cc
  rnn_trainer.cc
  # Oracle / joint-fit (RMSE) and truth-free (likelihood) tuning of Theta.
  bfgs_polish.cc
  likelihood_fit.cc
  likelihood_objective.cc
  multi_start.cc
  oracle.cc
  perturbation_cloud.cc
  rmse_dispatch.cc
  rmse_objective.cc
  search_settings.cc
  solver_options.cc
  synthetic_track.cc
  tune_job.cc
  tune_result.cc
)
add_library(adsbtrack_tuning STATIC ${ADSBTRACK_TUNING_SOURCES})
target_link_libraries(adsbtrack_tuning
  PUBLIC adsbtrack_core Ceres::ceres Threads::Threads
  PRIVATE $<BUILD_INTERFACE:adsbtrack_warnings> $<BUILD_INTERFACE:adsbtrack_inlining>)
# Position-independent: the Python module (python/) links it into a shared object.
set_target_properties(adsbtrack_tuning PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The oracle's Jet pass for AVX2 and AVX-512 (tuning/isa/rmse_module.h), loaded by `tune`.
adsbtrack_add_isa_modules(adsbtrack_rmse
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/isa/rmse_module.cc
          ${CMAKE_CURRENT_SOURCE_DIR}/rmse_objective.cc
          ${PROJECT_SOURCE_DIR}/core/track/run_imm.cc
  LIBS Ceres::ceres)
