// The bytes of a live feed, as socket or standard-input reads cut them, to the live tracker
// in their format (`track --input_format`):
//   sbs    SBS-1 lines (port 30003) through the line splitter (line_splitter.h) to
//          LiveTracker::Line;
//   avr    AVR text (port 30002) and
//   beast  Beast binary (port 30005) to LiveTracker::ModesBytes, framed, timed and decoded
//          there (core/io/modes/feed_decoder.h), frames split across reads included;
//   auto   detected from the first bytes, as `filter` detects a file (core/io/feed_format.h):
//          0x1a first: beast; else the first line that is neither blank nor a `#` comment:
//          `*` or `@` ... `;` is avr, an SBS record type and a comma (MSG, SEL, ID, AIR, STA,
//          CLK) is sbs; anything else is an InputError naming the stream, quoting its first
//          bytes and the formats tried. A first data line longer than kMaxLineBytes is judged
//          by its first bytes; more than kMaxDetectBytes of blank and `#` lines before it is
//          refused too. The bytes read until the decision are held and then given to the
//          format's reader, so every byte is counted as if the format had been set.
//          Detection is made once; reconnects keep the format.
// Cut (a lost connection, the end of input): the SBS splitter's cut-off line is a partial
// line; a Beast frame cut short is a malformed frame, a cut AVR line is read as it is.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "core/io/altitude_source.h"
#include "core/live/line_splitter.h"
#include "core/live/live_tracker.h"

namespace adsbtrack {

enum class LiveFormat { kAuto, kSbs, kAvr, kBeast };

// The most bytes detection holds before the first data line.
inline constexpr std::size_t kMaxDetectBytes = 16 * kMaxLineBytes;

// "auto" | "sbs" | "avr" | "beast"; anything else is a UsageError naming the spellings.
LiveFormat ParseLiveFormat(const std::string& text);
const char* LiveFormatName(LiveFormat format);

// Detection as above on the bytes `held` of a stream's start (at_end: the stream ended, they
// are all there is); `name` labels errors. True with *format set once decided; false while
// more bytes are needed. Throws InputError as above, naming `format_flag` as the way out.
bool DetectLiveFormat(std::string_view held, bool at_end, const std::string& name,
                      LiveFormat* format, const std::string& format_flag = "--input_format");

class LiveFeedInput {
 public:
  // `tracker` must outlive the input; `name` labels errors ("stdin" or HOST:PORT).
  LiveFeedInput(LiveFormat format, LiveTracker* tracker, std::string name);

  // Throws InputError when kAuto cannot read the stream (see above).
  void Bytes(const char* data, std::size_t size, double arrival_t_s);
  void Cut(double arrival_t_s);

  // kAuto until detected.
  LiveFormat format() const { return format_; }

 private:
  // kAuto: decides on held_ (at_end: the stream ended, held_ is all there is); true when
  // decided.
  bool Detect(bool at_end);
  void Deliver(const char* data, std::size_t size, double arrival_t_s);

  LiveFormat format_;
  LiveTracker* tracker_;
  std::string name_;
  LineSplitter<LiveTracker> splitter_;
  std::string held_;  // kAuto: the bytes before the decision
};

// --altitude=geo on an SBS-1 feed (barometric only) is a UsageError saying why; kAuto
// checks it once detected. Every other pair is accepted.
void RequireAltitudeForLiveFormat(LiveFormat format, AltitudeSource altitude);

// A hint for the end of a run that used nothing of its input (every line or frame rejected,
// or rejected and ignored): which format the counts suggest and the flag to set; empty when
// the run used something.
std::string LiveFeedHint(LiveFormat format, const LiveCounts& counts);

}  // namespace adsbtrack
