#include "core/io/sbs_reader.h"

#include <glog/logging.h>

#include <string_view>

#include "core/util/errors.h"
#include "core/io/bounded_line.h"
#include "core/io/csv_table.h"
#include "core/io/feed_segmenter.h"
#include "core/io/input_file.h"

namespace adsbtrack {
namespace {

// Every line of `in` through the merger into `segmenter`, whose report is `r`.
void ReadLines(std::istream& in, const SbsReadOptions& options, FeedReport& r,
               FeedSegmenter& segmenter) {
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

void LogAndCheckSegments(const std::string& name, const FeedReport& r, bool empty) {
  LOG(INFO) << r.Summary();
  if (empty) {
    throw InputError(name, 0, "", "no usable MSG,3/MSG,4 records (" + r.Counts() + ")");
  }
}

FeedReport& ResetReport(const std::string& name, const SbsReadOptions& options,
                        FeedReport* report, FeedReport* local) {
  ValidateSbsReadOptions(options);
  return StartFeedReport(name, report, local);
}

}  // namespace

std::vector<Flight> ReadSbs(std::istream& in, const std::string& name,
                            const SbsReadOptions& options, FeedReport* report) {
  FeedReport local;
  FeedReport& r = ResetReport(name, options, report, &local);
  FeedSegmenter segmenter(options.feed, &r);
  ReadLines(in, options, r, segmenter);
  std::vector<Flight> flights = segmenter.Finish();
  for (Flight& flight : flights) flight.unix_time = true;
  LogAndCheckSegments(name, r, flights.empty());
  return flights;
}

std::vector<FeedSegment> ReadSbsSegments(std::istream& in, const std::string& name,
                                         const SbsReadOptions& options, SegmentSpill* spill,
                                         FeedReport* report, SegmenterStats* stats) {
  FeedReport local;
  FeedReport& r = ResetReport(name, options, report, &local);
  FeedSegmenter segmenter(options.feed, &r, spill);
  ReadLines(in, options, r, segmenter);
  std::vector<FeedSegment> segments = segmenter.FinishSegments();
  if (stats != nullptr) *stats = segmenter.stats();
  LogAndCheckSegments(name, r, segments.empty());
  return segments;
}

std::vector<Flight> ReadSbsFile(const std::string& path, const SbsReadOptions& options,
                                FeedReport* report) {
  const InputFile input = OpenInputFile(path);
  return ReadSbs(*input.stream, path, options, report);
}

}  // namespace adsbtrack
