#!/usr/bin/env bash
# The streaming `filter`'s target (docs/performance.md, "Reading as a stream"): a 10^7-row
# flight CSV in at most 200 MB resident. For each row count, makes the input once
# (bench/stream/make_flight_csv.sh, into $STREAM_DIR, default /tmp) and runs
#   /usr/bin/time -v $BIN filter --input=F --output=E --metrics=M $FLAGS
# REPEAT times (default 1), printing per run the wall time, rows/s and peak resident set.
#
#   bench/stream/run.sh [ROWS ...]              (default: 1000000 10000000)
#   BIN=/other/adsbtrack FLAGS="--params=P.json" PIPE=1 REPEAT=3 bench/stream/run.sh 1000000
#
# PIPE=1 feeds the input through `cat |` and --input=- instead of naming the file.
# FEED=sbs or FEED=opensky makes a feed with many aircraft instead, of at least ROWS kept
# messages (bench/stream/make_feed.py): `FEED=sbs bench/stream/run.sh 1000000`.
# Run from the repository root on an otherwise idle machine; the inputs take 0.2 GB per
# 10^6 rows.
set -euo pipefail
BIN="${BIN:-build/bin/adsbtrack}"
FLAGS="${FLAGS:-}"
DIR="${STREAM_DIR:-/tmp}"
REPEAT="${REPEAT:-1}"
ROWS=("$@")
[ ${#ROWS[@]} -eq 0 ] && ROWS=(1000000 10000000)
for rows in "${ROWS[@]}"; do
  if [ -n "${FEED:-}" ]; then
    input="$DIR/adsbtrack_stream_${FEED}_$rows.txt"
    [ -s "$input" ] || /usr/bin/python3 bench/stream/make_feed.py "$FEED" "$rows" > "$input"
  else
    input="$DIR/adsbtrack_stream_flight_$rows.csv"
    [ -s "$input" ] || bench/stream/make_flight_csv.sh "$rows" > "$input"
  fi
  for ((r = 1; r <= REPEAT; ++r)); do
    log="$DIR/adsbtrack_stream_time.txt"
    if [ "${PIPE:-0}" = 1 ]; then
      cat "$input" | /usr/bin/time -v "$BIN" filter --input=- --output="$DIR/adsbtrack_stream_est.csv" \
        --metrics="$DIR/adsbtrack_stream_metrics.json" $FLAGS 2> "$log"
    else
      /usr/bin/time -v "$BIN" filter --input="$input" --output="$DIR/adsbtrack_stream_est.csv" \
        --metrics="$DIR/adsbtrack_stream_metrics.json" $FLAGS 2> "$log"
    fi
    awk -v rows="$rows" -F': ' '
      /Elapsed \(wall clock\)/ { n = split($2, p, ":"); wall = (n == 3 ? p[1] * 3600 : 0) + p[n - 1] * 60 + p[n] }
      /Maximum resident set size/ { rss = $2 / 1024 }
      /User time/ { user = $2 } /System time/ { sys = $2 }
      END { printf "filter: %d rows/messages: %.2f s wall, %.2f s CPU, %.0f per s, peak RSS %.1f MB\n",
                   rows, wall, user + sys, rows / wall, rss }' "$log"
  done
done
