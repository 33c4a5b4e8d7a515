// One receiver's raw Mode S byte stream, AVR text (port 30002) or Beast binary (port
// 30005), to timed records: the framing reader (avr.h or beast.h), the 12 MHz clock
// (tick_clock.h) and the per-aircraft decoder (modes_decoder.h) in one object, for a socket
// loop or a file replay:
//   FeedDecoder feed(options);
//   std::vector<modes::Record> records;
//   feed.Feed(buffer, bytes_read, now_s, &records);  // any cut of the stream
//   ... feed.Finish(now_s, &records);
// Record time: a frame carrying the receiver's counter gets the counter time, anchored at
// the first such frame's arrival time (unless use_receiver_counter is false); any other
// frame gets the arrival time given with its bytes.
// Counts: framing (avr_counts / beast_counts) + per-message outcomes (decoder().counts()):
//   frames read = decoder().counts().total(), records emitted = decoder().counts().records().
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "core/io/modes/avr.h"
#include "core/io/modes/beast.h"
#include "core/io/modes/modes_decoder.h"
#include "core/io/modes/tick_clock.h"

namespace adsbtrack::modes {

enum class Framing { kAvr, kBeast };

struct FeedDecoderOptions {
  Framing framing = Framing::kBeast;
  DecoderOptions decoder;
  bool use_receiver_counter = true;
  // TickClock's re-anchoring threshold, s (tick_clock.h WARNING 1); infinite: never.
  double reanchor_after_s = std::numeric_limits<double>::infinity();
};

class FeedDecoder {
 public:
  // Throws UsageError for bad decoder options.
  explicit FeedDecoder(const FeedDecoderOptions& options);

  // The next `size` bytes of the stream, received at arrival_t_s (UNIX seconds). Appends
  // the records of the frames they complete.
  void Feed(const std::uint8_t* data, std::size_t size, double arrival_t_s,
            std::vector<Record>* records);
  // The end of the stream: a last AVR line without line end is read; a Beast frame cut
  // short is counted as malformed.
  void Finish(double arrival_t_s, std::vector<Record>* records);
  // The stream was cut and will be taken up again (a lost TCP connection): Finish, and the
  // next timed frame re-anchors the clock when its counter step from the last frame differs
  // from its arrival step by more than `reanchor_after_s` (TickClock::Resume). The decoder
  // keeps its aircraft.
  void Cut(double arrival_t_s, double reanchor_after_s, std::vector<Record>* records);

  Decoder& decoder() { return decoder_; }
  const Decoder& decoder() const { return decoder_; }
  const AvrCounts& avr_counts() const { return avr_.counts(); }
  const BeastCounts& beast_counts() const { return beast_.counts(); }
  const TickClock& clock() const { return clock_; }

 private:
  void DecodeFrames(double arrival_t_s, std::vector<Record>* records);

  Framing framing_;
  bool use_receiver_counter_;
  AvrReader avr_;
  BeastReader beast_;
  TickClock clock_;
  Decoder decoder_;
  std::vector<Frame> frames_;  // reused between calls
};

}  // namespace adsbtrack::modes
