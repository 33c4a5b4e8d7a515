// The study's figures (bench/harness/study_report.h), per noise regime:
//   learning_curve_x<scale>.png     mean total RMSE over the test flights against the
//                                   training-set size, one line per method with its 95 %
//                                   bootstrap interval as error bars; the oracles (fitted on
//                                   each test flight, so constant in the size) as references.
//                                   Raw ADS-B is left out of the axes (it is several times
//                                   the filters' error and would flatten them) and quoted in
//                                   the title.
//   paired_differences_x<scale>.png per test flight at the largest training size, RNN minus
//                                   oracle and RNN minus empirical (m), flights sorted by the
//                                   difference; the mean and its 95 % interval as lines.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "core/io/json.h"

namespace adsbtrack {
namespace plots {

// (file name, PNG bytes) of every study figure; throws InputError when a key is missing.
std::vector<std::pair<std::string, std::string>> RenderStudyFigures(const Json& study,
                                                                    const std::string& source);

}  // namespace plots
}  // namespace adsbtrack
