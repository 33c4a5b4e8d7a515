// The skeleton the feed readers share (opensky_reader.h, sbs_reader.h, modes_reader.h): a
// feed's rows into Flights, or into spilled FeedSegments for the streaming `filter`
// (core/pipeline/feed_stream.h). A format supplies only its own parts, the rest is here.
// The steps, in order:
//   1. format.Validate(): the format's option check (UsageError), before the report is
//      touched;
//   2. the report emptied and named `name` (StartFeedReport, feed_report.h);
//   3. a FeedSegmenter (feed_segmenter.h) in the format's Format::kOrder, with the spill
//      when reading segments;
//   4. format.Rows(in, name, r, segmenter): every row of the feed into the segmenter,
//      counted in the report `r`;
//   5. Finish, every Flight's unix_time as the caller says (UNIX seconds by default); or
//      FinishSegments, and the segmenter's stats;
//   6. the report's summary logged (LOG(INFO)); nothing kept is an InputError naming the
//      feed, "<Format::kNothingUsable> (<FeedReport::Counts>)".
//
// A format is a type with
//   static constexpr FeedSegmenter::Order kOrder;
//   static constexpr const char* kNothingUsable;  // what the feed lacks: "no usable rows"
//   options, whose .feed is the FeedReadOptions;
//   void Validate() const;
//   void Rows(std::istream& in, const std::string& name, FeedReport& r,
//             FeedSegmenter& segmenter) const;
#pragma once

#include <istream>
#include <string>
#include <vector>

#include "core/io/feed_report.h"
#include "core/io/feed_segmenter.h"
#include "core/io/input_file.h"
#include "core/track/flight.h"

namespace adsbtrack {

// Step 6: logs `r`'s summary; throws InputError(name, "<nothing_usable> (<counts>)") when
// `kept_nothing`.
void CheckFeedRead(const std::string& name, const FeedReport& r, bool kept_nothing,
                   const char* nothing_usable);

// Steps 1 to 6 with `finish(segmenter)` as step 5; returns what it returns.
template <class Format, class Finish>
auto ReadFeedKept(const Format& format, std::istream& in, const std::string& name,
                  SegmentSpill* spill, FeedReport* report, Finish finish) {
  format.Validate();
  FeedReport local;
  FeedReport& r = StartFeedReport(name, report, &local);
  FeedSegmenter segmenter(format.options.feed, &r, spill, Format::kOrder);
  format.Rows(in, name, r, segmenter);
  auto kept = finish(segmenter);
  CheckFeedRead(name, r, kept.empty(), Format::kNothingUsable);
  return kept;
}

// The flights of `in`; `name` is the file name used in messages and Flight::source,
// `unix_time` their Flight::unix_time. `report` may be null.
template <class Format>
std::vector<Flight> ReadFeed(const Format& format, std::istream& in, const std::string& name,
                             FeedReport* report, bool unix_time = true) {
  return ReadFeedKept(format, in, name, nullptr, report, [unix_time](FeedSegmenter& segmenter) {
    std::vector<Flight> flights = segmenter.Finish();
    for (Flight& flight : flights) flight.unix_time = unix_time;
    return flights;
  });
}

// The kept segments of `in`, their messages in `spill` (feed_segmenter.h). `report` and
// `stats` may be null.
template <class Format>
std::vector<FeedSegment> ReadFeedSegments(const Format& format, std::istream& in,
                                          const std::string& name, SegmentSpill* spill,
                                          FeedReport* report, SegmenterStats* stats) {
  return ReadFeedKept(format, in, name, spill, report, [stats](FeedSegmenter& segmenter) {
    std::vector<FeedSegment> segments = segmenter.FinishSegments();
    if (stats != nullptr) *stats = segmenter.stats();
    return segments;
  });
}

// ReadFeed of the file `path` (OpenInputFile, input_file.h: "-" is standard input), named
// `path`. Throws InputError when it cannot be opened, before anything else.
template <class Format>
std::vector<Flight> ReadFeedFile(const Format& format, const std::string& path,
                                 FeedReport* report) {
  const InputFile input = OpenInputFile(path);
  return ReadFeed(format, *input.stream, path, report);
}

}  // namespace adsbtrack
