// The streaming `filter` (core/pipeline/filter_stream.h): the loaded path's bytes on the test data,
// cut into many blocks; a bounded number of samples held on a long track; the noise
// estimate's window said in the metrics.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/util/errors.h"
#include "core/pipeline/filter_job.h"
#include "core/pipeline/filter_stream.h"
#include "core/io/flight_csv.h"
#include "core/io/load_tracks.h"
#include "core/rnn/model_file.h"
#include "core/rnn/network.h"
#include "tests/support/filter_outputs.h"

namespace adsbtrack {
namespace {

using Output = testing::FilterOutput;
using testing::ReadText;
using testing::Request;

Output Loaded(const std::string& text, const std::string& format, const FilterRequest& request) {
  const LoadedTracks inputs = LoadTracksFromText(text, "in.csv", format, LoadOptions());
  std::ostringstream csv;
  const FilterResult result = FilterTracks(inputs, request, csv);
  return {csv.str(), FilterMetricsJson(inputs, result, request).Dump()};
}

Output Streamed(const std::string& text, CsvTrackStream::Kind kind, const FilterRequest& request,
                const StreamOptions& options, StreamStats* stats = nullptr) {
  std::istringstream in(text);
  CsvTrackStream reader(in, "in.csv", kind, CsvReadOptions(), GridChoice());
  std::ostringstream csv;
  const FilterSummary summary = FilterTrackStream(&reader, request, csv, options, stats);
  return {csv.str(), FilterMetricsJson(summary, request).Dump()};
}

// Small blocks (about 20 flight rows) and queues: every block boundary case is crossed.
StreamOptions SmallBlocks() {
  StreamOptions options;
  options.block_bytes = 4096;
  options.queue_blocks = 2;
  return options;
}

TEST(FilterStream, GivesTheLoadedPathsBytesOnTheTestFlights) {
  const std::string source = ADSBTRACK_SOURCE_DIR;
  const std::vector<std::string> flights = {source + "/data/uav10/flight01.csv",
                                            source + "/data/uav10/flight10.csv",
                                            source + "/data/uav10-harsh/flight07.csv"};
  struct Case {
    const char* method;
    bool params;
    bool smooth;
  };
  const Case cases[] = {{"imm", false, false}, {"imm", true, false}, {"raw", false, false},
                        {"adaptive", false, false}, {"kf6d", false, false},
                        {"imm", false, true}};
  for (const std::string& flight : flights) {
    const std::string text = ReadText(flight);
    for (const Case& c : cases) {
      SCOPED_TRACE(flight + " " + c.method + (c.params ? " params" : "") +
                   (c.smooth ? " smooth" : ""));
      const FilterRequest request = Request(c.method, c.params, c.smooth);
      const Output loaded = Loaded(text, "flight", request);
      const Output streamed = Streamed(text, CsvTrackStream::Kind::kFlight, request, SmallBlocks());
      EXPECT_EQ(streamed.csv, loaded.csv);
      EXPECT_EQ(streamed.metrics, loaded.metrics);
    }
  }
}

TEST(FilterStream, GivesTheLoadedPathsBytesOnTheGoldenCartesianInput) {
  const std::string text =
      ReadText(std::string(ADSBTRACK_SOURCE_DIR) + "/tests/golden/filterpy-imm-cv-cj/input.csv");
  for (const bool params : {false, true}) {
    for (const isa::Isa isa : {isa::Isa::kAuto, isa::Isa::kPortable}) {
      FilterRequest request = Request("imm", params);
      request.isa = isa;
      const Output loaded = Loaded(text, "cartesian", request);
      const Output streamed =
          Streamed(text, CsvTrackStream::Kind::kCartesian, request, SmallBlocks());
      EXPECT_EQ(streamed.csv, loaded.csv);
      EXPECT_EQ(streamed.metrics, loaded.metrics);
    }
  }
}

// Both kinds of RNN model: centred on its own base, and centred on the track's estimate,
// which the streamed path takes from the head as the loaded path does from the track.
TEST(FilterStream, GivesTheLoadedPathsBytesForBothKindsOfRnnModel) {
  const std::string text =
      ReadText(std::string(ADSBTRACK_SOURCE_DIR) + "/data/uav10-harsh/flight07.csv");
  for (const char* sigma_base : {"model", "track"}) {
    SCOPED_TRACE(sigma_base);
    rnn::RnnModel model;
    rnn::NetworkShape shape;
    shape.hidden = 8;
    shape.fc = 4;
    model.weights = rnn::InitialiseWeights(shape, 11);
    model.normalisation.mean = Eigen::VectorXd::Zero(shape.input_dim);
    model.normalisation.std = Eigen::VectorXd::Constant(shape.input_dim, 3.0);
    model.sigma_mapping = rnn::SigmaMapping::WithFactor(NoiseParameters<double>().Flat(), 10.0);
    model.training.Set("sigma_base", Json(sigma_base));
    FilterRequest request = Request("rnn", false);
    request.model = &model;
    request.model_source = "m.json";
    const Output loaded = Loaded(text, "flight", request);
    const Output streamed = Streamed(text, CsvTrackStream::Kind::kFlight, request, SmallBlocks());
    EXPECT_EQ(streamed.csv, loaded.csv);
    EXPECT_EQ(streamed.metrics, loaded.metrics);
    EXPECT_EQ(loaded.metrics.find("estimated_noise") != std::string::npos,
              std::string(sigma_base) == "track");
  }
}

// A synthetic 1 Hz orbit with truth, in the Cartesian CSV (the performance table's input).
// Noise amplitude 3 m, or `later_amplitude_m` from row `later_from` on.
std::string OrbitCsv(int rows, int later_from = 0, double later_amplitude_m = 3.0) {
  std::string text = "t,x,y,z,vx,vy,vz,tx,ty,tz\n";
  char line[256];
  for (int k = 0; k < rows; ++k) {
    const double w = k / 300.0;
    const double amplitude_m = later_from > 0 && k >= later_from ? later_amplitude_m : 3.0;
    const double noise = amplitude_m * std::sin(12.9898 * k) * std::cos(78.233 * k);
    std::snprintf(line, sizeof(line), "%d,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f\n", k,
                  6000 * std::sin(w) + noise, 6000 * std::cos(w) - noise, 500 + noise / 2,
                  20 * std::cos(w) + noise / 20, -20 * std::sin(w) - noise / 20, noise / 40,
                  6000 * std::sin(w), 6000 * std::cos(w), 500.0);
    text += line;
  }
  return text;
}

TEST(FilterStream, HoldsABoundedNumberOfSamplesWhateverTheTrackLength) {
  constexpr int kRows = 200000;
  const std::string text = OrbitCsv(kRows);
  StreamOptions options;
  options.window = 1000;
  options.block_bytes = 8192;
  options.head_block_samples = 0;  // one text block a block: the bound below is in those
  options.queue_blocks = 2;
  // A row is at least 40 bytes, so a block holds at most block_bytes / 40 + 1 samples; the
  // head holds the window plus at most one block; 2 queues, the reader's, the filter's and
  // the writer's block are the rest.
  const size_t block_samples = options.block_bytes / 40 + 1;
  const size_t bound = options.window + (2 * options.queue_blocks + 5) * block_samples;
  for (const bool params : {true, false}) {
    SCOPED_TRACE(params ? "params" : "noise estimate");
    StreamStats stats;
    const FilterRequest request = Request("imm", params);
    const Output streamed =
        Streamed(text, CsvTrackStream::Kind::kCartesian, request, options, &stats);
    EXPECT_LE(stats.peak_live_samples, bound);
    EXPECT_GT(stats.blocks, size_t{kRows} / block_samples);
    EXPECT_NE(streamed.metrics.find("\"messages\": 200000"), std::string::npos);
    if (params) {  // nothing depends on the window: the loaded path's bytes
      const Output loaded = Loaded(text, "cartesian", request);
      EXPECT_EQ(streamed.csv, loaded.csv);
      EXPECT_EQ(streamed.metrics, loaded.metrics);
    }
  }
}

// An orbit at `interval_s` with a gap of `gap_s` before every `gap_every`-th row.
std::string SpacedOrbitCsv(int rows, double interval_s, int gap_every, double gap_s) {
  std::string text = "t,x,y,z,vx,vy,vz\n";
  char line[256];
  double t_s = 0.0;
  for (int k = 0; k < rows; ++k) {
    if (k > 0) t_s += k % gap_every == 0 ? gap_s : interval_s;
    const double w = t_s / 3000.0;
    const double noise = 3.0 * std::sin(12.9898 * k) * std::cos(78.233 * k);
    std::snprintf(line, sizeof(line), "%.1f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f\n", t_s,
                  6000 * std::sin(w) + noise, 6000 * std::cos(w) - noise, 500 + noise / 2,
                  2 * std::cos(w) + noise / 20, -2 * std::sin(w) - noise / 20, noise / 40);
    text += line;
  }
  return text;
}

// The head's text blocks merged into larger blocks (head_block_samples), and its blocks
// filtered while it is read (with --params), give the bytes of one text block a block: with
// a head shorter than the track (its estimate and gap from the same samples), with gaps
// above the floor that do not restart (10 s intervals: a 40 s gap) and that do (1 s: 30 s).
TEST(FilterStream, MergedHeadBlocksGiveTheBytesOfOneTextBlockEach) {
  struct Case {
    double interval_s, gap_s;
  };
  for (const Case c : {Case{10.0, 35.0}, Case{1.0, 45.0}, Case{1.0, 2.0}}) {
    const std::string text = SpacedOrbitCsv(5000, c.interval_s, 700, c.gap_s);
    for (const bool params : {true, false}) {
      for (const size_t window : {size_t{1200}, size_t{5000}}) {
        SCOPED_TRACE(std::to_string(c.interval_s) + " s, gap " + std::to_string(c.gap_s) +
                     (params ? " s, params, window " : " s, estimate, window ") +
                     std::to_string(window));
        const FilterRequest request = Request("imm", params);
        StreamOptions merged = SmallBlocks();  // ~100 rows of text a block
        merged.window = window;
        merged.head_block_samples = 450;
        StreamOptions single = merged;
        single.head_block_samples = 0;
        StreamStats merged_stats, single_stats;
        const Output a =
            Streamed(text, CsvTrackStream::Kind::kCartesian, request, merged, &merged_stats);
        const Output b =
            Streamed(text, CsvTrackStream::Kind::kCartesian, request, single, &single_stats);
        EXPECT_EQ(a.csv, b.csv);
        EXPECT_EQ(a.metrics, b.metrics);
        EXPECT_EQ(merged_stats.blocks, single_stats.blocks);  // text blocks read
        if (window == 5000) {
          const Output loaded = Loaded(text, "cartesian", request);
          EXPECT_EQ(a.csv, loaded.csv);
          EXPECT_EQ(a.metrics, loaded.metrics);
        }
      }
    }
  }
}

// A real track (../shared/real-dev dev07): the streamed path gives the loaded path's bytes, and
// with a window shorter than the track the estimate comes from the head and says so.
TEST(FilterStream, StreamsARealTrackAsTheLoadedPathDoes) {
  const std::string path =
      std::string(ADSBTRACK_SHARED_DIR) + "/real-dev/dev07_pymodes_df17_406b90.csv";
  if (!std::ifstream(path)) GTEST_SKIP() << "no ../shared/real-dev here";
  const std::string text = ReadText(path);
  for (const char* method : {"imm", "adaptive"}) {
    for (const bool smooth : {false, true}) {
      SCOPED_TRACE(std::string(method) + (smooth ? " smooth" : ""));
      const FilterRequest request = Request(method, false, smooth);
      const Output loaded = Loaded(text, "flight", request);
      const Output streamed = Streamed(text, CsvTrackStream::Kind::kFlight, request, SmallBlocks());
      EXPECT_EQ(streamed.csv, loaded.csv);
      EXPECT_EQ(streamed.metrics, loaded.metrics);
    }
  }
  StreamOptions options = SmallBlocks();
  options.window = 400;  // of 713 messages
  const Output head = Streamed(text, CsvTrackStream::Kind::kFlight, Request("imm", false), options);
  EXPECT_NE(head.metrics.find("\"noise_estimate_window\": 400"), std::string::npos);
}

TEST(FilterStream, LongTrackTakesTheNoiseEstimateOfItsFirstWindowAndSaysSo) {
  const std::string text = OrbitCsv(5000);
  StreamOptions options = SmallBlocks();
  options.window = 1200;
  const FilterRequest request = Request("imm", false);
  const Output streamed = Streamed(text, CsvTrackStream::Kind::kCartesian, request, options);
  EXPECT_NE(streamed.metrics.find("\"noise_estimate_window\": 1200"), std::string::npos)
      << streamed.metrics;
  // The estimate is that of the samples the window holds (1200 and the rest of the block
  // that reached it), not of the whole track.
  const Output loaded = Loaded(text, "cartesian", request);
  EXPECT_NE(streamed.metrics, loaded.metrics);
  // A track no longer than the window: no such key, the loaded bytes.
  options.window = 5000;
  const Output short_track = Streamed(text, CsvTrackStream::Kind::kCartesian, request, options);
  EXPECT_EQ(short_track.metrics.find("noise_estimate_window"), std::string::npos);
  EXPECT_EQ(short_track.csv, loaded.csv);
  EXPECT_EQ(short_track.metrics, loaded.metrics);
}

// --smooth holds the whole track, but its noise estimate is the same head's as the
// filter's: `filter` and `filter --smooth` of one long track use the same noise.
TEST(FilterStream, LongTrackSmoothedTakesTheFiltersNoiseEstimate) {
  const std::string text = OrbitCsv(5000, 2500, 9.0);  // noisier after the window
  StreamOptions options = SmallBlocks();
  options.window = 1200;
  auto summary = [&](bool smooth) {
    std::istringstream in(text);
    CsvTrackStream reader(in, "in.csv", CsvTrackStream::Kind::kCartesian, CsvReadOptions(),
                          GridChoice());
    std::ostringstream csv;
    return FilterTrackStream(&reader, Request("imm", false, smooth), csv, options);
  };
  const FilterSummary filtered = summary(false);
  const FilterSummary smoothed = summary(true);
  ASSERT_EQ(smoothed.estimates.size(), 1u);
  EXPECT_EQ(smoothed.noise_estimate_window, 1200u);
  EXPECT_EQ(smoothed.estimates[0].noise.Flat(), filtered.estimates[0].noise.Flat());
  // Not the whole track's estimate (the loaded path's).
  const LoadedTracks inputs = LoadTracksFromText(text, "in.csv", "cartesian", LoadOptions());
  std::ostringstream csv;
  const FilterResult whole = FilterTracks(inputs, Request("imm", false, true), csv);
  ASSERT_EQ(whole.estimates.size(), 1u);
  EXPECT_NE(whole.estimates[0].noise.Flat(), smoothed.estimates[0].noise.Flat());
}

// A 100 m/s orbit whose reported horizontal velocities all point backwards, 1 Hz.
std::string BackwardsOrbitCsv(int rows) {
  std::string text = "t,x,y,z,vx,vy,vz\n";
  char line[256];
  for (int k = 0; k < rows; ++k) {
    const double w = k / 300.0;
    const double noise = 3.0 * std::sin(12.9898 * k) * std::cos(78.233 * k);
    std::snprintf(line, sizeof(line), "%d,%.4f,%.4f,%.4f,%.4f,%.4f,0\n", k,
                  30000 * std::sin(w) + noise, 30000 * std::cos(w) - noise, 500 + noise / 2,
                  -100 * std::cos(w), 100 * std::sin(w));
    text += line;
  }
  return text;
}

// The velocity check (core/noise/velocity_consistency.h) on a streamed flight: every
// horizontal velocity of the backwards orbit is left out, on the streamed path as on the
// loaded one, and past the noise estimate's window by the head's verdict, filtered or smoothed.
TEST(FilterStream, VelocitiesThatContradictThePositionsAreLeftOutPastTheWindowToo) {
  const std::string text = BackwardsOrbitCsv(3000);
  const std::string all = "\"contradicted_horizontal_velocities\": 3000";
  const FilterRequest request = Request("imm", false);
  const Output loaded = Loaded(text, "cartesian", request);
  const Output streamed = Streamed(text, CsvTrackStream::Kind::kCartesian, request, SmallBlocks());
  EXPECT_EQ(streamed.csv, loaded.csv);
  EXPECT_EQ(streamed.metrics, loaded.metrics);
  EXPECT_NE(loaded.metrics.find(all), std::string::npos) << loaded.metrics;
  StreamOptions options = SmallBlocks();
  options.window = 1000;
  for (const bool smooth : {false, true}) {
    const Output windowed =
        Streamed(text, CsvTrackStream::Kind::kCartesian, Request("imm", false, smooth), options);
    EXPECT_NE(windowed.metrics.find("\"noise_estimate_window\": 1000"), std::string::npos);
    EXPECT_NE(windowed.metrics.find(all), std::string::npos) << smooth << windowed.metrics;
  }
}

TEST(FilterStream, ReadErrorsAreTheLoadedReadersErrors) {
  const std::string header = "t,x,y,z,vx,vy,vz\n";
  StreamOptions options = SmallBlocks();
  std::istringstream empty(header + "# nothing\n");
  CsvTrackStream reader(empty, "e.csv", CsvTrackStream::Kind::kCartesian, CsvReadOptions(),
                        GridChoice());
  std::ostringstream csv;
  EXPECT_THROW(FilterTrackStream(&reader, Request("imm", true), csv, options), InputError);
  EXPECT_EQ(csv.str(), "");
  std::istringstream missing("t,x,y\n1,2,3\n");
  EXPECT_THROW(CsvTrackStream(missing, "m.csv", CsvTrackStream::Kind::kCartesian,
                              CsvReadOptions(), GridChoice()),
               InputError);
}

}  // namespace
}  // namespace adsbtrack
