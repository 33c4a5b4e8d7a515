#include "core/io/sbs_reader.h"

#include <string_view>

#include "core/io/bounded_line.h"
#include "core/io/csv_table.h"
#include "core/io/feed_reader.h"
#include "core/io/feed_segmenter.h"

namespace adsbtrack {
namespace {

// SBS-1's parts of the feed reader (core/io/feed_reader.h).
struct SbsFormat {
  static constexpr FeedSegmenter::Order kOrder = FeedSegmenter::Order::kArrival;
  static constexpr const char* kNothingUsable = "no usable MSG,3/MSG,4 records";
  const SbsReadOptions& options;

  void Validate() const { ValidateSbsReadOptions(options); }
  // Every line of `in` through the merger into `segmenter`, whose report is `r`.
  void Rows(std::istream& in, const std::string& name, FeedReport& r,
            FeedSegmenter& segmenter) const;
};

void SbsFormat::Rows(std::istream& in, const std::string&, FeedReport& r,
                     FeedSegmenter& segmenter) const {
  SegmenterSink sink(&segmenter);
  SbsLineMerger merger(options, &r, &sink);
  std::string line;
  int line_number = 0;
  while (true) {
    const LineRead read = ReadBoundedLine(in, &line);
    if (read == LineRead::kEnd) break;
    ++line_number;
    if (read == LineRead::kTooLong) {
      merger.LineTooLong(line_number);
      continue;
    }
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line_number == 1 && line.compare(0, 3, "\xEF\xBB\xBF") == 0) line.erase(0, 3);
    const std::string_view trimmed = TrimSpaces(line);
    if (trimmed.empty() || trimmed.front() == '#') continue;
    merger.Line(line_number, trimmed);
  }
  merger.Finish();
}

}  // namespace

std::vector<Flight> ReadSbs(std::istream& in, const std::string& name,
                            const SbsReadOptions& options, FeedReport* report) {
  return ReadFeed(SbsFormat{options}, in, name, report);
}

std::vector<FeedSegment> ReadSbsSegments(std::istream& in, const std::string& name,
                                         const SbsReadOptions& options, SegmentSpill* spill,
                                         FeedReport* report, SegmenterStats* stats) {
  return ReadFeedSegments(SbsFormat{options}, in, name, spill, report, stats);
}

std::vector<Flight> ReadSbsFile(const std::string& path, const SbsReadOptions& options,
                                FeedReport* report) {
  return ReadFeedFile(SbsFormat{options}, path, report);
}

}  // namespace adsbtrack
