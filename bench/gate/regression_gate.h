// The CI accuracy gate: a quick bench compared with the committed baseline.
//
// Regression: for every method in the baseline's summary, the new total RMSE may exceed
// the baseline's by at most tolerance_pct percent (a method missing from the new results
// is a regression too). Determinism: two runs with one seed must give identical results
// documents once timing fields (keys containing "time" or "seconds") are removed.
#pragma once

#include <string>
#include <vector>

#include "core/io/json.h"

namespace adsbtrack {

// Checks that `document` (a results.json or baseline read from `source`) has what the gate
// reads: a non-empty object "summary" whose every member is an object with a finite,
// non-negative number "rmse_total_m". Throws InputError naming the source, the line and the
// key path (summary.METHOD.rmse_total_m) otherwise, so that no gate passes on a document
// it could not judge.
void ValidateResultsSummary(const Json& document, const std::string& source);

// Both documents must have passed ValidateResultsSummary.
std::vector<std::string> CompareWithBaseline(const Json& results, const Json& baseline,
                                             double tolerance_pct);
// Paths of the values that differ between two results documents (timings ignored).
std::vector<std::string> DifferencesIgnoringTimes(const Json& a, const Json& b);

}  // namespace adsbtrack
