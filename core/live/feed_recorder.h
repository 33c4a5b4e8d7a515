// A receiver's feed recorded for `filter --connect` (record_loop.h): the bytes of its
// connections, as reads cut them, in the feed's format (`filter --format`: auto, detected
// from the first bytes as `track` detects a feed, feed_input.h; or sbs, avr, beast), to a
// recording that `filter` reads as a file once the recording has ended:
//   sbs          the SBS-1 bytes as received (each line carries its own date and time); a
//                line cut by a lost connection is ended there, so it is one bad row of its
//                own, never joined to the next connection's first line;
//   avr, beast   one `t_s,message` row per Mode S frame (the Mode S CSV, modes-csv,
//                core/io/modes_reader.h), t_s in UNIX seconds, written with 7 decimals:
//                  - a frame with the receiver's 12 MHz counter (Beast, AVR `@` lines): the
//                    counter time anchored at the first timed frame's arrival (TickClock,
//                    core/io/modes/tick_clock.h); after a lost connection the next timed
//                    frame re-anchors when its counter step and its arrival step differ by
//                    more than kModesResumeReanchorS, as `track` does;
//                  - any other frame (AVR `*` lines): the arrival time of the read that
//                    completed it (a socket has one; a file has none, which is why `filter`
//                    refuses such a file).
//                Mode A/C replies, malformed AVR lines and malformed Beast frames carry no
//                message to write: they are counted (RecordingCounts), not written.
// The recording's file lives in $TMPDIR (else /tmp) and is unlinked right after it is
// created (as core/io/segment_spool.h): no exit, not even SIGKILL, leaves it behind.
// Memory: a write buffer of kRecordingBufferBytes, and the bytes held for detection (at most
// kMaxDetectBytes plus one read).
#pragma once

#include <cstddef>
#include <cstdint>
#include <istream>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "core/io/altitude_source.h"
#include "core/io/feed_format.h"
#include "core/io/input_file.h"
#include "core/io/modes/avr.h"
#include "core/io/modes/beast.h"
#include "core/io/modes/frame.h"
#include "core/io/modes/tick_clock.h"
#include "core/live/feed_input.h"

namespace adsbtrack {

inline constexpr std::size_t kRecordingBufferBytes = std::size_t{1} << 20;

// An anonymous temporary file written once and then read once from its start.
class RecordingFile {
 public:
  // Creates the file; throws std::runtime_error naming it when that fails.
  RecordingFile();
  ~RecordingFile();
  RecordingFile(const RecordingFile&) = delete;
  RecordingFile& operator=(const RecordingFile&) = delete;

  // Throws std::runtime_error when the disk refuses the bytes.
  void Append(std::string_view bytes);
  // Writes what is buffered and returns a stream over the whole file from its start (valid
  // while this object lives); no Append after it.
  std::istream& Read();
  std::uint64_t bytes() const { return file_bytes_ + buffer_.size(); }

 private:
  void Flush();

  int fd_ = -1;
  std::string buffer_;
  std::uint64_t file_bytes_ = 0;
  std::unique_ptr<DescriptorStreambuf> streambuf_;
  std::unique_ptr<std::istream> stream_;
};

struct RecordingCounts {
  std::int64_t bytes_received = 0;
  std::int64_t messages = 0;          // Mode S frames written (avr, beast)
  std::int64_t arrival_stamped = 0;   // of which timed by their arrival (no counter)
  std::int64_t mode_ac = 0;           // Mode A/C replies: not written
  std::int64_t malformed = 0;         // malformed AVR lines or Beast frames: not written
  std::int64_t garbage_bytes = 0;     // Beast bytes outside any frame
  int clock_reanchors = 0;
};

class FeedRecorder {
 public:
  // `file` must outlive the recorder; `name` labels errors (HOST:PORT). `altitude`: the
  // filter's --altitude, checked against the format once known (RequireAltitudeForLiveFormat,
  // feed_input.h: geo on SBS-1 is refused at its first bytes, not after the recording).
  FeedRecorder(LiveFormat format, std::string name, RecordingFile* file,
               AltitudeSource altitude = AltitudeSource::kGeometricElseBarometric);

  // The next bytes of the feed, received at arrival_t_s (UNIX seconds). Throws InputError
  // when kAuto cannot tell the format (feed_input.h).
  void Bytes(const char* data, std::size_t size, double arrival_t_s);
  // The connection was lost; another may follow (see above).
  void Cut(double arrival_t_s);
  // The end of the recording: the bytes held for detection are judged, an AVR line without
  // line end is read, a Beast frame cut short is malformed.
  void Finish(double arrival_t_s);

  // kAuto until detected (nothing received, or only blank and # lines).
  LiveFormat format() const { return format_; }
  // How `filter` reads the recording: kSbs or kModesCsv; kAuto while format() is.
  FeedFormat file_format() const;
  RecordingCounts counts() const;

 private:
  void Deliver(const char* data, std::size_t size, double arrival_t_s);
  void WriteFrames(double arrival_t_s);
  void EndCut(double arrival_t_s);

  LiveFormat format_;
  std::string name_;
  RecordingFile* file_;
  AltitudeSource altitude_;
  std::string held_;  // kAuto: the bytes before the decision
  bool sbs_line_open_ = false;  // sbs: the last byte written was not a line end
  bool header_written_ = false;
  modes::AvrReader avr_;
  modes::BeastReader beast_;
  modes::TickClock clock_;
  std::vector<modes::Frame> frames_;
  std::string rows_;
  RecordingCounts counts_;
};

}  // namespace adsbtrack
