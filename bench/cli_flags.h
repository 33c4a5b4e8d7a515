// gflags shared by several commands (each command's own flags live in its cli_<name>.cc).
#pragma once

#include <gflags/gflags.h>

DECLARE_string(input);
DECLARE_string(output);
DECLARE_string(params);
DECLARE_string(format);
DECLARE_double(central_meridian_deg);
DECLARE_double(gap_s);
DECLARE_bool(strict);
DECLARE_string(dataset);
DECLARE_int32(epochs);
DECLARE_int32(max_iterations);     // cli_tune.cc: tune and train's joint fit
DECLARE_int32(polish_iterations);  // cli_tune.cc: tune and train's joint fit
DECLARE_int32(perturbation_rounds);  // cli_tune.cc: tune and train's joint fit
DECLARE_int32(kicks);                // cli_tune.cc: tune and train's joint fit
DECLARE_double(kick_factor);         // cli_tune.cc: tune and train's joint fit
DECLARE_int32(final_cloud_samples);  // cli_tune.cc: tune and train's joint fit
DECLARE_int32(perturbation_samples); // cli_tune.cc: tune and train's joint fit

namespace adsbtrack {
// Throws UsageError unless --max_iterations and --polish_iterations are >= 1.
void ValidateIterationFlags();
}  // namespace adsbtrack
