#!/usr/bin/env bash
# The installed package as a user meets it: `cmake --install` into a fresh prefix, the
# example consumer (examples/filter_flight) configured with find_package(adsbtrack) against
# that prefix only, built and run; its estimates must be the installed executable's, byte
# for byte; the installed executable finds its figures plugin; the installed Python package
# imports and filters (when the module was built). Only public headers are installed, and
# every project header an installed one includes is installed too.
# Usage: install_test.sh SOURCE_DIR BUILD_DIR [PYTHON PYTHON_DIR]
#   PYTHON_DIR: where the package is installed, relative to the prefix
set -euo pipefail
source_dir="$1"
build_dir="$2"
python="${3:-}"
python_dir="${4:-}"
work="$(mktemp -d "${TMPDIR:-/tmp}/adsbtrack_install_XXXXXX")"
trap 'rm -rf "$work"' EXIT
prefix="$work/prefix"

cmake --install "$build_dir" --prefix "$prefix" >/dev/null
test -x "$prefix/bin/adsbtrack"
test -f "$prefix/lib/libadsbtrack_figures.so"
test -f "$prefix/lib/cmake/adsbtrack/adsbtrackConfig.cmake" ||
  test -f "$prefix"/lib/*/cmake/adsbtrack/adsbtrackConfig.cmake

# The exported package names its dependencies by imported target, never by a path of this
# machine's (a consumer's GeographicLib, Ceres or glog may be elsewhere).
if grep -rn -E '"/usr/|/usr/(lib|include|share)/' "$prefix"/lib/cmake/adsbtrack \
    "$prefix"/lib/*/cmake/adsbtrack 2>/dev/null; then
  echo "install_test: the exported package above names system paths"
  exit 1
fi
headers="$prefix/include/adsbtrack"
test -f "$headers/core/pipeline/filter_job.h"
# An internal header (the boundary of the instruction-set modules), not reachable from an
# entry point.
test ! -e "$headers/core/isa/imm_module.h"
while IFS= read -r header; do
  sed -n 's/^#include "\(core\/[^"]*\|data\/[^"]*\|tuning\/[^"]*\)".*/\1/p' "$header" |
    while IFS= read -r included; do
      test -f "$headers/$included" ||
        { echo "install_test: ${header#$headers/} includes $included, not installed"; exit 1; }
    done
done < <(find "$headers" -name '*.h')

cmake -S "$source_dir/examples/filter_flight" -B "$work/consumer" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$prefix" >/dev/null
cmake --build "$work/consumer" -j2 >/dev/null

flight="$source_dir/data/uav10/flight10.csv"
"$work/consumer/filter_flight" "$flight" >"$work/consumer.csv" 2>"$work/consumer.err"
grep -q "rmse_total_m" "$work/consumer.err"
# The consumer runs outside the prefix, without the instruction-set modules: the portable code.
ADSBTRACK_ISA=portable "$prefix/bin/adsbtrack" filter --input="$flight" --output="$work/cli.csv" \
  2>/dev/null
cmp "$work/consumer.csv" "$work/cli.csv"

"$prefix/bin/adsbtrack" filter --input="$flight" --output="$work/cli-auto.csv" 2>/dev/null

# The installed executable draws figures with the installed plugin.
"$prefix/bin/adsbtrack" plot --results="$source_dir/bench/results/results.json" \
  --out="$work/figures" 2>/dev/null
test -f "$work/figures/rmse_bars.png"

if [ -n "$python" ]; then
  site="$prefix/$python_dir"
  (cd "$work" && PYTHONPATH="$site" "$python" - "$flight" "$work/cli-auto.csv" "$site" <<'PY'
import os
import sys
import pandas as pd
import adsbtrack
assert adsbtrack.__file__.startswith(os.path.join(sys.argv[3], "adsbtrack")), adsbtrack.__file__
flight = pd.read_csv(sys.argv[1], comment="#", float_precision="round_trip")
estimates = adsbtrack.filter(flight)
# The package points the loader at the prefix's lib/: the modules load where the CPU has them.
cli = pd.read_csv(sys.argv[2], float_precision="round_trip")
assert estimates.attrs["metrics"]["isa"] in ("portable", "x86-64-v3", "x86-64-v4")
# The same values to the last bit (the package's columns are float64 where pandas reads
# whole numbers in the CSV as int64).
pd.testing.assert_frame_equal(estimates[list(cli.columns)].reset_index(drop=True), cli,
                              check_dtype=False, check_exact=True)
PY
  )
fi
echo "install_test: consumer and CLI agree; plugin and Python package found in $prefix"
