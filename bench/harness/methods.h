// The methods of the bench and study tables, each one filter run over one test flight
// (core/track/run_imm.h), given what was fitted or trained beforehand:
//   raw        the observations themselves
//   kf6d       traffic's KalmanFilter6D (core/track/kf6d.h): R from the flight's own residuals
//   empirical  IMM-KF with the joint fit over the training flights
//   cv         a single constant-velocity Kalman filter with its own joint fit
//              (CvOnlyParameters: the IMM with the CJ model unreachable and weight 0, which
//              is exactly a CV KF), so a table shows what the IMM itself adds
//   oracle     IMM-KF with the per-flight fit against the flight's own truth (hindsight)
//   oracle-tv  IMM-KF with the simulator's true per-message R and Q fitted given it
//   adaptive   IMM-KF, R by residual covariance matching, Q and starting R from empirical
//   rnn        the RNN-enhanced IMM-KF
//   kf6d-smoother       traffic's KalmanSmoother6D, backward index aligned (core/track/kf6d.h)
//   empirical-smoother  the IMM smoother (core/estimation/imm_smoother.h) over the empirical IMM-KF
//   oracle-smoother     the IMM smoother over the oracle IMM-KF
#pragma once

#include <string>

#include "core/track/flight.h"
#include "core/io/json.h"
#include "core/estimation/noise_parameters.h"
#include "core/rnn/model_file.h"
#include "core/track/run_imm.h"
#include "tuning/tune_result.h"

namespace adsbtrack {

// What the methods need; a method whose input is null cannot run (std::logic_error).
struct MethodInputs {
  const ImmParameters* empirical = nullptr;  // empirical, adaptive
  const ImmParameters* cv = nullptr;         // cv
  const ImmParameters* oracle = nullptr;     // oracle
  const ImmParameters* oracle_tv = nullptr;  // oracle-tv (Q given the true R)
  const rnn::RnnModel* model = nullptr;      // rnn
};

// The IMM settings of a single CV Kalman filter: trans = [[1, 0], [1, 0]] (nothing
// switches into CJ, so its predicted probability cbar_CJ is 0 and its weight stays 0) and
// mu0 = (1, 0); the fused estimate is the CV model's. Noise as `noise`.
ImmParameters CvOnlyParameters(const NoiseParameters<double>& noise = NoiseParameters<double>());

// True when every sample carries the simulator's per-message noise columns (oracle-tv).
bool HasTrueNoiseColumns(const CartesianTrack& track);

// Runs `method` on `track`. `params` (may be null) receives the parameters it ran with,
// as the bench's results.json records them.
FilterRun RunMethod(const std::string& method, const CartesianTrack& track,
                    const MethodInputs& inputs, const RunOptions& options, Json* params);

// One line defining `method` for the bench and study reports ("" for an unknown key).
std::string MethodDefinition(const std::string& method);

// The oracle-tv fit: Q refitted on `track` given its true per-message R, from the oracle's
// parameters (the oracle's Q was fitted together with a constant R and is not the best Q
// for the true one). `tune` as the oracle's.
TuneResult FitOracleTv(const CartesianTrack& track, const ImmParameters& oracle,
                       const TuneOptions& tune);

// bench's and study's --quick: `tune` cut to one start, 15 LM and 20 polish iterations and
// no perturbation rounds; `epochs` of RNN training cut to at most 3.
void CutToQuickBudget(TuneOptions* tune);
int QuickEpochs(bool quick, int epochs);

}  // namespace adsbtrack
