// What a real-feed reader (OpenSky, SBS-1) did with a file: rows read, messages kept,
// and every row it left out, by reason, with the first line numbers of each reason.
// `filter --metrics` publishes these counts; the readers log a one-line summary.
//
// Accounting invariant, per file, once Finish() of the segmenter has run:
//   rows_read = skipped_total() + on_ground + ignored_records + undecoded_messages
//               + positions_without_velocity + velocity_records + duplicates + out_of_order
//               + messages_in_short_segments + messages_used
// (velocity_records: the usable SBS MSG,4 rows, whose values ride on the positions
// they are merged with; 0 for OpenSky, where every row carries both.)
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace adsbtrack {

// Why a row was left out before it reached the segmenter.
enum class SkipReason {
  kTooFewFields,  // the row ends before a field the reader needs
  kMissingValue,  // a needed field is empty (or "NA"/"null"): normal in OpenSky, not warned
  kNotANumber,    // text where a number, flag, hex address, date, time or callsign belongs
  kNotFinite,     // NaN, Inf, or a number that overflows a double
  kOutOfRange,    // a finite value that cannot be real (limits in feed_report.h below)
  kLineTooLong,   // longer than kMaxInputLineBytes (core/io/bounded_line.h): not parsed
};
inline constexpr std::size_t kSkipReasonCount = 6;

// "too few fields", "missing value", "not a number", "not finite", "out of range",
// "line too long".
const char* SkipReasonName(SkipReason reason);

// Physical limits beyond which a decoded value is a decoding or transmission error.
// Speeds are horizontal ground speeds; altitudes are above the ellipsoid or pressure
// altitudes, both in metres.
inline constexpr double kMaxAbsLatitudeDeg = 90.0;
inline constexpr double kMaxAbsLongitudeDeg = 180.0;
inline constexpr double kMinSpeedMps = 0.0;
inline constexpr double kMaxSpeedMps = 600.0;
inline constexpr double kMinAltitudeM = -500.0;
inline constexpr double kMaxAltitudeM = 25000.0;
inline constexpr double kMinTrackDeg = 0.0;   // track is reported in [0, 360]
inline constexpr double kMaxTrackDeg = 360.0;
// ADS-B encodes |vertical rate| up to 32,640 ft/min = 165.8 m/s.
inline constexpr double kMaxAbsVerticalRateMps = 166.0;

struct SkipTally {
  int count = 0;
  std::vector<int> lines;  // 1-based line numbers, the first FeedReadOptions::max_lines_kept
};

struct FeedReport {
  std::string source;     // file name
  int rows_read = 0;      // data records: not blank, not a comment, not the header
  int messages_used = 0;  // messages in the returned flights
  std::array<SkipTally, kSkipReasonCount> skipped{};
  int on_ground = 0;         // rows flagged on the ground (OpenSky onground, SBS MSG,3 flag)
  int ignored_records = 0;   // SBS: MSG types other than 3 and 4, and SEL/ID/AIR/STA/CLK;
                             // Mode S: decoded messages that are neither an airborne position
                             // nor a ground velocity with a vertical rate
  int undecoded_messages = 0;  // Mode S: bad CRC, unknown or unsupported format, no CPR pair,
                               // ... (core/io/modes/outcome.h; the log lists them by reason)
  int velocity_records = 0;  // SBS: usable MSG,4 rows (merged into positions, not messages)
  int positions_without_velocity = 0;  // SBS: MSG,3 with no MSG,4 within the age limit
  int altitude_fallbacks = 0;  // --altitude=auto: positions given the barometric altitude
                               // for lack of a geometric one (OpenSky, SBS-1, Mode S, tables)
  // --altitude=geo|baro: positions without that altitude (core/io/altitude_source.h), also
  // counted in the tally they were dropped under (not an extra term of the invariant).
  int altitude_unavailable = 0;
  // Messages kept for their position without a horizontal velocity or without a vertical
  // rate; not a term of the invariant. OpenSky: ground speed, track or vertical rate missing
  // or out of range; SBS-1, Mode S and merged tables: a position no velocity accompanied
  // within the age limit (core/io/position_velocity_merger.h).
  int velocity_unavailable = 0;
  int duplicates = 0;          // same time as the aircraft's previous kept message
  int out_of_order = 0;        // earlier than the aircraft's previous kept message
  // core/io/aircraft_clock_guard.h: messages off their aircraft's clock (dropped), and
  // aircraft started afresh on a clock that stepped back (each a new segment).
  int clock_outliers = 0;
  int clock_restarts = 0;
  // Steps back of the feed clock (core/io/feed_clock.h over every message's time in arrival
  // order, step: the feed's max_gap_s), each re-anchoring it (core/io/feed_segmenter.h).
  int clock_steps = 0;
  int address_twins = 0;       // second aircraft found on an address (address_twins.h)
  int aircraft = 0;            // distinct icao24 among the returned flights
  int segments = 0;            // flights returned
  int short_segments = 0;      // segments dropped for having too few messages
  int messages_in_short_segments = 0;
  // The first row skipped for a bad value (not a missing one), as InputError::Format gives
  // it ("file:line: field: what"); empty when none was (NoteBadRow).
  std::string first_bad_row;

  const SkipTally& Skipped(SkipReason reason) const {
    return skipped[static_cast<std::size_t>(reason)];
  }
  int skipped_total() const;
  // The counts on one line: "1500 rows, 1446 messages in 1 segments of 1 aircraft; ...".
  std::string Counts() const;
  // source + ": " + Counts(), for logs.
  std::string Summary() const { return source + ": " + Counts(); }
  // Keeps the row as first_bad_row unless one is kept already.
  void NoteBadRow(int line, const std::string& field, const std::string& what);
  // The message of a read that kept nothing: `lacks` ("no usable rows"), the counts, and the
  // first bad row, which says what the skipped rows are likely to share.
  std::string NothingUsable(std::string_view lacks) const;
};

// Reading options shared by the feed readers.
struct FeedReadOptions {
  // A gap strictly longer than this between consecutive kept messages of one aircraft
  // starts a new segment (a new Flight). Seconds, > 0.
  double max_gap_s = 30.0;
  // Segments with fewer kept messages are dropped (counted in short_segments). >= 1;
  // by default every segment is kept: a one-message segment is passed through (its estimate
  // is the fix, its sigmas R's) and counted in FeedReport::single_message_segments.
  int min_segment_messages = 1;
  // Per-line LOG(WARNING)s printed per file; later bad lines are only counted and one
  // summary warning says how many were not shown. Missing values are never warned.
  int max_line_warnings = 20;
  // Line numbers kept per skip reason in FeedReport::skipped[].lines.
  int max_lines_kept = 100;
  // `--strict`: the first row skipped for a bad value (too few fields, not a number, not
  // finite, out of range) is an InputError naming file, line and field. Missing values
  // ("", NA, null) are still skipped: real feeds carry them in normal operation.
  bool strict = false;
};

// Checks the options; throws UsageError naming the bad one.
void ValidateFeedReadOptions(const FeedReadOptions& options);

// The report a reader fills: *report when given, else *local; emptied and named `name`.
FeedReport& StartFeedReport(const std::string& name, FeedReport* report, FeedReport* local);

// Counts skipped rows into a FeedReport and prints the capped per-line warnings as
// `file:line: field: reason` (InputError::Format).
class SkipRecorder {
 public:
  SkipRecorder(const FeedReadOptions& options, FeedReport* report)
      : options_(options), report_(report) {}
  void Skip(int line, SkipReason reason, std::string_view field, std::string_view what);
  // Parses `text` as the finite number `field`; on failure records the skip (missing,
  // not a number, not finite) and returns false.
  bool Number(int line, std::string_view field, std::string_view text, double* value);
  // True when lo <= value <= hi; otherwise records an out-of-range skip
  // ("95 outside [-90, 90] deg") and returns false.
  bool InRange(int line, std::string_view field, double value, double lo, double hi,
               std::string_view unit);
  // Logs how many warnings were not shown, if any.
  void Finish() const;

 private:
  const FeedReadOptions& options_;
  FeedReport* report_;
  int warnings_printed_ = 0;
  int warnings_suppressed_ = 0;
};

// True for the spellings feeds use for "no value": empty, NA, null, NULL (after trimming).
bool IsMissingField(std::string_view field);

// A velocity field of a whole feed row (OpenSky, feed tables): a value; unavailable (missing,
// or finite and out of range: the row keeps its position without it, the value NaN); or
// corrupt (not a finite number: the row is skipped, its skip recorded by the parser).
enum class OptionalField { kValue, kUnavailable, kCorrupt };

// What a row's three velocity fields make of it: skipped when one is corrupt; otherwise its
// ground speed and track are NaN together when either is unavailable (no horizontal velocity
// without both), and it counts in FeedReport::velocity_unavailable, once it is kept, when any
// component is.
struct RowVelocity {
  bool corrupt = false;
  bool unavailable = false;
};
RowVelocity CombineRowVelocity(OptionalField speed, OptionalField track, OptionalField vrate,
                               double* speed_mps, double* track_deg);

// A 24-bit ICAO address as 6 hex digits, optionally after '~' (a non-ICAO address, as
// OpenSky and dump1090 mark TIS-B targets), surrounding spaces allowed. Returns the
// lower-case form, or an empty string when malformed.
std::string NormaliseIcao24(std::string_view text);

}  // namespace adsbtrack
