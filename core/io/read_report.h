// What a reader kept and what it skipped, for logs and `filter --metrics`.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/io/altitude_source.h"

namespace adsbtrack {

struct ReadReport {
  int rows_read = 0;        // data rows seen (not header, blank or comment lines)
  int rows_used = 0;        // rows that became messages
  int rows_skipped = 0;     // bad rows: unparsable, non-finite or impossible values
  int duplicates = 0;       // same time as the previous message: dropped
  int out_of_order = 0;     // earlier than the previous message: dropped
  // Feeds (core/io/aircraft_clock_guard.h): messages off their aircraft's clock (dropped),
  // aircraft restarted on a clock stepped back.
  int clock_outliers = 0;
  int clock_restarts = 0;
  int clock_steps = 0;  // feeds: steps back of the feed clock (FeedReport::clock_steps)
  int address_twins = 0;  // feeds: addresses split into two aircraft (address_twins.h)
  std::vector<int> skipped_lines;  // the first kMaxListedLines bad rows' line numbers
  std::map<std::string, int> skipped_by_reason;
  // Feeds only (core/io/altitude_source.h): the altitude asked for, the positions given the
  // barometric one for lack of a geometric one (auto), and those dropped for lack of the
  // one asked for (geo, baro; also in rows_skipped or the reader's ignored records).
  std::optional<AltitudeSource> altitude;
  int altitude_fallbacks = 0;
  int altitude_unavailable = 0;
  int velocity_unavailable = 0;  // FeedReport::velocity_unavailable
  // Feeds only: the FeedReport's other terms of its accounting invariant
  // (core/io/feed_report.h), so that a feed's every row is accounted for here too.
  int on_ground = 0;
  int ignored_records = 0;
  int undecoded_messages = 0;
  int positions_without_velocity = 0;
  int velocity_records = 0;
  int messages_in_short_segments = 0;

  static constexpr int kMaxListedLines = 50;

  // Records a skipped row and logs `file:line: field: reason` (the first kMaxLogged).
  void Skip(const std::string& file, int line, const std::string& field,
            const std::string& reason);
  // Logs a one-line summary when anything was skipped or dropped.
  void LogSummary(const std::string& file) const;

  static constexpr int kMaxLogged = 20;
};

}  // namespace adsbtrack
