#include "core/io/feed_reader.h"

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "core/util/errors.h"

namespace adsbtrack {
namespace {

// The rows of a test feed: (aircraft, t_s), whatever the stream holds.
struct ListOptions {
  FeedReadOptions feed;
  bool valid = true;
  std::vector<std::pair<std::string, double>> rows;
};

template <FeedSegmenter::Order order>
struct ListFormat {
  static constexpr FeedSegmenter::Order kOrder = order;
  static constexpr const char* kNothingUsable = "no usable test rows";
  const ListOptions& options;

  void Validate() const {
    if (!options.valid) throw UsageError("test feed: invalid");
  }
  void Rows(std::istream&, const std::string&, FeedReport& r, FeedSegmenter& segmenter) const {
    for (const auto& [icao24, t_s] : options.rows) {
      ++r.rows_read;
      AdsbMessage m;
      m.t_s = t_s;
      segmenter.Add(icao24, m);
    }
  }
};

using ArrivalFormat = ListFormat<FeedSegmenter::Order::kArrival>;
using NotArrivalFormat = ListFormat<FeedSegmenter::Order::kNotArrival>;

class CollectingSpill : public SegmentSpill {
 public:
  void Append(size_t, const AdsbMessage*, size_t count) override { messages += count; }
  size_t messages = 0;
};

class FeedReaderTest : public ::testing::Test {
 protected:
  std::istringstream in_;
  ListOptions options_;
  FeedReport report_;
};

TEST_F(FeedReaderTest, FlightsAreNamedAfterTheFeedWithTheCallersClock) {
  options_.rows = {{"abcdef", 10.0}, {"abcdef", 11.0}, {"abcdef", 12.0}};
  const std::vector<Flight> flights = ReadFeed(ArrivalFormat{options_}, in_, "feed.test", &report_);
  ASSERT_EQ(flights.size(), 1u);
  EXPECT_EQ(flights[0].source, "feed.test");
  EXPECT_EQ(flights[0].messages.size(), 3u);
  EXPECT_TRUE(flights[0].unix_time);
  EXPECT_EQ(report_.source, "feed.test");
  EXPECT_EQ(report_.rows_read, 3);
  EXPECT_EQ(report_.messages_used, 3);

  const std::vector<Flight> relative =
      ReadFeed(ArrivalFormat{options_}, in_, "feed.test", nullptr, false);
  ASSERT_EQ(relative.size(), 1u);
  EXPECT_FALSE(relative[0].unix_time);
}

TEST_F(FeedReaderTest, NothingKeptIsAnInputErrorInTheFormatsWords) {
  try {
    ReadFeed(ArrivalFormat{options_}, in_, "feed.test", &report_);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "feed.test: no usable test rows (" + report_.Counts() + ")");
  }
  EXPECT_THROW(ReadFeedSegments(ArrivalFormat{options_}, in_, "feed.test", nullptr, nullptr,
                                nullptr),
               InputError);
}

TEST_F(FeedReaderTest, OptionsAreCheckedBeforeTheReportIsTouched) {
  options_.valid = false;
  options_.rows = {{"abcdef", 10.0}};
  report_.source = "earlier.test";
  report_.rows_read = 7;
  EXPECT_THROW(ReadFeed(ArrivalFormat{options_}, in_, "feed.test", &report_), UsageError);
  EXPECT_EQ(report_.source, "earlier.test");
  EXPECT_EQ(report_.rows_read, 7);
}

// An aircraft listed after one that ended 100 s later: a step back of the feed clock in
// arrival order, none otherwise (feed_segmenter.h).
TEST_F(FeedReaderTest, TheSegmenterTakesTheFormatsOrder) {
  options_.rows = {{"aaaaaa", 100.0}, {"aaaaaa", 101.0}, {"bbbbbb", 0.0}, {"bbbbbb", 1.0}};
  ReadFeed(ArrivalFormat{options_}, in_, "feed.test", &report_);
  EXPECT_EQ(report_.clock_steps, 1);
  ReadFeed(NotArrivalFormat{options_}, in_, "feed.test", &report_);
  EXPECT_EQ(report_.clock_steps, 0);
}

TEST_F(FeedReaderTest, SegmentsGoToTheSpillWithTheSegmentersStats) {
  options_.rows = {{"abcdef", 10.0}, {"abcdef", 11.0}, {"012345", 10.5}};
  CollectingSpill spill;
  SegmenterStats stats;
  const std::vector<FeedSegment> segments =
      ReadFeedSegments(NotArrivalFormat{options_}, in_, "feed.test", &spill, &report_, &stats);
  ASSERT_EQ(segments.size(), 2u);
  EXPECT_EQ(segments[0].icao24, "012345");
  EXPECT_EQ(segments[1].messages, 2u);
  EXPECT_EQ(spill.messages, 3u);
  EXPECT_EQ(stats.peak_aircraft_in_view, 2u);
  EXPECT_EQ(report_.segments, 2);
}

}  // namespace
}  // namespace adsbtrack
