// The parameters JSON (docs/interfaces.md): what `tune` writes and `filter --params` reads.
//
// Keys (all optional; defaults are ImmParameters' defaults in core/estimation/noise_parameters.h):
//   sigma_vw[3]  CV acceleration noise, m s^-3/2      (default 0.5 x 3)
//   sigma_jw[3]  CJ jerk-rate noise, m s^-7/2          (default 0.05 x 3)
//   r_sigma[6]   observation sigmas, m and m/s         (default 10, 10, 10, 1, 1, 1)
//   trans[4]     row-major, trans[i][j] = P(j at k | i at k-1), 0 = CV, 1 = CJ; rows sum
//                to 1 within 1e-9, entries in [0, 1]   (default 0.95 0.05 0.05 0.95)
//   mu0[2]       initial mode probabilities, sum 1     (default 0.5 0.5)
//   p0_acc       initial acceleration sigma, m/s^2: a number or 3 numbers (default 1)
//   p0_jerk      initial jerk sigma, m/s^3: a number or 3 numbers (default 0.1)
//   gate_nis     per-model chi-square validation gate on the NIS (default 1000; <= 0: none)
// Sigmas must be finite and > 0. Unknown keys are an error (a misspelt key must not be
// silently ignored). Writers add an informational "comment" object that readers accept.
#pragma once

#include <string>

#include "core/io/json.h"
#include "core/estimation/noise_parameters.h"

namespace adsbtrack {

ImmParameters ParseImmParameters(const Json& json, const std::string& source);
ImmParameters ReadImmParameters(const std::string& path);
Json ImmParametersToJson(const ImmParameters& parameters);
// `info` (may be null) is stored under "comment": provenance, RMSE, solver summary. `path`
// "-" is standard output (WriteCommandOutput, core/io/atomic_file.h).
void WriteImmParameters(const std::string& path, const ImmParameters& parameters,
                        const Json& info = Json());

}  // namespace adsbtrack
