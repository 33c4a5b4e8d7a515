#include "cli/cli_flags.h"

#include <limits>

DEFINE_string(input, "", "input file: flight CSV, Cartesian CSV, OpenSky or SBS (tune: CSV[,CSV...])");
DEFINE_string(output, "", "output file (written to a temporary name, then renamed)");
DEFINE_string(params, "", "parameters JSON (INTERFACES.md); default: the documented defaults");
DEFINE_string(format, "auto", "input format: auto | flight | cartesian | opensky | sbs");
DEFINE_double(central_meridian_deg, std::numeric_limits<double>::quiet_NaN(),
              "Gauss-Krueger central meridian; default: the first fix's longitude");
DEFINE_double(gap_s, 30.0, "a gap between messages longer than this (s) re-initialises the track");
DEFINE_bool(strict, false, "treat the first bad input row as an error instead of skipping it");
DEFINE_string(dataset, "", "dataset manifest (dataset.json, INTERFACES.md)");
DEFINE_int32(epochs, 15, "RNN training epochs");
