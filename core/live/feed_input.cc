#include "core/live/feed_input.h"

#include <cstdint>
#include <cstdio>
#include <string_view>
#include <utility>

#include "core/io/csv_table.h"
#include "core/io/modes/beast.h"
#include "core/util/errors.h"

namespace adsbtrack {
namespace {

bool IsSbsRecord(std::string_view line) {
  for (std::string_view type : {"MSG,", "SEL,", "ID,", "AIR,", "STA,", "CLK,"}) {
    if (line.substr(0, type.size()) == type) return true;
  }
  return false;
}

// Up to 32 bytes, printable ASCII as is, anything else as \xHH.
std::string Quote(std::string_view bytes) {
  std::string text;
  for (std::size_t i = 0; i < bytes.size() && i < 32; ++i) {
    const auto c = static_cast<unsigned char>(bytes[i]);
    if (c >= 0x20 && c < 0x7f && c != '\\' && c != '"') {
      text += static_cast<char>(c);
    } else {
      char escaped[8];
      std::snprintf(escaped, sizeof(escaped), "\\x%02x", c);
      text += escaped;
    }
  }
  return "\"" + text + (bytes.size() > 32 ? "...\"" : "\"");
}

}  // namespace

void RequireAltitudeForLiveFormat(LiveFormat format, AltitudeSource altitude) {
  if (format == LiveFormat::kSbs && altitude == AltitudeSource::kGeometric) {
    throw UsageError("--altitude=geo: the feed is SBS-1, whose positions (MSG,3) carry the "
                     "barometric altitude only, so every one would be dropped; use auto or "
                     "baro (raw Mode S, AVR or Beast, has the geometric altitude)");
  }
}

LiveFormat ParseLiveFormat(const std::string& text) {
  if (text == "auto") return LiveFormat::kAuto;
  if (text == "sbs") return LiveFormat::kSbs;
  if (text == "avr") return LiveFormat::kAvr;
  if (text == "beast") return LiveFormat::kBeast;
  throw UsageError("--input_format must be auto, sbs, avr or beast (got '" + text + "')");
}

const char* LiveFormatName(LiveFormat format) {
  switch (format) {
    case LiveFormat::kSbs: return "sbs";
    case LiveFormat::kAvr: return "avr";
    case LiveFormat::kBeast: return "beast";
    case LiveFormat::kAuto: break;
  }
  return "auto";
}

LiveFeedInput::LiveFeedInput(LiveFormat format, LiveTracker* tracker, std::string name)
    : format_(format), tracker_(tracker), name_(std::move(name)),
      splitter_(tracker, kMaxLineBytes) {}

void LiveFeedInput::Bytes(const char* data, std::size_t size, double arrival_t_s) {
  if (format_ != LiveFormat::kAuto) {
    Deliver(data, size, arrival_t_s);
    return;
  }
  held_.append(data, size);
  if (!Detect(false)) return;
  RequireAltitudeForLiveFormat(format_, tracker_->options().sbs.altitude);
  const std::string held = std::move(held_);
  held_.clear();
  Deliver(held.data(), held.size(), arrival_t_s);
}

void LiveFeedInput::Cut(double arrival_t_s) {
  if (format_ == LiveFormat::kAuto) {
    if (held_.empty() || !Detect(true)) {
      held_.clear();  // blank: nothing to count
      return;
    }
    RequireAltitudeForLiveFormat(format_, tracker_->options().sbs.altitude);
    const std::string held = std::move(held_);
    held_.clear();
    Deliver(held.data(), held.size(), arrival_t_s);
  }
  if (format_ == LiveFormat::kSbs) {
    splitter_.Cut();
  } else {
    tracker_->ModesCut(arrival_t_s);
  }
}

bool DetectLiveFormat(std::string_view held, bool at_end, const std::string& name,
                      LiveFormat* format, const std::string& format_flag) {
  if (held.empty()) return false;
  if (static_cast<std::uint8_t>(held.front()) == modes::kBeastEscape) {
    *format = LiveFormat::kBeast;
    return true;
  }
  std::size_t start = 0;
  int line_number = 0;
  while (start < held.size()) {
    ++line_number;
    std::size_t end = held.find_first_of("\r\n", start);
    if (end == std::string::npos) {
      if (held.size() - start > kMaxLineBytes) end = held.size();  // refused below
      else if (at_end) end = held.size();
      else return false;
    }
    const std::string_view line = TrimSpaces(held.substr(start, end - start));
    start = end + 1;
    if (line.empty() || line.front() == '#') continue;
    if (IsSbsRecord(line)) {
      *format = LiveFormat::kSbs;
    } else if ((line.front() == '*' || line.front() == '@') && line.back() == ';') {
      *format = LiveFormat::kAvr;
    } else {
      throw InputError(name, line_number, "",
                       "cannot tell the feed's format from its first bytes " + Quote(held) +
                           ": it is not SBS-1 (MSG,... lines, port 30003), AVR (*HEX; or "
                           "@COUNTERHEX; lines, port 30002) or Beast (binary frames starting "
                           "0x1a, port 30005); set " +
                           format_flag + "=sbs|avr|beast if it is one of these");
    }
    return true;
  }
  if (held.size() > kMaxDetectBytes) {
    throw InputError(name, line_number, "",
                     "no data line in the feed's first " + std::to_string(kMaxDetectBytes) +
                         " bytes (only blank and # lines) to tell its format from; set " +
                         format_flag + "=sbs|avr|beast");
  }
  return false;
}

bool LiveFeedInput::Detect(bool at_end) {
  return DetectLiveFormat(held_, at_end, name_, &format_);
}

void LiveFeedInput::Deliver(const char* data, std::size_t size, double arrival_t_s) {
  switch (format_) {
    case LiveFormat::kSbs: splitter_.Bytes(data, size); break;
    case LiveFormat::kAvr:
      tracker_->ModesBytes(modes::Framing::kAvr, reinterpret_cast<const std::uint8_t*>(data),
                           size, arrival_t_s);
      break;
    case LiveFormat::kBeast:
      tracker_->ModesBytes(modes::Framing::kBeast, reinterpret_cast<const std::uint8_t*>(data),
                           size, arrival_t_s);
      break;
    case LiveFormat::kAuto: break;
  }
}

std::string LiveFeedHint(LiveFormat format, const LiveCounts& c) {
  if ((c.lines_in == 0 && c.garbage_bytes == 0) || c.estimates_out > 0 ||
      c.velocity_records > 0) {
    return "";
  }
  const int64_t modes_decoded = [&] {
    int64_t total = 0;
    for (const int64_t count : c.modes_outcomes) total += count;
    return total;
  }();
  switch (format) {
    case LiveFormat::kSbs:
      return "no SBS-1 line was usable: if the feed is raw Mode S (AVR from port 30002, Beast "
             "from port 30005), read it with --input_format=avr, beast or auto";
    case LiveFormat::kAvr:
    case LiveFormat::kBeast:
      if (modes_decoded == 0) {
        return std::string("no ") + LiveFormatName(format) +
               " message could be read: if the feed is SBS-1 (port 30003) or the other raw "
               "format, set --input_format=sbs, avr, beast or auto";
      }
      return std::string("no airborne position and velocity were decoded from the ") +
             LiveFormatName(format) + " messages (their outcomes are in the status line)";
    case LiveFormat::kAuto: break;
  }
  return "";
}

}  // namespace adsbtrack
