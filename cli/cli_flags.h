// gflags shared by several commands (each command's own flags live in its cli_<name>.cc).
#pragma once

#include <gflags/gflags.h>

#include <string>
#include <vector>

#include "core/io/load_arguments.h"  // kMaxGapS

DECLARE_string(input);
DECLARE_string(output);
DECLARE_string(params);
DECLARE_string(format);
DECLARE_double(central_meridian_deg);
DECLARE_double(gap_s);
DECLARE_string(noise);
DECLARE_bool(strict);
DECLARE_string(origin);
DECLARE_string(altitude);
DECLARE_string(connect);
DECLARE_int32(max_reconnects);
DECLARE_double(status_every_s);
DECLARE_string(dataset);
DECLARE_int32(epochs);

namespace adsbtrack {
struct TuneOptions;  // tuning/tune_result.h

// A flag's number as a user writes it: the shortest decimal text that reads back to the
// same double, in exponent form outside [1e-3, 1e6) (3e-4, 1e-6, 3.2e7, 0.001, 30, 1.5)
// where gflags prints 17 digits (0.00029999999999999997). NaN: "unset".
std::string NumberAsWritten(double value);

// True when flag NAME was not given on the command line (it keeps its default), as
// main.cc's SetFlags notes each flag it sets (NoteFlagGiven). Not gflags' is_default, which
// compares the value with the default and so calls a NaN default given (NaN equals nothing).
bool FlagIsDefault(const char* name);
void NoteFlagGiven(const std::string& name);

// Throws UsageError "--NAME must be in [lo, hi] (got V)" unless lo <= value <= hi.
void RequireFlagInRange(const char* name, double value, double lo, double hi);

// --central_meridian_deg unset or in [-180, 180]; --gap_s in (0, kMaxGapS].
void ValidateGridAndGapFlags();
// --origin: false for file (one grid per file), true for track (one per track); throws
// UsageError for anything else.
bool GridPerTrackFromFlag();

// The file names of a comma-separated list flag (--input of tune, --inputs of crossval):
// UsageError for an empty name (",,", a leading or a trailing comma) and for standard input
// ("-") named twice, which a second read would find empty.
std::vector<std::string> FileListFlag(const char* flag, const std::string& list);

// Throws UsageError when `dir` exists and is not a directory (--out of bench, simulate,
// plot): a bad argument, exit status 2, not a failure to create it.
void RequireOutputDirectory(const char* flag, const std::string& dir);

// The oracle search's flags, shared by tune and train's joint fit (defined in cli_tune.cc):
// throws UsageError unless --max_iterations and --polish_iterations are >= 1 and the
// rounds, clouds and kicks are in range.
void ValidateIterationFlags();

// --max_iterations, --polish_iterations, --perturbation_rounds, --perturbation_samples,
// --kicks, --kick_factor and --final_cloud_samples into `options`.
void ApplySearchFlags(TuneOptions* options);
}  // namespace adsbtrack
