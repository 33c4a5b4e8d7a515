// The oracle's perturbation rounds (an iterated local search: Lourenco, Martin & Stuetzle,
// "Iterated Local Search", Handbook of Metaheuristics, 2003): around the current solution
// theta (log-sigma), draw a cloud of points
//   theta_s = clamp(theta + log(max_factor) (2 u_s - 1)),   u_s uniform in [0, 1)^12,
// i.e. every sigma times an independent log-uniform factor in [1/max_factor, max_factor],
// and evaluate each by one double pass (EvaluatePooledRmse). When the best of them is below
// the current RMSE the oracle restarts its local solver there (tuning/oracle.h).
//
// Why: on some flights the RMSE surface is rough at the scale of a few per cent in the
// sigmas (gated messages and mode switches make it nearly non-smooth), gradient methods stop on a
// ridge, and a point a factor ~1.4 away is lower (docs/design.md, "Evidence: tuning and speed").
// The cloud costs `samples` double passes, each far cheaper than one Jet Jacobian.
// Determinism: u_s comes from std::mt19937_64 (fully specified by the standard) seeded with
// `seed`, 53 bits per variate; the points are evaluated on `threads` std::threads but each
// value depends on its point only, and the lowest wins (ties: the first drawn).
#pragma once

#include <cstdint>
#include <vector>

#include "core/track/flight.h"
#include "core/estimation/noise_parameters.h"
#include "core/track/run_imm.h"
#include "tuning/filter_pass.h"
#include "tuning/log_sigma.h"

namespace adsbtrack {

struct PerturbationCloudOptions {
  int samples = 64;
  double max_factor = 1.5;   // each sigma times a factor in [1 / max_factor, max_factor]
  std::uint64_t seed = 1;
  std::vector<int> held;     // components left at the centre (kTrueColumns: r_sigma)
  int threads = 1;
  ObservationNoiseSource observation_noise = ObservationNoiseSource::kTheta;
};

struct CloudBest {
  LogSigmaVector log_sigma = LogSigmaVector::Zero();
  double rmse_m = kNaN;      // pooled RMSE_total at log_sigma; NaN if no point was finite
  int index = -1;            // which draw (0-based)
};

// The points of the cloud around `center`, in draw order (exposed for tests).
std::vector<LogSigmaVector> PerturbationCloud(const LogSigmaVector& center,
                                              const LogSigmaBounds& bounds,
                                              const PerturbationCloudOptions& options);

// The lowest-RMSE point of the cloud (non-finite RMSEs never win).
CloudBest BestOfPerturbationCloud(const std::vector<CartesianTrack>& tracks,
                                  const ImmSettings& settings, const RunOptions& run,
                                  const LogSigmaBounds& bounds, const LogSigmaVector& center,
                                  const PerturbationCloudOptions& options);

}  // namespace adsbtrack
