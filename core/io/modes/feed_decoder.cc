#include "core/io/modes/feed_decoder.h"

namespace adsbtrack::modes {

FeedDecoder::FeedDecoder(const FeedDecoderOptions& options)
    : framing_(options.framing),
      use_receiver_counter_(options.use_receiver_counter),
      clock_(options.reanchor_after_s),
      decoder_(options.decoder) {}

void FeedDecoder::Feed(const std::uint8_t* data, std::size_t size, double arrival_t_s,
                       std::vector<Record>* records) {
  frames_.clear();
  if (framing_ == Framing::kAvr) {
    avr_.Feed(reinterpret_cast<const char*>(data), size, &frames_);
  } else {
    beast_.Feed(data, size, &frames_);
  }
  DecodeFrames(arrival_t_s, records);
}

void FeedDecoder::Finish(double arrival_t_s, std::vector<Record>* records) {
  frames_.clear();
  if (framing_ == Framing::kAvr) {
    avr_.Finish(&frames_);
  } else {
    beast_.Finish();
  }
  DecodeFrames(arrival_t_s, records);
}

void FeedDecoder::Cut(double arrival_t_s, double reanchor_after_s,
                      std::vector<Record>* records) {
  Finish(arrival_t_s, records);
  clock_.Resume(reanchor_after_s);
}

void FeedDecoder::DecodeFrames(double arrival_t_s, std::vector<Record>* records) {
  Record record;
  for (const Frame& frame : frames_) {
    const double t_s = use_receiver_counter_ && frame.ticks_12mhz
                           ? clock_.Time(*frame.ticks_12mhz, arrival_t_s)
                           : arrival_t_s;
    if (IsRecordOutcome(decoder_.Decode(frame, t_s, &record))) records->push_back(record);
  }
}

}  // namespace adsbtrack::modes
