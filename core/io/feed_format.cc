#include "core/io/feed_format.h"

#include <algorithm>
#include <fstream>
#include <vector>

#include "core/io/bounded_line.h"
#include "core/util/errors.h"
#include "core/io/csv_table.h"
#include "core/io/input_file.h"

namespace adsbtrack {
namespace {

std::string_view TrimHeaderName(std::string_view name) {
  name = TrimSpaces(name);
  if (name.size() >= 2 && name.front() == '"' && name.back() == '"') {
    name = TrimSpaces(name.substr(1, name.size() - 2));
  }
  return name;
}

std::vector<std::string_view> SplitHeader(std::string_view line) {
  std::vector<std::string_view> names;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    names.push_back(TrimHeaderName(line.substr(start, comma == line.npos ? line.npos
                                                                         : comma - start)));
    if (comma == line.npos) return names;
    start = comma + 1;
  }
}

bool Has(const std::vector<std::string_view>& names, std::string_view name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

bool StartsWithSbsRecord(std::string_view line) {
  for (std::string_view type : {"MSG,", "SEL,", "ID,", "AIR,", "STA,", "CLK,"}) {
    if (line.substr(0, type.size()) == type) return true;
  }
  return false;
}

}  // namespace

FeedFormat ParseFeedFormat(std::string_view text) {
  if (text == "auto") return FeedFormat::kAuto;
  if (text == "flight") return FeedFormat::kFlight;
  if (text == "cartesian") return FeedFormat::kCartesian;
  if (text == "opensky") return FeedFormat::kOpenSky;
  if (text == "sbs") return FeedFormat::kSbs;
  if (text == "avr") return FeedFormat::kAvr;
  if (text == "beast") return FeedFormat::kBeast;
  if (text == "modes-csv") return FeedFormat::kModesCsv;
  throw UsageError("input format '" + std::string(text) +
                   "': expected auto, flight, cartesian, opensky, sbs, avr, beast or modes-csv");
}

const char* FeedFormatName(FeedFormat format) {
  switch (format) {
    case FeedFormat::kAuto: return "auto";
    case FeedFormat::kFlight: return "flight";
    case FeedFormat::kCartesian: return "cartesian";
    case FeedFormat::kOpenSky: return "opensky";
    case FeedFormat::kSbs: return "sbs";
    case FeedFormat::kAvr: return "avr";
    case FeedFormat::kBeast: return "beast";
    case FeedFormat::kModesCsv: return "modes-csv";
  }
  return "unknown";
}

FeedFormat DetectFeedFormat(const std::string& path) {
  PeekableInput input(path);
  std::string peeked;
  return DetectFeedFormat(input.stream(), path, &peeked);
}

FeedFormat DetectFeedFormat(std::istream& in, const std::string& path, std::string* peeked) {
  std::string line;
  int line_number = 0;
  // Text is peeked a bounded line at a time (core/io/bounded_line.h: a longer line is kept
  // cut, which its reader then skips as too long); a Beast stream (first byte 0x1a) is
  // binary and judged by its first bytes, whole.
  const bool binary = in.peek() == 0x1a;
  while (binary ? static_cast<bool>(std::getline(in, line))
                : ReadBoundedLine(in, &line) != LineRead::kEnd) {
    ++line_number;
    peeked->append(line);
    if (!in.eof()) peeked->push_back('\n');
    if (line_number == 1 && line.size() >= 2 && line[0] == '\x1a' &&
        (line[1] == '1' || line[1] == '2' || line[1] == '3')) {
      return FeedFormat::kBeast;
    }
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line_number == 1 && line.compare(0, 3, "\xEF\xBB\xBF") == 0) line.erase(0, 3);
    const std::string_view trimmed = TrimSpaces(line);
    if (trimmed.empty() || trimmed.front() == '#') continue;

    if (StartsWithSbsRecord(trimmed)) return FeedFormat::kSbs;
    if ((trimmed.front() == '*' || trimmed.front() == '@') && trimmed.back() == ';') {
      return FeedFormat::kAvr;
    }
    const std::vector<std::string_view> names = SplitHeader(trimmed);
    if (Has(names, "icao24") &&
        (Has(names, "lastposupdate") || Has(names, "lastcontact") || Has(names, "baroaltitude"))) {
      return FeedFormat::kOpenSky;
    }
    if (Has(names, "t_s") && Has(names, "lon_deg")) return FeedFormat::kFlight;
    if (Has(names, "t_s") && Has(names, "message")) return FeedFormat::kModesCsv;
    if (names.size() >= 4 && names[0] == "t" && names[1] == "x" && names[2] == "y" &&
        names[3] == "z") {
      return FeedFormat::kCartesian;
    }
    throw InputError(path, line_number, "",
                     "unknown input format: tried sbs (a line starting MSG,), opensky (a header "
                     "with icao24 and lastposupdate/lastcontact/baroaltitude), flight (a header "
                     "with t_s and lon_deg), cartesian (a header t,x,y,z,...), avr (*HEX; or "
                     "@COUNTERHEX; lines), beast (binary frames starting 0x1a) and modes-csv (a "
                     "header with t_s and message); set the format explicitly if the file is one "
                     "of these");
  }
  throw InputError(path, 0, "", "no line to detect the input format from (empty file)");
}

FeedFormat ResolveFeedFormat(FeedFormat requested, const std::string& path) {
  return requested == FeedFormat::kAuto ? DetectFeedFormat(path) : requested;
}

bool FormatHasUnixTime(FeedFormat format) {
  return format == FeedFormat::kOpenSky || format == FeedFormat::kSbs ||
         format == FeedFormat::kModesCsv;
}

}  // namespace adsbtrack
