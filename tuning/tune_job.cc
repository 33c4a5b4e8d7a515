#include "tuning/tune_job.h"

#include <utility>

#include "core/errors.h"
#include "tuning/likelihood_fit.h"
#include "tuning/oracle.h"
#include "tuning/rmse_objective.h"

namespace adsbtrack {

void AddTuneInput(LoadedTracks loaded, const std::string& name, TuneObjective objective,
                  std::vector<CartesianTrack>* pool) {
  if (objective == TuneObjective::kRmse && TotalTruthRows(loaded.tracks) == 0) {
    throw InputError(name, 0, "",
                     "no truth (true_lon_deg/true_lat_deg/true_alt_m or tx/ty/tz): "
                     "--objective=rmse needs the reference trajectory; "
                     "--objective=likelihood does not");
  }
  for (CartesianTrack& track : loaded.tracks) pool->push_back(std::move(track));
}

TuneResult RunTune(const std::vector<CartesianTrack>& pool, const std::string& first_name,
                   TuneObjective objective, const ImmParameters& initial,
                   const TuneOptions& options) {
  size_t samples = 0;
  for (const CartesianTrack& track : pool) samples += track.samples.size();
  if (objective == TuneObjective::kLikelihood && samples < 2 + pool.size()) {
    throw InputError(first_name, 0, "", "too few messages for a likelihood fit");
  }
  return objective == TuneObjective::kRmse ? TuneOracle(pool, initial, options)
                                           : FitLikelihood(pool, initial, options);
}

Json TuneRecord(const TuneResult& result, const std::string& command, const Json& input_names,
                size_t inputs, double gap_s) {
  Json info = TuneResultToJson(result);
  info.Set("command", Json(command));
  if (input_names.is_array()) info.Set("inputs", input_names);
  info.Set("kind", Json(result.objective == TuneObjective::kLikelihood ? "likelihood"
                        : inputs == 1                                 ? "oracle"
                                                                      : "joint"));
  info.Set("gap_s", Json(gap_s));
  return info;
}

}  // namespace adsbtrack
