#include "core/io/modes_reader.h"

#include <glog/logging.h>

#include <cmath>
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <stdexcept>
#include <sstream>
#include <string_view>
#include <variant>

#include "core/io/bounded_line.h"
#include "core/io/csv_table.h"
#include "core/io/feed_reader.h"
#include "core/io/modes/feed_decoder.h"
#include "core/io/modes/frame.h"
#include "core/io/modes/modes_decoder.h"
#include "core/io/modes/outcome.h"
#include "core/io/modes_record_router.h"
#include "core/util/errors.h"

namespace adsbtrack {
namespace {

// Decoded records into the merger, whose messages go to the segmenter.
class RecordRouter {
 public:
  RecordRouter(const SbsReadOptions& options, FeedReport* report, FeedSegmenter* segmenter,
               BroadcastLog* log)
      : sink_(segmenter), router_(options.max_velocity_age_s, report, &sink_, log, options.altitude) {}

  void Route(const modes::Record& record, int line) { router_.Route(record, line); }
  void Finish() { router_.merger().Finish(); }

 private:
  SegmenterSink sink_;
  ModesRecordRouter router_;
};

// Every outcome that gave no record is an undecoded message.
void CountOutcomes(const modes::OutcomeCounts& counts, const std::string& name, FeedReport* r) {
  r->rows_read += static_cast<int>(counts.total());
  r->undecoded_messages += static_cast<int>(counts.rejected());
  std::ostringstream reasons;
  for (std::size_t i = 0; i < modes::kOutcomeCount; ++i) {
    const auto outcome = static_cast<modes::Outcome>(i);
    if (counts[outcome] > 0) reasons << " " << modes::OutcomeName(outcome) << " " << counts[outcome] << ";";
  }
  LOG(INFO) << name << ": Mode S messages by outcome:" << reasons.str();
}

// The `t_s,message` CSV: a header naming both, then one message per row.
void ReadModesCsv(std::istream& in, const std::string& name, const FeedReadOptions& feed_options,
                  RecordRouter* router, FeedReport* r) {
  modes::Decoder decoder;
  std::string line;
  int line_number = 0;
  int t_column = -1, message_column = -1;
  SkipRecorder skips(feed_options, r);
  std::vector<std::string_view> fields;
  std::string unquoted;
  while (true) {
    const LineRead read = ReadBoundedLine(in, &line);
    if (read == LineRead::kEnd) break;
    ++line_number;
    if (read == LineRead::kTooLong) {
      if (t_column < 0) throw InputError(name, line_number, "", "header: " + LineTooLongReason());
      ++r->rows_read;
      skips.Skip(line_number, SkipReason::kLineTooLong, "", LineTooLongReason());
      continue;
    }
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::string_view trimmed = TrimSpaces(line);
    if (trimmed.empty() || trimmed.front() == '#') continue;
    CsvTable::SplitLine(trimmed, &fields, &unquoted);
    if (t_column < 0) {
      for (size_t i = 0; i < fields.size(); ++i) {
        if (fields[i] == "t_s") t_column = static_cast<int>(i);
        if (fields[i] == "message") message_column = static_cast<int>(i);
      }
      if (t_column < 0 || message_column < 0) {
        throw InputError(name, line_number, "", "a Mode S CSV needs the columns t_s and message");
      }
      continue;
    }
    const size_t needed = static_cast<size_t>(std::max(t_column, message_column)) + 1;
    if (fields.size() < needed) {
      ++r->rows_read;
      skips.Skip(line_number, SkipReason::kTooFewFields, "", "too few fields");
      continue;
    }
    double t_s = kNaN;
    if (!skips.Number(line_number, "t_s", fields[static_cast<size_t>(t_column)], &t_s)) {
      ++r->rows_read;
      continue;
    }
    const std::optional<modes::Frame> frame =
        modes::FrameFromHex(fields[static_cast<size_t>(message_column)]);
    if (!frame) {
      ++r->rows_read;
      skips.Skip(line_number, SkipReason::kNotANumber, "message", "not a 56- or 112-bit hex message");
      continue;
    }
    modes::Record record;
    if (modes::IsRecordOutcome(decoder.Decode(*frame, t_s, &record))) router->Route(record, line_number);
  }
  skips.Finish();
  CountOutcomes(decoder.counts(), name, r);
}

// AVR or Beast bytes through the stream decoder. The recording has no arrival times: 0 is the
// anchor of the receiver's counter.
void ReadModesStream(std::istream& in, const std::string& name, modes::Framing framing,
                     RecordRouter* router, FeedReport* r) {
  modes::FeedDecoderOptions options;
  options.framing = framing;
  modes::FeedDecoder feed(options);
  std::vector<char> buffer(size_t{1} << 16);
  std::vector<modes::Record> records;
  int index = 0;
  while (in) {
    in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    const std::streamsize got = in.gcount();
    if (got <= 0) break;
    records.clear();
    feed.Feed(reinterpret_cast<const std::uint8_t*>(buffer.data()), static_cast<size_t>(got), 0.0,
              &records);
    for (const modes::Record& record : records) router->Route(record, ++index);
  }
  if (in.bad()) throw InputError(name, 0, "", "read error");
  records.clear();
  feed.Finish(0.0, &records);
  for (const modes::Record& record : records) router->Route(record, ++index);
  const modes::OutcomeCounts& counts = feed.decoder().counts();
  if (counts.total() > 0 && !feed.clock().anchored()) {
    throw InputError(name, 0, "",
                     "AVR messages without @ timestamps carry no time: record them with the "
                     "receiver's MLAT timestamps, or track them live with `adsbtrack track`");
  }
  CountOutcomes(counts, name, r);
  if (framing == modes::Framing::kAvr) {
    r->undecoded_messages += static_cast<int>(feed.avr_counts().malformed);
    r->rows_read += static_cast<int>(feed.avr_counts().malformed);
  } else {
    r->undecoded_messages += static_cast<int>(feed.beast_counts().malformed);
    r->rows_read += static_cast<int>(feed.beast_counts().malformed);
  }
}

// Mode S's parts of the feed reader (core/io/feed_reader.h).
struct ModesFormat {
  static constexpr FeedSegmenter::Order kOrder = FeedSegmenter::Order::kArrival;
  static constexpr const char* kNothingUsable = "no airborne position merged with a velocity";
  FeedFormat format;
  const SbsReadOptions& options;
  BroadcastLog* log;

  void Validate() const { ValidateSbsReadOptions(options); }
  // Every record decoded from `in` through the router into `segmenter`, whose report is `r`.
  void Rows(std::istream& in, const std::string& name, FeedReport& r,
            FeedSegmenter& segmenter) const;
};

void ModesFormat::Rows(std::istream& in, const std::string& name, FeedReport& r,
                       FeedSegmenter& segmenter) const {
  RecordRouter router(options, &r, &segmenter, log);
  switch (format) {
    case FeedFormat::kModesCsv: ReadModesCsv(in, name, options.feed, &router, &r); break;
    case FeedFormat::kAvr: ReadModesStream(in, name, modes::Framing::kAvr, &router, &r); break;
    case FeedFormat::kBeast: ReadModesStream(in, name, modes::Framing::kBeast, &router, &r); break;
    default: throw std::logic_error("ReadModes: not a Mode S format");
  }
  router.Finish();
}

}  // namespace

std::vector<Flight> ReadModes(std::istream& in, const std::string& name, FeedFormat format,
                              const SbsReadOptions& options, FeedReport* report,
                              BroadcastLog* log) {
  return ReadFeed(ModesFormat{format, options, log}, in, name, report, FormatHasUnixTime(format));
}

std::vector<FeedSegment> ReadModesSegments(std::istream& in, const std::string& name,
                                           FeedFormat format, const SbsReadOptions& options,
                                           SegmentSpill* spill, FeedReport* report,
                                           SegmenterStats* stats, BroadcastLog* log) {
  return ReadFeedSegments(ModesFormat{format, options, log}, in, name, spill, report, stats);
}

}  // namespace adsbtrack
