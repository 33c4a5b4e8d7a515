#include "core/io/feed_segmenter.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/util/errors.h"

namespace adsbtrack {
namespace {

AdsbMessage At(double t_s, int line = 0) {
  AdsbMessage m;
  m.t_s = t_s;
  m.source_line = line;
  return m;
}

std::vector<double> Times(const Flight& flight) {
  std::vector<double> t;
  for (const AdsbMessage& m : flight.messages) t.push_back(m.t_s);
  return t;
}

class FeedSegmenterTest : public ::testing::Test {
 protected:
  FeedSegmenterTest() { report_.source = "feed.sbs"; }
  FeedReadOptions options_;
  FeedReport report_;
};

TEST_F(FeedSegmenterTest, SplitsInterleavedAircraftSortedByIcao24) {
  FeedSegmenter segmenter(options_, &report_);
  for (int i = 0; i < 3; ++i) {
    segmenter.Add("cccccc", At(10.0 + i));
    segmenter.Add("aaaaaa", At(20.0 + i));
  }
  const std::vector<Flight> flights = segmenter.Finish();
  ASSERT_EQ(flights.size(), 2u);
  EXPECT_EQ(flights[0].icao24, "aaaaaa");
  EXPECT_EQ(Times(flights[0]), (std::vector<double>{20, 21, 22}));
  EXPECT_EQ(flights[1].icao24, "cccccc");
  EXPECT_EQ(Times(flights[1]), (std::vector<double>{10, 11, 12}));
  for (const Flight& f : flights) {
    EXPECT_EQ(f.source, "feed.sbs");
    EXPECT_EQ(f.velocity_form, VelocityForm::kGroundSpeedTrackVrate);
  }
  EXPECT_EQ(report_.aircraft, 2);
  EXPECT_EQ(report_.segments, 2);
  EXPECT_EQ(report_.messages_used, 6);
}

// An aircraft heard every 29-31 s: the gap is 4 x the median of its last intervals, so 31 s
// does not cut it; 200 s does (over 4 x 29 = 116 s).
TEST_F(FeedSegmenterTest, GapFollowsTheAircraftsOwnInterval) {
  options_.max_gap_s = 30.0;
  FeedSegmenter segmenter(options_, &report_);
  std::vector<double> times;
  double t = 0.0;
  for (int k = 0; k < 20; ++k) {
    times.push_back(t);
    t += k % 2 == 0 ? 29.0 : 31.0;
  }
  for (const double time : times) segmenter.Add("aaaaaa", At(time));
  segmenter.Add("aaaaaa", At(times.back() + 200.0));
  const std::vector<Flight> flights = segmenter.Finish();
  ASSERT_EQ(flights.size(), 2u);
  EXPECT_EQ(Times(flights[0]), times);
  EXPECT_EQ(flights[1].messages.size(), 1u);
}

TEST_F(FeedSegmenterTest, GapLongerThanThresholdStartsNewSegment) {
  options_.max_gap_s = 30.0;
  FeedSegmenter segmenter(options_, &report_);
  for (double t : {0.0, 1.0, 31.0, 62.0, 62.5}) segmenter.Add("aaaaaa", At(t));
  const std::vector<Flight> flights = segmenter.Finish();
  // 1 -> 31 is exactly 30 s: same segment; 31 -> 62 is 31 s: a new one.
  ASSERT_EQ(flights.size(), 2u);
  EXPECT_EQ(Times(flights[0]), (std::vector<double>{0, 1, 31}));
  EXPECT_EQ(Times(flights[1]), (std::vector<double>{62, 62.5}));
  EXPECT_EQ(report_.aircraft, 1);
}

TEST_F(FeedSegmenterTest, DropsDuplicateAndOutOfOrderMessages) {
  FeedSegmenter segmenter(options_, &report_);
  for (double t : {1.0, 2.0, 2.0, 1.5, 3.0, 3.0, 0.0, 4.0}) segmenter.Add("aaaaaa", At(t));
  const std::vector<Flight> flights = segmenter.Finish();
  ASSERT_EQ(flights.size(), 1u);
  EXPECT_EQ(Times(flights[0]), (std::vector<double>{1, 2, 3, 4}));
  EXPECT_EQ(report_.duplicates, 2);
  EXPECT_EQ(report_.out_of_order, 2);
}

TEST_F(FeedSegmenterTest, OutOfOrderAcrossAGapIsStillDropped) {
  options_.min_segment_messages = 1;
  FeedSegmenter segmenter(options_, &report_);
  for (double t : {0.0, 100.0, 50.0}) segmenter.Add("aaaaaa", At(t));
  const std::vector<Flight> flights = segmenter.Finish();
  ASSERT_EQ(flights.size(), 2u);
  EXPECT_EQ(report_.out_of_order, 1);
}

TEST_F(FeedSegmenterTest, DropsAndCountsShortSegments) {
  options_.min_segment_messages = 3;
  FeedSegmenter segmenter(options_, &report_);
  for (double t : {0.0, 1.0, 100.0, 101.0, 102.0, 300.0}) segmenter.Add("aaaaaa", At(t));
  segmenter.Add("bbbbbb", At(5.0));
  const std::vector<Flight> flights = segmenter.Finish();
  ASSERT_EQ(flights.size(), 1u);
  EXPECT_EQ(Times(flights[0]), (std::vector<double>{100, 101, 102}));
  EXPECT_EQ(report_.short_segments, 3);
  EXPECT_EQ(report_.messages_in_short_segments, 4);
  EXPECT_EQ(report_.messages_used, 3);
  EXPECT_EQ(report_.aircraft, 1);
}

TEST_F(FeedSegmenterTest, KeepsMessageContentAndLineNumbers) {
  FeedSegmenter segmenter(options_, &report_);
  AdsbMessage m = At(1.0, 17);
  m.lat_deg = 52.5;
  m.speed_mps = 120.0;
  segmenter.Add("abcdef", m);
  segmenter.Add("abcdef", At(2.0, 18));
  const std::vector<Flight> flights = segmenter.Finish();
  ASSERT_EQ(flights.size(), 1u);
  EXPECT_EQ(flights[0].messages[0].source_line, 17);
  EXPECT_EQ(flights[0].messages[0].lat_deg, 52.5);
  EXPECT_EQ(flights[0].messages[0].speed_mps, 120.0);
  EXPECT_EQ(flights[0].messages[1].source_line, 18);
}

// Positions 1 s apart that jump 50 km and stay there: the jump's second position confirms a
// twin (core/io/address_twins.h), which takes the rest. With Twins::kAlreadySplit the
// address keeps them all, as a reader that split them already would want.
TEST_F(FeedSegmenterTest, AnAddressSplitAlreadyGetsNoTwin) {
  const auto add_all = [](FeedSegmenter* segmenter) {
    for (int i = 0; i < 8; ++i) {
      AdsbMessage m = At(100.0 + i);
      m.lat_deg = 50.0 + (i >= 4 ? 0.45 : 0.0);
      m.lon_deg = 8.0;
      segmenter->Add("abc123#2", m);
    }
  };
  FeedSegmenter splitting(options_, &report_);
  add_all(&splitting);
  const std::vector<Flight> split = splitting.Finish();
  ASSERT_EQ(split.size(), 2u);
  EXPECT_EQ(split[1].icao24, "abc123#2#2");
  EXPECT_EQ(report_.address_twins, 1);

  FeedReport kept_report;
  kept_report.source = "feed.sbs";
  FeedSegmenter keeping(options_, &kept_report, nullptr, FeedSegmenter::Order::kArrival,
                        FeedSegmenter::Twins::kAlreadySplit);
  add_all(&keeping);
  const std::vector<Flight> kept = keeping.Finish();
  ASSERT_EQ(kept.size(), 1u);
  EXPECT_EQ(kept[0].icao24, "abc123#2");
  EXPECT_EQ(kept[0].messages.size(), 8u);
  EXPECT_EQ(kept_report.address_twins, 0);
}

TEST(FeedReadOptions, RejectsNonsense) {
  FeedReadOptions options;
  EXPECT_NO_THROW(ValidateFeedReadOptions(options));
  options.max_gap_s = 0.0;
  EXPECT_THROW(ValidateFeedReadOptions(options), UsageError);
  options = {};
  options.min_segment_messages = 0;
  EXPECT_THROW(ValidateFeedReadOptions(options), UsageError);
  options = {};
  options.max_lines_kept = -1;
  EXPECT_THROW(ValidateFeedReadOptions(options), UsageError);
}

TEST(FeedReport, NormalisesIcao24AndRecognisesMissingValues) {
  EXPECT_EQ(NormaliseIcao24(" 4CA2D6 "), "4ca2d6");
  EXPECT_EQ(NormaliseIcao24("~4ca2d6"), "~4ca2d6");
  EXPECT_EQ(NormaliseIcao24("4CA2D"), "");
  EXPECT_EQ(NormaliseIcao24("4CA2DG"), "");
  EXPECT_TRUE(IsMissingField(""));
  EXPECT_TRUE(IsMissingField(" NA "));
  EXPECT_TRUE(IsMissingField("null"));
  EXPECT_FALSE(IsMissingField("NaN"));  // a bad value, not a missing one
  EXPECT_FALSE(IsMissingField("0"));
}

}  // namespace
}  // namespace adsbtrack
