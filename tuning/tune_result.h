// What both tuners (tuning/oracle.h: RMSE against the truth; tuning/likelihood_fit.h:
// truth-free innovation likelihood) take as options and give back, and its JSON record
// (the "comment" object of the parameters JSON that `adsbtrack tune` writes).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/io/json.h"
#include "core/isa/isa.h"
#include "core/estimation/noise_parameters.h"
#include "core/track/run_imm.h"
#include "tuning/filter_pass.h"
#include "tuning/log_sigma.h"

namespace adsbtrack {

enum class TuneObjective { kRmse, kLikelihood };

struct TuneOptions {
  // Local solves, the best-screened of the candidate starts (tuning/multi_start.h); the
  // RMSE surface has many poor minima (docs/design.md, "Evidence: tuning and speed").
  int starts = 8;
  int threads = 2;  // std::threads running those solves
  std::optional<NoiseParameters<double>> init;  // an extra start (the empirical parameters)
  RunOptions run;   // gap_s: the same restart rule as `filter`
  LogSigmaBounds bounds = DefaultLogSigmaBounds();
  int max_iterations = 30;          // per start
  int polish_max_iterations = 200;  // oracle: BFGS iterations of the final solve from the
                                    // best start (tuning/bfgs_polish.h); 0: no polish
  // oracle: perturbation rounds (tuning/perturbation_cloud.h) per phase (before and after
  // the polish), each a cloud of perturbation_samples points with every sigma times a
  // log-uniform factor in [1/perturbation_factor, perturbation_factor]; LM restarts from
  // the cloud's best while it is lower. 0: none.
  int perturbation_rounds = 4;
  int perturbation_samples = 64;
  double perturbation_factor = 1.5;
  // oracle, opt-in: kicks (basin hopping) after that descent, each a cloud at kick_factor
  // around the best point, one LM start from the best screened candidate around the cloud's
  // best, and the same descent; kept when lower (docs/design.md, "Evidence: tuning and speed").
  int kicks = 0;
  double kick_factor = 10.0;
  // oracle, opt-in: final clouds after the kicks, each of final_cloud_samples points at
  // perturbation_factor around the result; while the best is lower, LM and the descent
  // restart there (at most perturbation_rounds). The 64-point rounds miss lower regions that
  // fill a small part of the 1.5x box (docs/design.md, "Evidence: tuning and speed"). 0: none.
  int final_cloud_samples = 0;
  bool progress = true;             // LOG(INFO) per start (ETA), round, kick; VLOG(1) per iteration
  // oracle: kTrueColumns fits Q given each row's true R (the `oracle-tv` bound); the six
  // r_sigma stay at their start, held constant (a SubsetManifold), and only Q is solved.
  ObservationNoiseSource observation_noise = ObservationNoiseSource::kTheta;
  // oracle: the instruction set of the Jet passes (tuning/rmse_dispatch.h). Portable by
  // default: the same bits on every x86-64 machine (bench, tests); `tune` asks for kAuto.
  isa::Isa isa = isa::Isa::kPortable;
};

struct StartReport {
  std::string label;               // which candidate (tuning/multi_start.h)
  double initial_objective = 0.0;  // RMSE_total (m) or NLL at the start
  double final_objective = 0.0;
  int iterations = 0;
  std::string termination;
  double time_s = 0.0;
};

struct TuneResult {
  TuneObjective objective = TuneObjective::kRmse;
  ImmParameters parameters;          // settings as given, noise as tuned
  double initial_objective = 0.0;    // at the initial guess (--params or defaults)
  double final_objective = 0.0;      // RMSE_total (m) or NLL (nats) at the result
  double rmse_before_m = kNaN;       // RMSE_total at the initial guess (NaN without truth)
  double rmse_after_m = kNaN;        // RMSE_total at the result, as `filter` computes it
  int iterations = 0;                // all solver iterations, all starts and the polish
  double time_s = 0.0;               // wall time of the whole fit
  std::string termination;           // the final solve's termination type and message
  std::string best_start;
  int tracks = 0;
  int truth_rows = 0;
  int steps = 0;                     // likelihood terms (non-restart samples)
  std::vector<StartReport> starts;
  std::string isa = "portable";      // oracle: where the Jet passes ran (core/isa/isa.h)
  // What the start design was built around: "params" (given), "defaults", or "track noise
  // estimate" (a likelihood fit without params: core/noise/track_noise_estimate.h).
  std::string base = "params";
  // The sigmas of the result that ended on a bound of tuning/log_sigma.h (SigmasAtBounds):
  // the objective does not determine them inside the box, so they are the box's, not the
  // data's. Reported, never silent.
  std::vector<std::string> at_bounds;
};

// The names (ThetaColumnNames: sigma_vw_x .. r_sigma_vz_mps) and side of the sigmas
// within kAtBoundLogTolerance (0.1 %) of a bound, e.g. "sigma_jw_z (lower, 0.0001)".
inline constexpr double kAtBoundLogTolerance = 1e-3;
std::vector<std::string> SigmasAtBounds(const NoiseParameters<double>& noise,
                                        const LogSigmaBounds& bounds);

const char* TuneObjectiveName(TuneObjective objective);
Json TuneResultToJson(const TuneResult& result);
// Checks that `json` is what TuneResultToJson writes: exactly its keys, the objective and
// its unit named, counts whole and >= 0, times finite and >= 0, RMSEs finite and >= 0 or
// null (no truth), objectives numbers or null (a start that diverged). Throws InputError
// naming `source`, the line and `path`.<key>.
void CheckTuneResultJson(const Json& json, const std::string& source, const std::string& path);

}  // namespace adsbtrack
