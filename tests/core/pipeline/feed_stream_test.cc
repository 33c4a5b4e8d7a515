// The streaming feed `filter` (core/pipeline/feed_stream.h): the loaded path's bytes on the
// committed feeds, every method, the input delivered in small pieces; memory bounded by
// the aircraft in view on a long synthetic feed; the loaded readers' corner cases and
// errors.
#include "core/pipeline/feed_stream.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <streambuf>
#include <string>
#include <vector>

#include "core/util/errors.h"
#include "core/pipeline/filter_job.h"
#include "core/io/json.h"
#include "core/io/load_tracks.h"
#include "core/io/modes/encoder.h"
#include "tests/support/filter_outputs.h"
#include "tests/support/modes_feed.h"
#include "tests/support/sbs_feed.h"

namespace adsbtrack {
namespace {

// Hands out `text` at most `piece` bytes per refill, as a pipe delivers it.
class PieceStreambuf : public std::streambuf {
 public:
  PieceStreambuf(const std::string& text, size_t piece) : text_(text), piece_(piece) {}

 protected:
  int_type underflow() override {
    if (offset_ >= text_.size()) return traits_type::eof();
    char* begin = const_cast<char*>(text_.data()) + offset_;
    const size_t n = std::min(piece_, text_.size() - offset_);
    offset_ += n;
    setg(begin, begin, begin + n);
    return traits_type::to_int_type(*begin);
  }

 private:
  const std::string& text_;
  const size_t piece_;
  size_t offset_ = 0;
};

using Output = testing::FilterOutput;
using testing::ReadText;
using testing::Request;

Output Loaded(const std::string& text, const std::string& format, const FilterRequest& request,
              const LoadOptions& load) {
  const LoadedTracks inputs = LoadTracksFromText(text, "feed", format, load);
  std::ostringstream csv;
  const FilterResult result = FilterTracks(inputs, request, csv);
  return {csv.str(), FilterMetricsJson(inputs, result, request).Dump()};
}

Output Streamed(const std::string& text, FeedFormat format, const FilterRequest& request,
                const LoadOptions& load, FeedStreamStats* stats = nullptr) {
  PieceStreambuf pieces(text, 61);
  std::istream in(&pieces);
  std::ostringstream csv;
  const FilterSummary summary = FilterFeedStream(in, "feed", format, load, request, csv, stats);
  // `filter`'s writer of the metrics: the loaded path's FilterMetricsJson bytes.
  std::ostringstream metrics;
  WriteFilterMetricsJson(metrics, summary, request);
  return {csv.str(), metrics.str()};
}

struct Feed {
  std::string path;
  std::string format;
  FeedFormat resolved;
};

std::vector<Feed> CommittedFeeds() {
  const std::string source = ADSBTRACK_SOURCE_DIR;
  return {{source + "/data/samples/opensky-belevingsvlucht-head.csv", "opensky",
           FeedFormat::kOpenSky},
          {source + "/tests/core/io/data/opensky_malformed.csv", "opensky", FeedFormat::kOpenSky},
          {source + "/tests/core/io/data/sbs_sample.txt", "sbs", FeedFormat::kSbs},
          {source + "/tests/core/io/data/sbs_malformed.txt", "sbs", FeedFormat::kSbs}};
}

TEST(FeedStream, GivesTheLoadedPathsBytesOnTheCommittedFeedsForEveryMethod) {
  struct Case {
    const char* method;
    bool params;
    bool smooth;
  };
  const Case cases[] = {{"imm", false, false},      {"imm", true, false},
                        {"raw", false, false},      {"adaptive", false, false},
                        {"adaptive", true, false},  {"kf6d", false, false},
                        {"kf6d-smoother", false, false}, {"imm", false, true},
                        {"adaptive", false, true}};
  for (const Feed& feed : CommittedFeeds()) {
    const std::string text = ReadText(feed.path);
    ASSERT_FALSE(text.empty()) << feed.path;
    for (const bool per_track : {false, true}) {
      LoadOptions load;
      load.grid_per_track = per_track;
      for (const Case& c : cases) {
        SCOPED_TRACE(feed.path + " " + c.method + (c.params ? " params" : "") +
                     (c.smooth ? " smooth" : "") + (per_track ? " origin=track" : ""));
        const FilterRequest request = Request(c.method, c.params, c.smooth);
        const Output loaded = Loaded(text, feed.format, request, load);
        const Output streamed = Streamed(text, feed.resolved, request, load);
        EXPECT_EQ(streamed.csv, loaded.csv);
        EXPECT_EQ(streamed.metrics, loaded.metrics);
      }
    }
  }
}

// Two aircraft in AVR with 12 MHz timestamps: 0x4b1a2c flies east and says NACp 9 and NACv 2
// from its first second; 0x3c6444 flies north, says NACp 10 after 60 s (its category for the
// most of its messages) and never a NACv.
std::string TwoAircraftBroadcastingCategories() {
  std::string text;
  const auto add = [&](modes::Frame frame, double t_s) {
    frame.ticks_12mhz = 1'000'000'000ULL + static_cast<std::uint64_t>(t_s * 12e6);
    text += modes::AvrLineOf(frame) + "\n";
  };
  add(modes::EncodeOperationalStatus(0x4b1a2c, testing::Version2Status(9)), 0.0);
  modes::VelocityEncoding east_velocity;
  east_velocity.nac_v = 2;
  const double m_per_deg = 6378137.0 * M_PI / 180.0;
  for (int half = 0; half < 400; ++half) {
    const double t_s = 0.5 * half + 0.1;
    const int second = half / 2;
    if (half == 120) {
      add(modes::EncodeOperationalStatus(0x3c6444, testing::Version2Status(10)), t_s);
    }
    if (half % 2 == 0) {
      const double lon_deg = 8.0 + 200.0 * t_s / (m_per_deg * std::cos(47.0 * M_PI / 180.0));
      add(modes::EncodeAirbornePosition(0x4b1a2c, 47.0, lon_deg, 10000.0, second % 2 == 1), t_s);
      const double lat_deg = 46.5 + 150.0 * t_s / m_per_deg;
      add(modes::EncodeAirbornePosition(0x3c6444, lat_deg, 7.5, 9000.0, second % 2 == 0),
          t_s + 0.2);
    } else {
      add(modes::EncodeGroundVelocity(0x4b1a2c, 200.0, 0.0, 0.0, east_velocity), t_s);
      add(modes::EncodeGroundVelocity(0x3c6444, 0.0, 150.0, 0.0, modes::VelocityEncoding()),
          t_s + 0.2);
    }
  }
  return text;
}

// --noise=broadcast on loaded tracks (the Python module, crossval) is the feed stream's
// (the command line's): the same categories per track, the same bytes.
TEST(FeedStream, BroadcastNoiseGivesTheLoadedPathsBytes) {
  const std::string text = TwoAircraftBroadcastingCategories();
  for (const bool smooth : {false, true}) {
    SCOPED_TRACE(smooth ? "smooth" : "filter");
    FilterRequest request = Request("imm", false, smooth);
    request.noise_source = NoiseSource::kBroadcast;
    const Output loaded = Loaded(text, "avr", request, LoadOptions());
    const Output streamed = Streamed(text, FeedFormat::kAvr, request, LoadOptions());
    EXPECT_EQ(streamed.csv, loaded.csv);
    EXPECT_EQ(streamed.metrics, loaded.metrics);
    const Json metrics = Json::Parse(loaded.metrics, "metrics");
    const auto& tracks = metrics.Find("estimated_noise")->items();
    ASSERT_EQ(tracks.size(), 2u);
    std::vector<std::string> sources;
    for (const Json& track : tracks) {
      const auto& source = track.Find("r_sigma_source")->items();
      sources.push_back(source.at(0).string() + "/" + source.at(3).string());
    }
    std::sort(sources.begin(), sources.end());
    EXPECT_EQ(sources, (std::vector<std::string>{"NACp 10/estimate", "NACp 9/NACv 2"}));
    // The estimate alone gives other estimates.
    request.noise_source = NoiseSource::kEstimate;
    EXPECT_NE(Loaded(text, "avr", request, LoadOptions()).csv, loaded.csv);
  }
}

// tests/core/io/data/modes_two_aircraft.avr, the Python tests' raw Mode S file, is that feed
// (ADSBTRACK_WRITE_TEST_DATA=1 writes it again).
TEST(FeedStream, TheCommittedModesFileIsTheTwoAircraftFeed) {
  const std::string path =
      std::string(ADSBTRACK_SOURCE_DIR) + "/tests/core/io/data/modes_two_aircraft.avr";
  const char* write = std::getenv("ADSBTRACK_WRITE_TEST_DATA");
  if (write != nullptr && std::string(write) == "1") {
    std::ofstream(path, std::ios::binary) << TwoAircraftBroadcastingCategories();
  }
  EXPECT_EQ(ReadText(path), TwoAircraftBroadcastingCategories());
}

// The segmenter's rules where a stream could differ from the whole file: a feed out of
// order across aircraft (a late message after its aircraft left view), duplicates and
// earlier times, an aircraft back after a gap, a short segment, the SBS merge.
TEST(FeedStream, GivesTheLoadedPathsBytesOnAFeedOutOfOrderAcrossAircraft) {
  std::string text;
  for (int step = 0; step < 400; ++step) {
    for (int a = 0; a < 6; ++a) {
      if (a == 2 && step >= 100 && step < 200) continue;  // back after a 100 s gap
      if (a == 5 && step >= 200) continue;                // gone at 200 s ...
      text += testing::SbsAircraftSecond(a, step);
      if (a == 1 && step % 37 == 0) text += testing::SbsAircraftSecond(a, step);  // duplicate
      if (a == 4 && step % 53 == 0 && step > 0) text += testing::SbsAircraftSecond(a, step - 1);
    }
    // ... but its seconds 210-219 come at 300 s, long after it left view: they continue
    // its segment (10 s after its last message), as they do in the whole file.
    if (step == 300) {
      for (int late = 210; late < 220; ++late) text += testing::SbsAircraftSecond(5, late);
    }
  }
  text += testing::SbsAircraftSecond(9, 0, testing::kFeedStartS + 1000.0);  // one message
  for (const std::string method : {"imm", "adaptive", "kf6d"}) {
    SCOPED_TRACE(method);
    const FilterRequest request = Request(method, false);
    const Output loaded = Loaded(text, "sbs", request, LoadOptions());
    const Output streamed = Streamed(text, FeedFormat::kSbs, request, LoadOptions());
    EXPECT_EQ(streamed.csv, loaded.csv);
    EXPECT_EQ(streamed.metrics, loaded.metrics);
    EXPECT_NE(loaded.metrics.find("\"duplicates_dropped\": 11"), std::string::npos)
        << loaded.metrics;
  }
}

// A local clock at a DST change: four aircraft, 300 s, then the feed's clock one hour back
// for 300 s more. The feed clock's step back is counted once, feed-wide (clock_steps, as
// `track`'s status line counts it), each aircraft restarts on the new clock
// (clock_restarts) and no position of the second part is lost.
TEST(FeedStream, CountsTheFeedClocksStepBackOfAnHour) {
  const double start_s = testing::kFeedStartS;
  std::string text = testing::SbsFeed(4, 300, start_s);
  for (int step = 300; step < 600; ++step) {
    for (int a = 0; a < 4; ++a) text += testing::SbsAircraftSecond(a, step, start_s - 3600.0);
  }
  const FilterRequest request = Request("imm", true);
  const Output loaded = Loaded(text, "sbs", request, LoadOptions());
  const Output streamed = Streamed(text, FeedFormat::kSbs, request, LoadOptions());
  EXPECT_EQ(streamed.csv, loaded.csv);
  EXPECT_EQ(streamed.metrics, loaded.metrics);
  const Json metrics = Json::Parse(streamed.metrics, "metrics");
  const auto count = [](const Json& json, const std::string& key) {
    const Json* value = json.Find(key);
    return value != nullptr && value->is_number() ? value->number() : -1.0;
  };
  EXPECT_EQ(count(metrics, "clock_steps"), 1.0) << streamed.metrics;
  EXPECT_EQ(count(metrics, "clock_restarts"), 4.0);
  EXPECT_EQ(count(metrics, "messages"), 4.0 * 600);
  // A feed on one clock: none.
  const Output steady =
      Streamed(testing::SbsFeed(4, 600, start_s), FeedFormat::kSbs, request, LoadOptions());
  EXPECT_EQ(count(Json::Parse(steady.metrics, "metrics"), "clock_steps"), 0.0);
}

// A long feed: 600 aircraft, 30 in view at once, 10 minutes each. The segmenter holds
// only the buffers of the aircraft in view and the filter a few segments, however long
// the feed.
TEST(FeedStream, HoldsMessagesOfTheAircraftInViewOnly) {
  constexpr int kAircraft = 600;
  constexpr int kInView = 30;
  constexpr int kSeconds = 600;  // each aircraft's flight: a message every 4 s, 150 in all
  std::string text;
  // Aircraft a flies from second 20 a: kInView overlap at any time.
  const int span = (kAircraft - 1) * kSeconds / kInView + kSeconds;
  for (int t = 0; t < span; t += 4) {
    for (int a = std::max(0, (t - kSeconds) * kInView / kSeconds); a < kAircraft; ++a) {
      const int start = a * kSeconds / kInView;
      if (start > t) break;
      if (t - start < kSeconds) text += testing::SbsAircraftSecond(a, t);
    }
  }
  FeedStreamStats stats;
  const Output streamed =
      Streamed(text, FeedFormat::kSbs, Request("imm", false), LoadOptions(), &stats);
  EXPECT_EQ(stats.segments, size_t{kAircraft});
  // In view: the aircraft flying, those within gap_s (30 s) of their last message, and
  // those left since the last scan (FeedSegmenter scans every 512 messages, 68 s of this
  // feed): about 30 + 30 * 100 s / 600 s.
  EXPECT_LE(stats.segmenter.peak_aircraft_in_view, size_t{kInView + 8});
  // At most 150 messages each; the whole feed is 90,000.
  EXPECT_LE(stats.segmenter.peak_buffered_messages, size_t{(kInView + 8) * 150});
  EXPECT_LE(stats.peak_live_segments, kMaxLiveSegments);
  EXPECT_EQ(stats.peak_segment_messages, 150u);
  EXPECT_NE(streamed.metrics.find("\"messages\": 90000"), std::string::npos)
      << streamed.metrics.substr(0, 400);
  // The loaded path's bytes on the long feed too.
  const Output loaded = Loaded(text, "sbs", Request("imm", false), LoadOptions());
  EXPECT_EQ(streamed.csv, loaded.csv);
  EXPECT_EQ(streamed.metrics, loaded.metrics);
}

TEST(FeedStream, ReadErrorsAreTheLoadedReadersErrors) {
  LoadOptions strict;
  strict.csv.strict = true;
  const std::string text = ReadText(CommittedFeeds()[3].path);  // sbs_malformed.txt
  std::string loaded_error, streamed_error;
  try {
    Loaded(text, "sbs", Request("imm", false), strict);
  } catch (const InputError& e) {
    loaded_error = e.what();
  }
  std::ostringstream csv;
  try {
    std::istringstream in(text);
    FilterFeedStream(in, "feed", FeedFormat::kSbs, strict, Request("imm", false), csv);
  } catch (const InputError& e) {
    streamed_error = e.what();
  }
  EXPECT_NE(loaded_error, "");
  EXPECT_EQ(streamed_error, loaded_error);
  EXPECT_EQ(csv.str(), "");  // nothing written before the error
  std::istringstream empty("# nothing\n");
  EXPECT_THROW(FilterFeedStream(empty, "feed", FeedFormat::kSbs, LoadOptions(),
                                Request("imm", false), csv),
               InputError);
  EXPECT_EQ(csv.str(), "");
}

}  // namespace
}  // namespace adsbtrack
