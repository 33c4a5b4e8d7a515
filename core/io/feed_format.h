// The input formats `filter` (and the other commands) accept, and detection by content.
//
// Detection reads the first line that is neither blank nor a `#` comment (a UTF-8 BOM
// and a CR line end are ignored) and decides, in this order:
//   1. sbs:       the line starts with an SBS record type and a comma:
//                 MSG, SEL, ID, AIR, STA or CLK;
//   2. opensky:   a header with `icao24` and one of `lastposupdate`, `lastcontact`,
//                 `baroaltitude`;
//   3. flight:    a header with `t_s` and `lon_deg` (docs/interfaces.md, "Flight CSV");
//   4. cartesian: a header whose first four columns are `t,x,y,z`;
//   5. beast:     the file starts with 0x1a and a frame type '1', '2' or '3' (Beast binary);
//   6. avr:       the line starts with `*` or `@` and ends with `;` (AVR text);
//   7. modes-csv: a header with `t_s` and `message` (raw Mode S in hex, core/io/modes_reader.h).
// (beast is looked for first, on the file's first bytes; avr after sbs; modes-csv after flight.)
// Header names are compared after trimming spaces and double quotes.
#pragma once

#include <istream>
#include <string>
#include <string_view>

namespace adsbtrack {

enum class FeedFormat { kAuto, kFlight, kCartesian, kOpenSky, kSbs, kAvr, kBeast, kModesCsv };

// "auto" | "flight" | "cartesian" | "opensky" | "sbs" | "avr" | "beast" | "modes-csv"; anything else is a UsageError
// that lists the accepted spellings.
FeedFormat ParseFeedFormat(std::string_view text);
const char* FeedFormatName(FeedFormat format);

// Whether the format's times are UNIX time (Flight::unix_time): OpenSky, SBS-1 and the Mode S
// `t_s,message` CSV; not the flight and Cartesian CSVs (a clock of their own) nor AVR and
// Beast (seconds of the receiver's counter from the first timed frame).
bool FormatHasUnixTime(FeedFormat format);

// The format of the file at `path`, never kAuto. Throws InputError when the file cannot
// be opened, has no line to judge by, or matches none of the formats (the message says
// which were tried).
FeedFormat DetectFeedFormat(const std::string& path);
// The same on an open stream: appends every byte it reads to *peeked, so that a caller
// reading a pipe can replay them (core/io/input_file.h, PeekableInput).
FeedFormat DetectFeedFormat(std::istream& in, const std::string& path, std::string* peeked);

// `requested` unless it is kAuto, else DetectFeedFormat(path).
FeedFormat ResolveFeedFormat(FeedFormat requested, const std::string& path);

}  // namespace adsbtrack
