#include "core/io/feed_report.h"

#include <glog/logging.h>

#include <cctype>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>

#include "core/util/errors.h"
#include "core/io/csv_table.h"

namespace adsbtrack {

const char* SkipReasonName(SkipReason reason) {
  switch (reason) {
    case SkipReason::kTooFewFields: return "too few fields";
    case SkipReason::kMissingValue: return "missing value";
    case SkipReason::kNotANumber: return "not a number";
    case SkipReason::kNotFinite: return "not finite";
    case SkipReason::kOutOfRange: return "out of range";
    case SkipReason::kLineTooLong: return "line too long";
  }
  return "unknown";
}

int FeedReport::skipped_total() const {
  int total = 0;
  for (const SkipTally& tally : skipped) total += tally.count;
  return total;
}

void FeedReport::NoteBadRow(int line, const std::string& field, const std::string& what) {
  if (first_bad_row.empty()) first_bad_row = InputError::Format(source, line, field, what);
}

std::string FeedReport::NothingUsable(std::string_view lacks) const {
  std::string message = std::string(lacks) + " (" + Counts() + ")";
  if (!first_bad_row.empty()) message += "; the first bad row: " + first_bad_row;
  return message;
}

std::string FeedReport::Counts() const {
  std::ostringstream out;
  out << rows_read << " rows, " << messages_used << " messages in "
      << segments << " segments of " << aircraft << " aircraft; skipped " << skipped_total();
  bool first = true;
  for (std::size_t i = 0; i < kSkipReasonCount; ++i) {
    if (skipped[i].count == 0) continue;
    out << (first ? " (" : ", ") << SkipReasonName(static_cast<SkipReason>(i)) << " "
        << skipped[i].count;
    first = false;
  }
  if (!first) out << ")";
  out << ", on ground " << on_ground << ", duplicates " << duplicates << ", out of order "
      << out_of_order << ", short segments " << short_segments << " ("
      << messages_in_short_segments << " messages)";
  if (clock_outliers > 0) out << ", off their aircraft's clock " << clock_outliers;
  if (clock_restarts > 0) out << ", restarts on a clock stepped back " << clock_restarts;
  if (clock_steps > 0) out << ", feed clock steps back " << clock_steps;
  if (address_twins > 0) out << ", addresses with two aircraft " << address_twins;
  if (velocity_records > 0) out << ", velocity records " << velocity_records;
  if (ignored_records > 0) out << ", ignored records " << ignored_records;
  if (undecoded_messages > 0) out << ", undecoded messages " << undecoded_messages;
  if (positions_without_velocity > 0) {
    out << ", positions without velocity " << positions_without_velocity;
  }
  if (altitude_fallbacks > 0) out << ", barometric altitude fallbacks " << altitude_fallbacks;
  if (altitude_unavailable > 0) {
    out << ", without the chosen altitude " << altitude_unavailable;
  }
  if (velocity_unavailable > 0) out << ", kept without velocity " << velocity_unavailable;
  return out.str();
}

void ValidateFeedReadOptions(const FeedReadOptions& options) {
  if (!(std::isfinite(options.max_gap_s) && options.max_gap_s > 0.0)) {
    throw UsageError("feed reading: max_gap_s must be a positive number of seconds");
  }
  if (options.min_segment_messages < 1) {
    throw UsageError("feed reading: min_segment_messages must be at least 1");
  }
  if (options.max_line_warnings < 0 || options.max_lines_kept < 0) {
    throw UsageError("feed reading: max_line_warnings and max_lines_kept must be >= 0");
  }
}

FeedReport& StartFeedReport(const std::string& name, FeedReport* report, FeedReport* local) {
  FeedReport& r = report != nullptr ? *report : *local;
  r = FeedReport();
  r.source = name;
  return r;
}

namespace {

// `what` quotes the input's own bytes: control and non-ASCII bytes are written as \xNN so
// that a binary line cannot garble the log or a terminal (SBS-1 is ASCII).
std::string Printable(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte < 0x20 || byte >= 0x7f) {
      static const char kHex[] = "0123456789abcdef";
      out += "\\x";
      out.push_back(kHex[byte >> 4]);
      out.push_back(kHex[byte & 0xf]);
    } else {
      out.push_back(c);
    }
  }
  return out;
}

}  // namespace

void SkipRecorder::Skip(int line, SkipReason reason, std::string_view field,
                        std::string_view raw_what) {
  const std::string what = Printable(raw_what);
  if (options_.strict && reason != SkipReason::kMissingValue) {
    throw InputError(report_->source, line, std::string(field), what);
  }
  if (reason != SkipReason::kMissingValue) report_->NoteBadRow(line, std::string(field), what);
  SkipTally& tally = report_->skipped[static_cast<std::size_t>(reason)];
  ++tally.count;
  if (static_cast<int>(tally.lines.size()) < options_.max_lines_kept) tally.lines.push_back(line);
  if (reason == SkipReason::kMissingValue) return;
  if (warnings_printed_ < options_.max_line_warnings) {
    ++warnings_printed_;
    LOG(WARNING) << InputError::Format(report_->source, line, std::string(field), what);
  } else {
    ++warnings_suppressed_;
  }
}

bool SkipRecorder::Number(int line, std::string_view field, std::string_view text,
                          double* value) {
  if (IsMissingField(text)) {
    Skip(line, SkipReason::kMissingValue, field, "empty");
    return false;
  }
  std::string why;
  const std::optional<double> parsed = ParseFiniteDouble(text, &why);
  if (!parsed) {
    Skip(line, why == "not finite" ? SkipReason::kNotFinite : SkipReason::kNotANumber, field,
         why);
    return false;
  }
  *value = *parsed;
  return true;
}

bool SkipRecorder::InRange(int line, std::string_view field, double value, double lo,
                           double hi, std::string_view unit) {
  if (value >= lo && value <= hi) return true;
  std::ostringstream what;
  what << value << " outside [" << lo << ", " << hi << "] " << unit;
  Skip(line, SkipReason::kOutOfRange, field, what.str());
  return false;
}

void SkipRecorder::Finish() const {
  if (warnings_suppressed_ > 0) {
    LOG(WARNING) << report_->source << ": " << warnings_suppressed_
                 << " more bad lines skipped without a warning each";
  }
}

std::string NormaliseIcao24(std::string_view text) {
  text = TrimSpaces(text);
  std::string out;
  if (!text.empty() && text.front() == '~') {
    out.push_back('~');
    text.remove_prefix(1);
  }
  if (text.size() != 6) return {};
  for (char ch : text) {
    if (!std::isxdigit(static_cast<unsigned char>(ch))) return {};
    out.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(ch))));
  }
  return out;
}

RowVelocity CombineRowVelocity(OptionalField speed, OptionalField track, OptionalField vrate,
                               double* speed_mps, double* track_deg) {
  RowVelocity row;
  row.corrupt = speed == OptionalField::kCorrupt || track == OptionalField::kCorrupt ||
                vrate == OptionalField::kCorrupt;
  const bool horizontal = speed == OptionalField::kValue && track == OptionalField::kValue;
  if (!horizontal) *speed_mps = *track_deg = std::numeric_limits<double>::quiet_NaN();
  row.unavailable = !horizontal || vrate != OptionalField::kValue;
  return row;
}

bool IsMissingField(std::string_view field) {
  field = TrimSpaces(field);
  return field.empty() || field == "NA" || field == "null" || field == "NULL";
}

}  // namespace adsbtrack
