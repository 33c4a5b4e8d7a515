#include "tests/fuzz/fuzz_targets.h"

#include <glog/logging.h>
#include <stdlib.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string_view>

#include "bench/gate/regression_gate.h"
#include "core/util/errors.h"
#include "core/pipeline/feed_stream.h"
#include "core/pipeline/filter_job.h"
#include "core/track/flight.h"
#include "core/io/dataset_manifest.h"
#include "core/io/flight_csv.h"
#include "core/io/json.h"
#include "core/io/load_tracks.h"
#include "core/io/opensky_reader.h"
#include "core/io/params_json.h"
#include "core/io/sbs_reader.h"
#include "core/live/feed_input.h"
#include "core/live/feed_recorder.h"
#include "core/live/line_splitter.h"
#include "core/live/live_tracker.h"
#include "core/estimation/noise_parameters.h"
#include "core/rnn/model_file.h"
#include "core/track/run_imm.h"
#include "plots/estimate_figures.h"
#include "plots/ticks.h"
#include "tests/fuzz/modes_fuzz.h"

namespace adsbtrack::fuzz {
namespace {

// The flight file a fuzzed manifest may name (written by FuzzDatasetManifest).
constexpr const char* kManifestFlightFile = "flight.csv";
constexpr const char* kManifestFlightCsv =
    "t_s,lon_deg,lat_deg,alt_m,speed_mps,heading_deg,pitch_deg,true_lon_deg,true_lat_deg,"
    "true_alt_m\n"
    "0,121.3361,31.1979,100,20,45,0,121.3361,31.1979,100\n"
    "1,121.3363,31.1981,101,20,45,1,121.3363,31.1981,101\n"
    "2,121.3365,31.1983,102,20,45,1,121.3365,31.1983,102\n";

std::string Bytes(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

void WriteFile(const std::string& path, std::string_view contents) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
  if (!out) throw std::runtime_error("fuzz: cannot write " + path);
}

// Writes the input to `name` in the scratch directory and returns its path.
std::string ScratchFile(const std::string& name, const std::uint8_t* data, std::size_t size) {
  const std::string path = ScratchDirectory() + "/" + name;
  WriteFile(path, std::string_view(reinterpret_cast<const char*>(data), size));
  return path;
}

[[noreturn]] void Violation(const std::string& what) { throw FuzzInvariantError(what); }

void Finite(double value, const std::string& what) {
  if (!std::isfinite(value)) Violation(what + " is not finite");
}
// NaN documents "absent"; an infinity is never valid.
void FiniteOrAbsent(double value, const std::string& what) {
  if (std::isinf(value)) Violation(what + " is infinite");
}
template <typename Derived>
void AllFinite(const Eigen::MatrixBase<Derived>& values, const std::string& what) {
  if (!values.allFinite()) Violation(what + " has a non-finite entry");
}

void CheckFlight(const Flight& flight) {
  double previous_t_s = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < flight.messages.size(); ++i) {
    const AdsbMessage& m = flight.messages[i];
    const std::string at = "message " + std::to_string(i) + " (line " +
                           std::to_string(m.source_line) + ") ";
    Finite(m.t_s, at + "t_s");
    Finite(m.lon_deg, at + "lon_deg");
    Finite(m.lat_deg, at + "lat_deg");
    Finite(m.alt_m, at + "alt_m");
    // The paper form carries every velocity component; a feed's message may lack its
    // horizontal velocity (speed and heading NaN together) or its vertical rate (NaN: kept for
    // its position, core/io/feed_report.h velocity_unavailable).
    if (flight.velocity_form == VelocityForm::kSpeedHeadingPitch) {
      Finite(m.speed_mps, at + "speed_mps");
      Finite(m.heading_deg, at + "heading_deg");
      Finite(m.pitch_deg, at + "pitch_deg");
    } else {
      FiniteOrAbsent(m.speed_mps, at + "speed_mps");
      FiniteOrAbsent(m.heading_deg, at + "heading_deg");
      if (std::isnan(m.speed_mps) != std::isnan(m.heading_deg)) {
        Violation(at + "speed_mps and heading_deg not absent together");
      }
    }
    FiniteOrAbsent(m.speed_mps, at + "speed_mps");
    FiniteOrAbsent(m.pitch_deg, at + "pitch_deg");
    FiniteOrAbsent(m.vrate_mps, at + "vrate_mps");
    for (const double value : {m.true_lon_deg, m.true_lat_deg, m.true_alt_m, m.true_speed_mps,
                               m.true_heading_deg, m.true_pitch_deg, m.noise_sigma_h_m,
                               m.noise_sigma_v_m, m.noise_sigma_vel_mps}) {
      FiniteOrAbsent(value, at + "truth or noise sigma");
    }
    if (m.has_truth) {
      Finite(m.true_lon_deg, at + "true_lon_deg");
      Finite(m.true_lat_deg, at + "true_lat_deg");
      Finite(m.true_alt_m, at + "true_alt_m");
    }
    if (m.has_noise_sigma) {
      Finite(m.noise_sigma_h_m, at + "noise_sigma_h_m");
      Finite(m.noise_sigma_v_m, at + "noise_sigma_v_m");
      Finite(m.noise_sigma_vel_mps, at + "noise_sigma_vel_mps");
    }
    if (std::fabs(m.lat_deg) > 90.0 || std::fabs(m.lon_deg) > 180.0) {
      Violation(at + "position outside WGS84 ranges");
    }
    if (!std::isnan(m.speed_mps) &&
        !(m.speed_mps >= 0.0 && m.speed_mps <= AdsbLimits::kMaxSpeedMps)) {
      Violation(at + "speed outside [0, 600] m/s");
    }
    if (!(m.alt_m >= AdsbLimits::kMinAltM && m.alt_m <= AdsbLimits::kMaxAltM)) {
      Violation(at + "altitude outside the limits");
    }
    if (!(m.t_s > previous_t_s)) Violation(at + "t_s not strictly increasing");
    previous_t_s = m.t_s;
  }
}

void CheckFeedFlights(const std::vector<Flight>& flights, const FeedReadOptions& options) {
  if (flights.empty()) Violation("a feed reader returned no flight without an InputError");
  for (const Flight& flight : flights) {
    if (flight.icao24.empty()) Violation("a feed flight without icao24");
    if (flight.velocity_form != VelocityForm::kGroundSpeedTrackVrate) {
      Violation("a feed flight not in the ADS-B velocity form");
    }
    if (static_cast<int>(flight.messages.size()) < options.min_segment_messages) {
      Violation("a feed flight shorter than min_segment_messages");
    }
    CheckFlight(flight);
  }
}

void CheckTrack(const CartesianTrack& track) {
  double previous_t_s = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < track.samples.size(); ++i) {
    const CartesianSample& s = track.samples[i];
    const std::string at = "sample " + std::to_string(i) + " (line " +
                           std::to_string(s.source_line) + ") ";
    Finite(s.t_s, at + "t_s");
    AllFinite(s.obs.head<3>(), at + "obs position");
    for (int j = 3; j < 6; ++j) FiniteOrAbsent(s.obs(j), at + "obs velocity");  // NaN: unobserved
    if (std::isnan(s.obs(3)) != std::isnan(s.obs(4))) {
      Violation(at + "obs vx and vy not absent together");
    }
    AllFinite(s.truth, at + "truth");
    FiniteOrAbsent(s.noise_sigma_h_m, at + "noise_sigma_h_m");
    FiniteOrAbsent(s.noise_sigma_v_m, at + "noise_sigma_v_m");
    FiniteOrAbsent(s.noise_sigma_vel_mps, at + "noise_sigma_vel_mps");
    if (!(s.t_s > previous_t_s)) Violation(at + "t_s not strictly increasing");
    previous_t_s = s.t_s;
  }
}

void CheckParameters(const ImmParameters& p) {
  AllFinite(p.noise.Flat(), "theta");
  if (!(p.noise.Flat().array() > 0.0).all()) Violation("a sigma <= 0");
  AllFinite(p.settings.trans, "trans");
  AllFinite(p.settings.mu0, "mu0");
  AllFinite(p.settings.p0_acc_mps2, "p0_acc");
  AllFinite(p.settings.p0_jerk_mps3, "p0_jerk");
  for (int i = 0; i < 2; ++i) {
    if (std::fabs(p.settings.trans.row(i).sum() - 1.0) > 1e-9) Violation("trans row sum != 1");
  }
}

// Runs the constant-parameter IMM over every track; every estimate must be finite.
void CheckImmRuns(const std::vector<CartesianTrack>& tracks) {
  const ImmParameters parameters;
  RunOptions options;
  for (const CartesianTrack& track : tracks) {
    ConstantNoise noise(parameters.noise);
    const FilterRun run = RunImm(track, parameters.settings, options, &noise);
    if (run.rows.size() != track.samples.size()) Violation("IMM: one row per sample broken");
    for (std::size_t k = 0; k < run.rows.size(); ++k) {
      const EstimateRow& row = run.rows[k];
      const std::string at = "IMM row " + std::to_string(k) + " (line " +
                             std::to_string(track.samples[k].source_line) + ") ";
      AllFinite(row.state, at + "state");
      AllFinite(row.variance, at + "variance");
      AllFinite(row.mu, at + "mu");
      if (!(row.variance.array() >= 0.0).all()) Violation(at + "negative variance");
    }
  }
}

// Calls `body`, treating the documented error types as the expected outcome of bad input.
template <typename Body>
void ExpectingInputErrors(Body body) {
  try {
    body();
  } catch (const InputError&) {
  } catch (const UsageError&) {
  }
}

}  // namespace

void QuietLogging() { FLAGS_minloglevel = google::GLOG_ERROR; }

const std::string& ScratchDirectory() {
  struct Scratch {
    std::string path;
    Scratch() {
      const char* tmp = std::getenv("TMPDIR");
      std::string pattern = std::string(tmp != nullptr && *tmp != '\0' ? tmp : "/tmp") +
                            "/adsbtrack-fuzz-XXXXXX";
      if (mkdtemp(pattern.data()) == nullptr) {
        throw std::runtime_error("fuzz: mkdtemp failed for " + pattern);
      }
      path = pattern;
    }
    ~Scratch() {
      std::error_code ignored;
      std::filesystem::remove_all(path, ignored);
    }
  };
  static const Scratch scratch;
  return scratch.path;
}

void FuzzFlightCsv(const std::uint8_t* data, std::size_t size) {
  const std::string path = ScratchFile("flight_input.csv", data, size);
  for (const bool strict : {false, true}) {
    ExpectingInputErrors([&] {
      CsvReadOptions options;
      options.strict = strict;
      ReadReport report;
      const Flight flight = ReadFlightCsv(path, options, &report);
      if (flight.messages.empty()) Violation("ReadFlightCsv returned an empty flight");
      if (report.rows_used != static_cast<int>(flight.messages.size())) {
        Violation("ReadReport::rows_used differs from the messages returned");
      }
      CheckFlight(flight);
    });
  }
}

void FuzzCartesianCsv(const std::uint8_t* data, std::size_t size) {
  const std::string path = ScratchFile("cartesian_input.csv", data, size);
  for (const bool strict : {false, true}) {
    ExpectingInputErrors([&] {
      CsvReadOptions options;
      options.strict = strict;
      ReadReport report;
      const CartesianTrack track = ReadCartesianCsv(path, options, &report);
      if (track.samples.empty()) Violation("ReadCartesianCsv returned an empty track");
      CheckTrack(track);
    });
  }
}

void FuzzOpenSky(const std::uint8_t* data, std::size_t size) {
  const std::string text = Bytes(data, size);
  for (const AltitudeSource altitude :
       {AltitudeSource::kGeometricElseBarometric, AltitudeSource::kGeometric,
        AltitudeSource::kBarometric}) {
    ExpectingInputErrors([&] {
      std::istringstream in(text);
      OpenSkyReadOptions options;
      options.altitude = altitude;
      FeedReport report;
      CheckFeedFlights(ReadOpenSky(in, "fuzz.csv", options, &report), options.feed);
    });
  }
}

void FuzzSbs(const std::uint8_t* data, std::size_t size) {
  ExpectingInputErrors([&] {
    std::istringstream in(Bytes(data, size));
    SbsReadOptions options;
    FeedReport report;
    CheckFeedFlights(ReadSbs(in, "fuzz.txt", options, &report), options.feed);
  });
}

void FuzzParamsJson(const std::uint8_t* data, std::size_t size) {
  ExpectingInputErrors([&] {
    const ImmParameters parameters =
        ParseImmParameters(Json::Parse(Bytes(data, size), "params.json"), "params.json");
    CheckParameters(parameters);
    // What the writer makes of it must read back to the same values.
    const ImmParameters again = ParseImmParameters(
        Json::Parse(ImmParametersToJson(parameters).Dump(), "rewritten.json"), "rewritten.json");
    if (again.noise.Flat() != parameters.noise.Flat() ||
        again.settings.trans != parameters.settings.trans ||
        again.settings.mu0 != parameters.settings.mu0 ||
        again.settings.p0_acc_mps2 != parameters.settings.p0_acc_mps2 ||
        again.settings.p0_jerk_mps3 != parameters.settings.p0_jerk_mps3) {
      Violation("parameters JSON does not round-trip");
    }
  });
}

void FuzzDatasetManifest(const std::uint8_t* data, std::size_t size) {
  const std::string flight_path = ScratchDirectory() + "/" + kManifestFlightFile;
  if (!std::filesystem::exists(flight_path)) WriteFile(flight_path, kManifestFlightCsv);
  const std::string path = ScratchFile("dataset.json", data, size);
  ExpectingInputErrors([&] {
    const DatasetManifest manifest = ReadDatasetManifest(path);
    if (manifest.flights.empty()) Violation("a manifest without flights");
    if (manifest.ground_station) {
      Finite(manifest.ground_station->lat_deg, "ground_station.lat_deg");
      Finite(manifest.ground_station->lon_deg, "ground_station.lon_deg");
      Finite(manifest.ground_station->alt_m, "ground_station.alt_m");
    }
    if (manifest.central_meridian_deg) {
      Finite(*manifest.central_meridian_deg, "projection.central_meridian_deg");
    }
    for (const DatasetFlight& flight : manifest.flights) {
      if (flight.split != "train" && flight.split != "val" && flight.split != "test") {
        Violation("a flight with split " + flight.split);
      }
      // Only the scratch flight is loaded: a fuzzed name may point at /dev/zero.
      if (flight.file != kManifestFlightFile) continue;
      const CartesianTrack track = LoadDatasetTrack(manifest, flight);
      CheckTrack(track);
      CheckImmRuns({track});
    }
  });
}

void FuzzModelFile(const std::uint8_t* data, std::size_t size) {
  ExpectingInputErrors([&] {
    const rnn::RnnModel model =
        rnn::ModelFromJson(Json::Parse(Bytes(data, size), "model.json"), "model.json");
    AllFinite(rnn::PackParameters(model.weights), "weights");
    AllFinite(model.normalisation.mean, "normalisation.mean");
    AllFinite(model.normalisation.std, "normalisation.std");
    AllFinite(model.sigma_mapping.base_sigma, "sigma_mapping.base_sigma");
    AllFinite(model.sigma_mapping.log_range, "sigma_mapping.log_range");
    // A model that loads must save (ModelToJson throws std::invalid_argument when the
    // invariants the loader promises do not hold) and load back to the same weights.
    const rnn::RnnModel again =
        rnn::ModelFromJson(Json::Parse(rnn::ModelToJson(model).Dump(), "again.json"),
                           "again.json");
    if (rnn::PackParameters(again.weights) != rnn::PackParameters(model.weights)) {
      Violation("model file does not round-trip");
    }
  });
}

void FuzzLoadTracks(const std::uint8_t* data, std::size_t size) {
  const std::string path = ScratchFile("load_input.txt", data, size);
  ExpectingInputErrors([&] {
    const LoadedTracks loaded = LoadTracks(path, "auto", LoadOptions());
    if (loaded.grids.size() != loaded.tracks.size()) Violation("grids not parallel to tracks");
    for (const CartesianTrack& track : loaded.tracks) CheckTrack(track);
    CheckImmRuns(loaded.tracks);
  });
}

void FuzzFeedStream(const std::uint8_t* data, std::size_t size) {
  // Byte 0 picks the feed format (even: SBS-1, odd: OpenSky); the rest is the feed. The
  // streamed `filter` and the loaded one must agree: both refuse it as bad input, or both
  // write the same estimate CSV and metrics bytes.
  if (size == 0) return;
  const bool sbs = data[0] % 2 == 0;
  const std::string text = Bytes(data + 1, size - 1);
  FilterRequest request;
  request.method = "imm";
  std::string loaded_csv, loaded_metrics;
  bool loaded_ok = false;
  ExpectingInputErrors([&] {
    const LoadedTracks inputs =
        LoadTracksFromText(text, "feed", sbs ? "sbs" : "opensky", LoadOptions());
    std::ostringstream csv;
    const FilterResult result = FilterTracks(inputs, request, csv);
    loaded_metrics = FilterMetricsJson(inputs, result, request).Dump();
    loaded_csv = csv.str();
    loaded_ok = true;
  });
  std::string streamed_csv, streamed_metrics;
  bool streamed_ok = false;
  ExpectingInputErrors([&] {
    std::istringstream in(text);
    std::ostringstream csv;
    const FilterSummary summary =
        FilterFeedStream(in, "feed", sbs ? FeedFormat::kSbs : FeedFormat::kOpenSky,
                         LoadOptions(), request, csv);
    std::ostringstream metrics;
    WriteFilterMetricsJson(metrics, summary, request);
    streamed_csv = csv.str();
    streamed_metrics = metrics.str();
    streamed_ok = true;
  });
  if (loaded_ok != streamed_ok) {
    Violation(std::string("the streamed feed filter ") + (streamed_ok ? "accepts" : "refuses") +
              " a feed the loaded one " + (loaded_ok ? "accepts" : "refuses"));
  }
  if (loaded_ok && (loaded_csv != streamed_csv || loaded_metrics != streamed_metrics)) {
    Violation("the streamed feed filter's bytes differ from the loaded one's");
  }
}

void FuzzEstimateFigures(const std::uint8_t* data, std::size_t size) {
  // `plot --estimates` on any bytes as the estimate CSV: it draws every figure of at most
  // two aircraft (rendered in memory, never written) or refuses the file as bad input.
  const std::string path = ScratchFile("estimates.csv", data, size);
  ExpectingInputErrors([&] {
    plots::EstimateFigureRequest request;
    request.estimates_path = path;
    request.max_tracks = 2;
    for (const auto& [name, bytes] : plots::RenderEstimateFigures(request).files) {
      const bool png = name.size() > 4 && name.compare(name.size() - 4, 4, ".png") == 0;
      if (png && (bytes.size() < 8 || bytes.compare(1, 3, "PNG") != 0)) {
        Violation(name + " is not a PNG");
      }
    }
  });
}

void FuzzResultsJson(const std::uint8_t* data, std::size_t size) {
  ExpectingInputErrors([&] {
    // The gate reads the document as results, as baseline and as repeat: after validation
    // none of its comparisons may crash, and a document equals itself.
    const Json document = Json::Parse(Bytes(data, size), "results.json");
    ValidateResultsSummary(document, "results.json");
    const std::vector<std::string> regressions = CompareWithBaseline(document, document, 0.0);
    if (!regressions.empty()) Violation("a results document regresses against itself");
    if (!DifferencesIgnoringTimes(document, document).empty()) {
      Violation("a results document differs from itself");
    }
  });
}

void FuzzAxisTicks(const std::uint8_t* data, std::size_t size) {
  // Two doubles (the data range) and a tick count from the bytes, as the figures get them
  // from any estimate or results file: every range must give a bounded tick list inside
  // the clamped range, without hanging.
  double values[2] = {0.0, 0.0};
  std::memcpy(values, data, std::min(size, sizeof(values)));
  int target = 5;
  if (size > sizeof(values)) target = static_cast<int>(data[sizeof(values)] % 40);
  const auto [lo, hi] = plots::SafeRange(values[0], values[1]);
  if (!std::isfinite(lo) || !std::isfinite(hi) || !(lo < hi) || !std::isfinite(hi - lo)) {
    Violation("SafeRange returned an unusable range");
  }
  const plots::Ticks linear = plots::LinearTicks(values[0], values[1], target);
  if (linear.major.size() < 2 || linear.major.size() > plots::kMaxTicks + 1) {
    Violation("LinearTicks: " + std::to_string(linear.major.size()) + " ticks");
  }
  for (double tick : linear.major) {
    if (!(tick >= lo && tick <= hi)) Violation("LinearTicks: a tick outside the range");
  }
  const plots::Ticks log = plots::LogTicks(values[0], values[1], target);
  if (log.major.size() + log.minor.size() > 10000) Violation("LogTicks: too many ticks");
}

namespace {

// Records what a LineSplitter hands out, in order.
struct LineEvents {
  void Line(std::string_view text) {
    events.push_back("line " + std::string(text));
    lines.emplace_back(text);
  }
  void RejectLongLine() { events.emplace_back("long"); }
  void RejectPartialLine() { events.emplace_back("partial"); }
  std::vector<std::string> events;
  std::vector<std::string> lines;
};

}  // namespace

void FuzzLineSplitter(const std::uint8_t* data, std::size_t size) {
  // Byte 0: the line limit (255: the live tracker's kMaxLineBytes, else 1-64 bytes, so that
  // short inputs reach the long-line paths); byte 1: the seed of the chunk lengths; the
  // rest: the stream.
  if (size < 2) return;
  const std::size_t max_line_bytes =
      data[0] == 255 ? kMaxLineBytes : 1 + static_cast<std::size_t>(data[0] % 64);
  std::uint32_t state = data[1];
  const char* bytes = reinterpret_cast<const char*>(data + 2);
  const std::size_t n = size - 2;
  // The whole stream in one chunk: the reference.
  LineEvents whole;
  LineSplitter<LineEvents> one(&whole, max_line_bytes);
  one.Bytes(bytes, n);
  one.Cut();
  // The same bytes in chunks of 0-96 bytes.
  LineEvents chunked;
  LineSplitter<LineEvents> many(&chunked, max_line_bytes);
  for (std::size_t at = 0; at < n;) {
    state = state * 1103515245u + 12345u;
    const std::size_t length = std::min<std::size_t>((state >> 16) % 97, n - at);
    many.Bytes(bytes + at, length);
    if (many.carried_bytes() > max_line_bytes) Violation("LineSplitter carries over the limit");
    at += length;
  }
  many.Cut();
  if (chunked.events != whole.events) {
    Violation("LineSplitter: chunks cut elsewhere gave other lines (" +
              std::to_string(chunked.events.size()) + " against " +
              std::to_string(whole.events.size()) + " events)");
  }
  for (const std::string& line : whole.lines) {
    if (line.size() > max_line_bytes) Violation("LineSplitter: a line over the limit");
    if (line.find('\n') != std::string::npos) Violation("LineSplitter: a newline in a line");
  }
}

namespace {

struct LiveRun {
  bool refused = false;  // InputError: the format could not be detected
  std::string out;
  std::string counts;
};

// Calls deliver(chunk, length) over `bytes` in order: one chunk for seed 0, else chunks of
// 0-96 bytes drawn from `seed` (a linear congruential generator, so a run repeats).
template <class Deliver>
void InChunks(const char* bytes, std::size_t n, std::uint32_t seed, Deliver deliver) {
  std::uint32_t state = seed;
  for (std::size_t at = 0; at < n;) {
    std::size_t length = n - at;
    if (seed != 0) {
      state = state * 1103515245u + 12345u;
      length = std::min<std::size_t>((state >> 16) % 97, n - at);
    }
    deliver(bytes + at, length);
    at += length;
  }
}

// `bytes` through LiveFeedInput into a tracker (every read arriving at one time, so that
// frames without a counter time alike), in chunks drawn from `seed` (0: one chunk).
LiveRun RunLiveFeed(LiveFormat format, const char* bytes, std::size_t n, std::uint32_t seed) {
  LiveRun run;
  LiveTracker tracker(LiveTrackOptions(), "fuzz", &run.out);
  LiveFeedInput input(format, &tracker, "fuzz");
  constexpr double kArrivalS = 1.7e9;
  try {
    InChunks(bytes, n, seed, [&](const char* chunk, std::size_t length) {
      input.Bytes(chunk, length, kArrivalS);
    });
    input.Cut(kArrivalS);
  } catch (const InputError&) {
    run.refused = true;
    return run;
  }
  tracker.Finish();
  const LiveCounts counts = tracker.counts();
  if (!counts.Balanced()) Violation("live feed: the counts do not add up: " + counts.Summary());
  run.counts = counts.Summary();
  if (format != LiveFormat::kAuto && input.format() != format) {
    Violation("live feed: the set format changed");
  }
  std::int64_t lines = 0;
  for (const char c : run.out) lines += c == '\n';
  if (lines != counts.estimates_out) Violation("live feed: estimates out != lines written");
  if (run.out.find("nan") != std::string::npos || run.out.find("inf") != std::string::npos) {
    Violation("live feed: a non-finite number written as text");
  }
  return run;
}

// Byte 0: the chunk seed; the rest: the stream. One chunk is the reference; any other cut
// must give the same estimates, counts and refusal.
void FuzzLiveFeed(LiveFormat format, const std::uint8_t* data, std::size_t size) {
  if (size < 1) return;
  const std::uint32_t seed = 1u + data[0];
  const char* bytes = reinterpret_cast<const char*>(data + 1);
  const LiveRun whole = RunLiveFeed(format, bytes, size - 1, 0);
  const LiveRun chunked = RunLiveFeed(format, bytes, size - 1, seed);
  if (whole.refused != chunked.refused) Violation("live feed: refusal depends on the cut");
  if (whole.out != chunked.out) Violation("live feed: estimates depend on the cut");
  if (whole.counts != chunked.counts) {
    Violation("live feed: counts depend on the cut: " + whole.counts + " against " +
              chunked.counts);
  }
  if (whole.refused && format != LiveFormat::kAuto) Violation("live feed: a set format refused");
}

struct RecordRun {
  bool refused = false;  // InputError: the format could not be detected
  std::string recording;
  FeedFormat format = FeedFormat::kAuto;
};

// `bytes` through a FeedRecorder of a detected feed (every read arriving at one time), in
// chunks drawn from `seed` (0: one chunk).
RecordRun RunRecorder(const char* bytes, std::size_t n, std::uint32_t seed) {
  constexpr double kArrivalS = 1.7e9;
  RecordRun run;
  RecordingFile file;
  FeedRecorder recorder(LiveFormat::kAuto, "fuzz", &file);
  try {
    InChunks(bytes, n, seed, [&](const char* chunk, std::size_t length) {
      recorder.Bytes(chunk, length, kArrivalS);
    });
    recorder.Finish(kArrivalS);
  } catch (const InputError&) {
    run.refused = true;
    return run;
  }
  run.format = recorder.file_format();
  std::stringstream text;
  text << file.Read().rdbuf();
  run.recording = text.str();
  return run;
}

}  // namespace

void FuzzFeedRecorder(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return;
  const std::uint32_t seed = 1u + data[0];
  const char* bytes = reinterpret_cast<const char*>(data + 1);
  const RecordRun whole = RunRecorder(bytes, size - 1, 0);
  const RecordRun chunked = RunRecorder(bytes, size - 1, seed);
  if (whole.refused != chunked.refused) Violation("recorder: refusal depends on the cut");
  if (whole.format != chunked.format) Violation("recorder: the format depends on the cut");
  if (whole.recording != chunked.recording) Violation("recorder: the recording depends on the cut");
  if (whole.refused || whole.format == FeedFormat::kAuto) return;
  if (whole.format == FeedFormat::kModesCsv &&
      (whole.recording.find("nan") != std::string::npos ||
       whole.recording.find("inf") != std::string::npos)) {
    Violation("recorder: a non-finite time written as text");
  }
  try {
    LoadTracksFromText(whole.recording, "recording", FeedFormatName(whole.format),
                       LoadOptions());
  } catch (const InputError&) {
    // Nothing usable in the recording: `filter` says so, as for a file.
  }
}

void FuzzLiveAvr(const std::uint8_t* data, std::size_t size) {
  FuzzLiveFeed(LiveFormat::kAvr, data, size);
}
void FuzzLiveBeast(const std::uint8_t* data, std::size_t size) {
  FuzzLiveFeed(LiveFormat::kBeast, data, size);
}
void FuzzLiveAuto(const std::uint8_t* data, std::size_t size) {
  FuzzLiveFeed(LiveFormat::kAuto, data, size);
}

const std::vector<FuzzTarget>& FuzzTargets() {
  static const std::vector<FuzzTarget> kTargets = {
      {"flight_csv", &FuzzFlightCsv},   {"cartesian_csv", &FuzzCartesianCsv},
      {"opensky", &FuzzOpenSky},        {"sbs", &FuzzSbs},
      {"params_json", &FuzzParamsJson}, {"dataset_manifest", &FuzzDatasetManifest},
      {"model_file", &FuzzModelFile},   {"load_tracks", &FuzzLoadTracks},
      {"results_json", &FuzzResultsJson}, {"axis_ticks", &FuzzAxisTicks},
      {"line_splitter", &FuzzLineSplitter}, {"feed_stream", &FuzzFeedStream},
      {"estimate_figures", &FuzzEstimateFigures}, {"avr", &FuzzAvr},
      {"beast", &FuzzBeast},             {"live_avr", &FuzzLiveAvr},
      {"live_beast", &FuzzLiveBeast},     {"live_auto", &FuzzLiveAuto},
      {"feed_recorder", &FuzzFeedRecorder},
  };
  return kTargets;
}

const FuzzTarget& FindFuzzTarget(const std::string& name) {
  for (const FuzzTarget& target : FuzzTargets()) {
    if (name == target.name) return target;
  }
  throw std::invalid_argument("no fuzz target called '" + name + "'");
}

}  // namespace adsbtrack::fuzz
