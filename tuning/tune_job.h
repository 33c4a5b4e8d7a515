// The work of `adsbtrack tune` on loaded inputs, shared by the command line and the Python
// module (python/), so both refuse the same inputs with the same messages and write the same
// record.
#pragma once

#include <string>
#include <vector>

#include "core/flight.h"
#include "core/io/json.h"
#include "core/io/load_tracks.h"
#include "core/noise_parameters.h"
#include "tuning/tune_result.h"

namespace adsbtrack {

// Moves `loaded`'s tracks into *pool. Throws InputError naming `name` when an rmse fit is
// asked of an input without truth rows.
void AddTuneInput(LoadedTracks loaded, const std::string& name, TuneObjective objective,
                  std::vector<CartesianTrack>* pool);

// The fit over the pool: the oracle / joint fit (rmse) or the likelihood fit. Throws
// InputError naming `first_name` when a likelihood fit has too few messages.
TuneResult RunTune(const std::vector<CartesianTrack>& pool, const std::string& first_name,
                   TuneObjective objective, const ImmParameters& initial,
                   const TuneOptions& options);

// The record `tune` writes under the parameters' "comment": the fit, the command, the
// inputs' names when `input_names` is an array (null: left out), the kind (likelihood, oracle
// for one input, joint for several) and gap_s.
Json TuneRecord(const TuneResult& result, const std::string& command, const Json& input_names,
                size_t inputs, double gap_s);

}  // namespace adsbtrack
