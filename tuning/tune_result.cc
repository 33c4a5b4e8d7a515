#include "tuning/tune_result.h"

#include <cmath>
#include <sstream>

namespace adsbtrack {

const char* TuneObjectiveName(TuneObjective objective) {
  return objective == TuneObjective::kRmse ? "rmse" : "likelihood";
}

Json TuneResultToJson(const TuneResult& result) {
  Json json = Json::Object();
  json.Set("objective", Json(TuneObjectiveName(result.objective)));
  json.Set("objective_unit", Json(result.objective == TuneObjective::kRmse ? "m" : "nats"));
  json.Set("initial_objective", Json(result.initial_objective));
  json.Set("final_objective", Json(result.final_objective));
  json.Set("rmse_total_m_before", Json(result.rmse_before_m));
  json.Set("rmse_total_m", Json(result.rmse_after_m));
  json.Set("iterations", Json(result.iterations));
  json.Set("time_s", Json(result.time_s));
  json.Set("isa", Json(result.isa));
  json.Set("termination", Json(result.termination));
  json.Set("best_start", Json(result.best_start));
  json.Set("tracks", Json(result.tracks));
  json.Set("truth_rows", Json(result.truth_rows));
  json.Set("likelihood_steps", Json(result.steps));
  Json starts = Json::Array();
  for (const StartReport& start : result.starts) {
    Json entry = Json::Object();
    entry.Set("label", Json(start.label));
    entry.Set("initial_objective", Json(start.initial_objective));
    entry.Set("final_objective", Json(start.final_objective));
    entry.Set("iterations", Json(start.iterations));
    entry.Set("termination", Json(start.termination));
    entry.Set("time_s", Json(start.time_s));
    starts.Append(entry);
  }
  json.Set("starts", starts);
  return json;
}

std::vector<std::string> SigmasAtBounds(const NoiseParameters<double>& noise,
                                        const LogSigmaBounds& bounds) {
  const LogSigmaVector log_sigma = ToLogSigma(noise);
  std::vector<std::string> names;
  for (int i = 0; i < kThetaSize; ++i) {
    const bool lower = log_sigma(i) <= bounds.lower(i) + kAtBoundLogTolerance;
    const bool upper = log_sigma(i) >= bounds.upper(i) - kAtBoundLogTolerance;
    if (!lower && !upper) continue;
    std::ostringstream name;
    name << ThetaColumnNames()[static_cast<size_t>(i)] << " (" << (lower ? "lower, " : "upper, ")
         << std::exp(lower ? bounds.lower(i) : bounds.upper(i)) << ")";
    names.push_back(name.str());
  }
  return names;
}

}  // namespace adsbtrack
