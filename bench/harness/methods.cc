#include "bench/harness/methods.h"

#include <cmath>
#include <stdexcept>
#include <vector>

#include "core/adaptive_noise.h"
#include "core/io/params_json.h"
#include "core/kf6d.h"
#include "core/rnn/rnn_noise_provider.h"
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
    run = RunKf6d(track, &noise);
    ran_with = Json::Object();
    std::vector<double> r_sigma;
    for (int i = 0; i < 6; ++i) r_sigma.push_back(std::sqrt(noise.r(i, i)));
    ran_with.Set("r_sigma", Json::ArrayOf(r_sigma));
    ran_with.Set("q_over_r", Json(0.1));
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

TuneResult FitOracleTv(const CartesianTrack& track, const ImmParameters& oracle,
                       const TuneOptions& tune) {
  TuneOptions tv_tune = tune;
  tv_tune.init.reset();
  tv_tune.observation_noise = ObservationNoiseSource::kTrueColumns;
  return TuneOracle({track}, oracle, tv_tune);
}

}  // namespace adsbtrack
