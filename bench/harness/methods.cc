#include "bench/harness/methods.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/noise/adaptive_noise.h"
#include "core/io/params_json.h"
#include "core/track/kf6d.h"
#include "core/rnn/rnn_noise_provider.h"
#include "core/track/run_imm_smoother.h"
#include "tuning/oracle.h"

namespace adsbtrack {
namespace {

const ImmParameters& Need(const ImmParameters* parameters, const std::string& method) {
  if (parameters == nullptr) throw std::logic_error("method " + method + ": no parameters given");
  return *parameters;
}

}  // namespace

ImmParameters CvOnlyParameters(const NoiseParameters<double>& noise) {
  ImmParameters parameters;
  parameters.noise = noise;
  parameters.settings.trans << 1.0, 0.0, 1.0, 0.0;
  parameters.settings.mu0 = Eigen::Vector2d(1.0, 0.0);
  return parameters;
}

bool HasTrueNoiseColumns(const CartesianTrack& track) {
  if (track.samples.empty()) return false;
  for (const CartesianSample& s : track.samples) {
    if (!s.has_noise_sigma) return false;
  }
  return true;
}

FilterRun RunMethod(const std::string& method, const CartesianTrack& track,
                    const MethodInputs& inputs, const RunOptions& options, Json* params) {
  Json ran_with;
  FilterRun run;
  if (method == "raw") {
    run = RunRaw(track);
  } else if (method == "kf6d") {
    Kf6dNoise noise;
    run = RunKf6d(track, Kf6dDt::kReal, &noise);
    ran_with = Json::Object();
    std::vector<double> r_sigma;
    for (int i = 0; i < 6; ++i) r_sigma.push_back(std::sqrt(noise.r(i, i)));
    ran_with.Set("r_sigma", Json::ArrayOf(r_sigma));
    ran_with.Set("q_over_r", Json(0.1));
  } else if (method == "kf6d-smoother") {
    const Kf6dNoise noise = Kf6dNoiseFromTrack(track);
    RunKf6dSmoother(track, Kf6dDt::kReal, &run);
    ran_with = Json::Object();
    std::vector<double> r_sigma;
    for (int i = 0; i < 6; ++i) r_sigma.push_back(std::sqrt(noise.r(i, i)));
    ran_with.Set("r_sigma", Json::ArrayOf(r_sigma));
    ran_with.Set("q_over_r", Json(0.1));
  } else if (method == "empirical-smoother" || method == "oracle-smoother") {
    const bool empirical = method == "empirical-smoother";
    const ImmParameters& p =
        Need(empirical ? inputs.empirical : inputs.oracle, method);
    ConstantNoise provider(p.noise);
    RunImmSmoother(track, p.settings, options, &provider, &run);
    ran_with = ImmParametersToJson(p);
    ran_with.Set("smoother", Json("core/estimation/imm_smoother.h"));
  } else if (method == "empirical" || method == "cv" || method == "oracle") {
    const ImmParameters& p = Need(method == "empirical" ? inputs.empirical
                                  : method == "cv"      ? inputs.cv
                                                        : inputs.oracle,
                                  method);
    ConstantNoise provider(p.noise);
    run = RunImm(track, p.settings, options, &provider);
    ran_with = ImmParametersToJson(p);
  } else if (method == "oracle-tv") {
    const ImmParameters& p = Need(inputs.oracle_tv, method);
    TrueObservationNoise provider(p.noise);
    run = RunImm(track, p.settings, options, &provider);
    ran_with = ImmParametersToJson(p);
  } else if (method == "adaptive") {
    const ImmParameters& p = Need(inputs.empirical, method);
    AdaptiveObservationNoise provider(p.noise, p.settings);
    run = RunImm(track, p.settings, options, &provider);
    ran_with = ImmParametersToJson(p);
    ran_with.Set("window", Json(AdaptiveObservationNoise::kDefaultWindow));
  } else if (method == "rnn") {
    if (inputs.model == nullptr) throw std::logic_error("method rnn: no model given");
    const rnn::FeatureSet features = rnn::ModelFeatureSet(*inputs.model, "trained model");
    const ImmSettings settings = rnn::TrainedImmSettings(*inputs.model, "trained model");
    run = rnn::RunRnnFilter(track, *inputs.model, features, settings, options);
  } else {
    throw std::logic_error("unknown method '" + method + "'");
  }
  if (params != nullptr) *params = ran_with;
  return run;
}

std::string MethodDefinition(const std::string& method) {
  static const std::vector<std::pair<std::string, std::string>> kDefinitions = {
      {"raw", "the ADS-B positions as received, no filter"},
      {"kf6d", "the traffic library's KalmanFilter6D: constant velocity stepped by the real "
               "interval between messages (F and Q built from it; traffic steps 1 s), R from "
               "the flight's own rolling residuals, Q from R"},
      {"cv", "a single constant-velocity Kalman filter with its own joint fit over the training "
             "flights (what the IMM itself adds)"},
      {"empirical", "IMM-KF (CV + CJ), constant parameters from the joint fit over the "
                    "training flights"},
      {"oracle", "IMM-KF, constant parameters fitted on the test flight itself against its "
                 "truth (a hindsight bound)"},
      {"oracle-tv", "IMM-KF, the simulator's true per-message R and Q fitted on the test flight "
                    "given it (hindsight: the best a noise-adapting method could do)"},
      {"adaptive", "IMM-KF, R by residual covariance matching, Q and the starting R from "
                   "empirical"},
      {"rnn", "RNN-enhanced IMM-KF: an LSTM sets the 12 sigmas per window, trained on the "
              "training flights, its epoch selected on validation"},
      {"kf6d-smoother", "the traffic library's KalmanSmoother6D (kf6d forward, a backward pass, "
                        "their information-weighted fusion), its backward index aligned"},
      {"empirical-smoother", "the IMM fixed-interval smoother (filter --smooth) over the "
                             "empirical IMM-KF: offline, every message used for every estimate"},
      {"oracle-smoother", "the IMM fixed-interval smoother over the oracle IMM-KF (hindsight)"}};
  for (const auto& [name, definition] : kDefinitions) {
    if (name == method) return definition;
  }
  return "";
}

TuneResult FitOracleTv(const CartesianTrack& track, const ImmParameters& oracle,
                       const TuneOptions& tune) {
  TuneOptions tv_tune = tune;
  tv_tune.init.reset();
  tv_tune.observation_noise = ObservationNoiseSource::kTrueColumns;
  return TuneOracle({track}, oracle, tv_tune);
}

void CutToQuickBudget(TuneOptions* tune) {
  tune->starts = 1;
  tune->max_iterations = 15;
  tune->polish_max_iterations = 20;
  tune->perturbation_rounds = 0;
}

int QuickEpochs(bool quick, int epochs) { return quick ? std::min(epochs, 3) : epochs; }

}  // namespace adsbtrack
