#include "core/io/sbs_merger.h"

#include <charconv>
#include <cmath>
#include <ctime>
#include <optional>
#include <string_view>

#include "core/util/errors.h"
#include "core/io/bounded_line.h"
#include "core/io/csv_table.h"

namespace adsbtrack {
namespace {

constexpr double kMetresPerFoot = 0.3048;
constexpr double kMpsPerKnot = 1852.0 / 3600.0;
constexpr double kMpsPerFootPerMinute = 0.3048 / 60.0;

// 0-based field indices (the header comment numbers them from 1).
constexpr std::size_t kRecordType = 0, kMessageType = 1, kHexIdent = 4, kDateGenerated = 6,
                      kTimeGenerated = 7, kDateLogged = 8, kTimeLogged = 9, kCallsign = 10,
                      kAltitude = 11,
                      kGroundSpeed = 12, kTrack = 13, kLatitude = 14, kLongitude = 15,
                      kVerticalRate = 16, kOnGround = 21;
constexpr std::size_t kPositionFieldsNeeded = kLongitude + 1;
constexpr std::size_t kVelocityFieldsNeeded = kVerticalRate + 1;

bool ParseInt(std::string_view text, int* value) {
  if (text.empty()) return false;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), *value);
  return error == std::errc() && end == text.data() + text.size();
}

// UNIX seconds of 00:00:00 UTC on "YYYY/MM/DD" (or "YYYY-MM-DD").
bool ParseDate(std::string_view date, double* day_s) {
  date = TrimSpaces(date);
  const std::size_t first = date.find_first_of("/-");
  const std::size_t second =
      first == std::string_view::npos ? first : date.find_first_of("/-", first + 1);
  if (second == std::string_view::npos) return false;
  int year = 0, month = 0, day = 0;
  if (!ParseInt(date.substr(0, first), &year) ||
      !ParseInt(date.substr(first + 1, second - first - 1), &month) ||
      !ParseInt(date.substr(second + 1), &day)) {
    return false;
  }
  if (year < 1970 || year > 9999 || month < 1 || month > 12 || day < 1 || day > 31) return false;
  std::tm tm{};
  tm.tm_year = year - 1900;
  tm.tm_mon = month - 1;
  tm.tm_mday = day;
  const std::time_t seconds = timegm(&tm);
  // timegm normalises 2016/02/31 to March 2: reject dates that do not survive it.
  if (tm.tm_mday != day || tm.tm_mon != month - 1) return false;
  *day_s = static_cast<double>(seconds);
  return true;
}

// Seconds since midnight of "HH:MM:SS[.fff]".
bool ParseTimeOfDay(std::string_view time, double* seconds_of_day) {
  time = TrimSpaces(time);
  const std::size_t first = time.find(':');
  const std::size_t second = first == std::string_view::npos ? first : time.find(':', first + 1);
  if (second == std::string_view::npos) return false;
  int hour = 0, minute = 0;
  if (!ParseInt(time.substr(0, first), &hour) ||
      !ParseInt(time.substr(first + 1, second - first - 1), &minute)) {
    return false;
  }
  const std::string_view seconds_text = time.substr(second + 1);
  if (seconds_text.empty() || seconds_text.front() < '0' || seconds_text.front() > '9') {
    return false;
  }
  std::string why;
  const std::optional<double> seconds = ParseFiniteDouble(seconds_text, &why);
  if (!seconds || hour < 0 || hour > 23 || minute < 0 || minute > 59 || *seconds < 0.0 ||
      *seconds >= 61.0) {
    return false;
  }
  *seconds_of_day = 3600.0 * hour + 60.0 * minute + *seconds;
  return true;
}

enum class Flag { kTrue, kFalse, kBad };

Flag ParseSbsFlag(std::string_view text) {
  text = TrimSpaces(text);
  if (text.empty() || text == "0") return Flag::kFalse;
  if (text == "-1" || text == "1") return Flag::kTrue;
  return Flag::kBad;
}

bool IsOtherRecordType(std::string_view type) {
  return type == "SEL" || type == "ID" || type == "AIR" || type == "STA" || type == "CLK";
}

}  // namespace

void ValidateSbsReadOptions(const SbsReadOptions& options) {
  ValidateFeedReadOptions(options.feed);
  if (!(std::isfinite(options.max_velocity_age_s) && options.max_velocity_age_s > 0.0)) {
    throw UsageError("SBS reading: max_velocity_age_s must be a positive number of seconds");
  }
}

SbsLineMerger::SbsLineMerger(const SbsReadOptions& options, FeedReport* report,
                             SbsMessageSink* sink)
    : options_(options),
      report_(report),
      skips_(options.feed, report),
      merger_(options.max_velocity_age_s, report, sink) {}

void SbsLineMerger::Line(int line, std::string_view text) {
  f_.clear();
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    if (comma == std::string_view::npos) {
      f_.push_back(text.substr(start));
      break;
    }
    f_.push_back(text.substr(start, comma - start));
    start = comma + 1;
  }
  ++report_->rows_read;
  const std::string_view record = TrimSpaces(f_[kRecordType]);
  if (record != "MSG") {
    if (IsOtherRecordType(record)) {
      ++report_->ignored_records;
    } else {
      skips_.Skip(line, SkipReason::kNotANumber, "record type",
                  "'" + std::string(record) + "' is not an SBS record type");
    }
    return;
  }
  int type = 0;
  if (f_.size() <= kMessageType) {
    skips_.Skip(line, SkipReason::kTooFewFields, "", "1 field, need 2");
    return;
  }
  if (!ParseInt(TrimSpaces(f_[kMessageType]), &type) || type < 1 || type > 8) {
    skips_.Skip(line, SkipReason::kNotANumber, "transmission type", "not 1 to 8");
    return;
  }
  if (type == 3) {
    Position(line);
  } else if (type == 4) {
    VelocityRecord(line);
  } else if (type == 1) {
    IdentificationRecord(line);
  } else {
    ++report_->ignored_records;
  }
}

void SbsLineMerger::LineTooLong(int line) {
  ++report_->rows_read;
  skips_.Skip(line, SkipReason::kLineTooLong, "", LineTooLongReason());
}

bool SbsLineMerger::Time(int line, double* t_s) {
  std::size_t date_index = kDateGenerated, time_index = kTimeGenerated;
  if (IsMissingField(f_[kDateGenerated]) || IsMissingField(f_[kTimeGenerated])) {
    date_index = kDateLogged;
    time_index = kTimeLogged;
  }
  if (IsMissingField(f_[date_index]) || IsMissingField(f_[time_index])) {
    skips_.Skip(line, SkipReason::kMissingValue, "time generated", "empty");
    return false;
  }
  const std::string_view date = TrimSpaces(f_[date_index]);
  if (date != cached_date_) {
    double day_s = kNaN;
    if (!ParseDate(date, &day_s)) {
      skips_.Skip(line, SkipReason::kNotANumber,
                  date_index == kDateGenerated ? "date generated" : "date logged",
                  "not a date YYYY/MM/DD");
      return false;
    }
    cached_date_.assign(date.data(), date.size());
    cached_day_s_ = day_s;
  }
  double seconds_of_day = 0.0;
  if (!ParseTimeOfDay(f_[time_index], &seconds_of_day)) {
    skips_.Skip(line, SkipReason::kNotANumber,
                time_index == kTimeGenerated ? "time generated" : "time logged",
                "not a time HH:MM:SS.fff");
    return false;
  }
  *t_s = cached_day_s_ + seconds_of_day;
  return true;
}

bool SbsLineMerger::CallsignField(int line, Callsign* callsign) {
  if (f_.size() <= kCallsign || IsMissingField(f_[kCallsign])) return true;
  if (ParseCallsign(f_[kCallsign], callsign)) return true;
  skips_.Skip(line, SkipReason::kNotANumber, "callsign", kNotACallsign);
  return false;
}

void SbsLineMerger::IdentificationRecord(int line) {
  Callsign callsign;
  if (f_.size() <= kCallsign || IsMissingField(f_[kCallsign])) {
    ++report_->ignored_records;  // nothing to learn from it
    return;
  }
  if (!HexIdent(line) || !CallsignField(line, &callsign)) return;
  double t_s = kNaN;
  if (!Time(line, &t_s)) return;
  ++report_->ignored_records;  // used for its callsign, but no position or velocity
  merger_.Identification(icao24_, t_s, callsign);
}

void SbsLineMerger::Position(int line) {
  if (f_.size() < kPositionFieldsNeeded) {
    skips_.Skip(line, SkipReason::kTooFewFields, "",
                std::to_string(f_.size()) + " fields, need " +
                    std::to_string(kPositionFieldsNeeded) + " for MSG,3");
    return;
  }
  if (f_.size() > kOnGround) {
    const Flag on_ground = ParseSbsFlag(f_[kOnGround]);
    if (on_ground == Flag::kTrue) {
      ++report_->on_ground;
      return;
    }
    if (on_ground == Flag::kBad) {
      skips_.Skip(line, SkipReason::kNotANumber, "is on ground", "not a flag 0/-1/1");
      return;
    }
  }
  if (!HexIdent(line)) return;
  if (options_.altitude == AltitudeSource::kGeometric) {
    ++report_->altitude_unavailable;
    skips_.Skip(line, SkipReason::kMissingValue, "altitude",
                "barometric: SBS-1 has no geometric altitude (--altitude=geo)");
    return;
  }
  AdsbMessage m;
  m.source_line = line;
  double altitude_ft = kNaN;
  if (!Time(line, &m.t_s)) return;
  if (!skips_.Number(line, "altitude", f_[kAltitude], &altitude_ft)) return;
  m.alt_m = altitude_ft * kMetresPerFoot;
  if (!skips_.InRange(line, "altitude", m.alt_m, kMinAltitudeM, kMaxAltitudeM, "m")) return;
  if (!skips_.Number(line, "lat", f_[kLatitude], &m.lat_deg) ||
      !skips_.InRange(line, "lat", m.lat_deg, -kMaxAbsLatitudeDeg, kMaxAbsLatitudeDeg, "deg")) {
    return;
  }
  if (!skips_.Number(line, "lon", f_[kLongitude], &m.lon_deg) ||
      !skips_.InRange(line, "lon", m.lon_deg, -kMaxAbsLongitudeDeg, kMaxAbsLongitudeDeg,
                      "deg")) {
    return;
  }
  if (!CallsignField(line, &m.callsign)) return;
  if (options_.altitude == AltitudeSource::kGeometricElseBarometric) ++report_->altitude_fallbacks;
  merger_.Position(icao24_, m);
}

void SbsLineMerger::VelocityRecord(int line) {
  if (f_.size() < kVelocityFieldsNeeded) {
    skips_.Skip(line, SkipReason::kTooFewFields, "",
                std::to_string(f_.size()) + " fields, need " +
                    std::to_string(kVelocityFieldsNeeded) + " for MSG,4");
    return;
  }
  if (!HexIdent(line)) return;
  VelocityMessage v;
  double speed_kt = kNaN, vrate_ft_per_min = kNaN;
  if (!Time(line, &v.t_s)) return;
  if (!skips_.Number(line, "ground speed", f_[kGroundSpeed], &speed_kt)) return;
  v.speed_mps = speed_kt * kMpsPerKnot;
  if (!skips_.InRange(line, "ground speed", v.speed_mps, kMinSpeedMps, kMaxSpeedMps, "m/s")) {
    return;
  }
  if (!skips_.Number(line, "track", f_[kTrack], &v.track_deg) ||
      !skips_.InRange(line, "track", v.track_deg, kMinTrackDeg, kMaxTrackDeg, "deg")) {
    return;
  }
  if (!skips_.Number(line, "vertical rate", f_[kVerticalRate], &vrate_ft_per_min)) return;
  v.vrate_mps = vrate_ft_per_min * kMpsPerFootPerMinute;
  if (!skips_.InRange(line, "vertical rate", v.vrate_mps, -kMaxAbsVerticalRateMps,
                      kMaxAbsVerticalRateMps, "m/s")) {
    return;
  }
  ++report_->velocity_records;
  merger_.Velocity(icao24_, v);
}

bool SbsLineMerger::HexIdent(int line) {
  icao24_ = NormaliseIcao24(f_[kHexIdent]);
  if (icao24_.empty()) {
    if (IsMissingField(f_[kHexIdent])) {
      skips_.Skip(line, SkipReason::kMissingValue, "hex ident", "empty");
    } else {
      skips_.Skip(line, SkipReason::kNotANumber, "hex ident", "not a 24-bit hex address");
    }
    return false;
  }
  return true;
}

size_t SbsLineMerger::DropSilent(double before_s) { return merger_.DropSilent(before_s); }

void SbsLineMerger::Finish() {
  merger_.Finish();
  skips_.Finish();
}

bool ParseSbsDateTime(std::string_view date, std::string_view time, double* t_s) {
  double day_s = 0.0, seconds_of_day = 0.0;
  if (!ParseDate(date, &day_s) || !ParseTimeOfDay(time, &seconds_of_day)) return false;
  *t_s = day_s + seconds_of_day;
  return true;
}

}  // namespace adsbtrack
