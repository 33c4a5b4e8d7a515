#!/usr/bin/env bash
# A long single-aircraft flight CSV for the streaming benchmark (bench/stream/run.sh):
# the ten data/uav10 flights chained in order, again and again, each copy 60 s after the
# previous one ends (a gap: `filter` restarts there), cut at ROWS data rows. The header is
# data/uav10's; comment lines are dropped. Deterministic: the same ROWS give the same bytes.
#
#   bench/stream/make_flight_csv.sh ROWS > /tmp/flight_ROWS.csv     (from the repository root)
#
# About 210 bytes a row: 10^6 rows are 0.2 GB, 10^7 rows 2.1 GB (do not commit them).
set -euo pipefail
rows=${1:?usage: make_flight_csv.sh ROWS}
flights=(data/uav10/flight*.csv)
per_round=$(cat "${flights[@]}" | grep -vc '^#\|^t_s')
rounds=$(( (rows + per_round - 1) / per_round ))
for ((r = 0; r < rounds; ++r)); do printf '%s\n' "${flights[@]}"; done |
  xargs awk -F, -v OFS=, -v rows="$rows" '
    FNR == 1 && NR > 1 { off = last + 60 - first_t; first_t = "" }
    /^#/ { next }
    $1 == "t_s" { if (!h) { print; h = 1 } next }
    {
      if (first_t == "") first_t = $1
      $1 = sprintf("%.6f", $1 + off); last = $1; print
      if (++n == rows) exit
    }'
