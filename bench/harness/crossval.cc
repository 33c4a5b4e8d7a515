#include "bench/harness/crossval.h"

#include <GeographicLib/Geodesic.hpp>
#include <glog/logging.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>
#include <ostream>
#include <stdexcept>
#include <streambuf>
#include <utility>

#include "bench/harness/crossval_report.h"
#include "core/io/atomic_file.h"
#include "core/io/feed_segmenter.h"
#include "core/io/flight_csv.h"
#include "core/io/input_file.h"
#include "core/io/modes_reader.h"
#include "core/io/opensky_reader.h"
#include "core/io/sbs_reader.h"
#include "core/track/track_builder.h"
#include "core/util/errors.h"

namespace adsbtrack {
namespace {

namespace fs = std::filesystem;

// The estimate CSV that FilterTracks writes is not needed here: its rows are in the runs.
class DiscardingBuffer : public std::streambuf {
 protected:
  int overflow(int c) override { return traits_type::not_eof(c); }
  std::streamsize xsputn(const char*, std::streamsize n) override { return n; }
};

// What the readers give for one file: the feed readers' and the flight reader's Flights
// (sorted by icao24, then start time), or the Cartesian track.
struct ReadInput {
  FeedFormat format = FeedFormat::kAuto;
  std::vector<Flight> flights;
  std::optional<CartesianTrack> cartesian;
  FeedReadOptions feed;  // what the feed readers segmented with
  BroadcastLog broadcast;  // raw Mode S: the aircraft's accuracy categories over time
};

ReadInput ReadInputFile(const std::string& path, const CrossvalOptions& options) {
  LoadOptions load;
  load.csv.strict = options.strict;
  load.gap_s = options.gap_s;
  load.altitude = options.altitude;
  PeekableInput input(path);
  ReadInput read;
  read.format = ResolveInputFormat(&input, options.format);
  CheckAltitudeForFormat(read.format, options.altitude);
  read.feed = FeedReadOptionsFor(load);
  switch (read.format) {
    case FeedFormat::kOpenSky: {
      read.flights = ReadOpenSky(input.stream(), input.name(),
                                 FeedReaderOptionsFor<OpenSkyReadOptions>(load));
      break;
    }
    case FeedFormat::kSbs: {
      read.flights =
          ReadSbs(input.stream(), input.name(), FeedReaderOptionsFor<SbsReadOptions>(load));
      break;
    }
    case FeedFormat::kFlight: {
      ReadReport report;
      read.flights.push_back(ReadFlightCsv(input.stream(), input.name(), load.csv, &report));
      break;
    }
    case FeedFormat::kCartesian: {
      ReadReport report;
      read.cartesian = ReadCartesianCsv(input.stream(), input.name(), load.csv, &report);
      break;
    }
    case FeedFormat::kAvr:
    case FeedFormat::kBeast:
    case FeedFormat::kModesCsv: {
      read.flights = ReadModes(input.stream(), input.name(), read.format,
                               FeedReaderOptionsFor<SbsReadOptions>(load), nullptr,
                               &read.broadcast);
      break;
    }
    case FeedFormat::kAuto:
      throw UsageError("format could not be resolved");
  }
  return read;
}

bool IsHeldOut(int fix_index, int fixes, int phase) {
  return fixes >= kCrossvalMinFixes && fix_index % kCrossvalHoldOutEvery == phase;
}

CrossvalHeldOut HeldOutFrom(const CartesianSample& sample, const AdsbMessage* message) {
  CrossvalHeldOut held;
  held.t_s = sample.t_s;
  held.source_line = sample.source_line;
  held.p_m = sample.obs.head<2>();
  if (message != nullptr) {
    held.lat_deg = message->lat_deg;
    held.lon_deg = message->lon_deg;
  }
  return held;
}

// Feeds and flight CSVs: per aircraft (a run of flights with one icao24), its grid, its
// fixes split, and the kept messages segmented again as the feed reader would.
void SplitFlights(const ReadInput& read, int phase, CrossvalSplit* split) {
  // Every format but the flight CSV holds several aircraft (OpenSky, SBS-1, raw Mode S).
  const bool feed = read.format != FeedFormat::kFlight;
  FeedReport kept_report;
  kept_report.source = split->source;
  // The read split each address between its aircraft; the kept fixes of "ICAO24#2" stay
  // that aircraft's, whatever the twin rule would make of a subset of them.
  FeedSegmenter segmenter(read.feed, &kept_report, nullptr, FeedSegmenter::Order::kArrival,
                          FeedSegmenter::Twins::kAlreadySplit);
  std::vector<Flight> kept_flights;  // flight CSV: the one flight's kept messages
  std::map<std::string, size_t> aircraft_index;
  const std::vector<Flight>& flights = read.flights;
  for (size_t first = 0; first < flights.size();) {
    size_t last = first;
    int fixes = 0;
    while (last < flights.size() && flights[last].icao24 == flights[first].icao24) {
      fixes += static_cast<int>(flights[last].messages.size());
      ++last;
    }
    CrossvalAircraft aircraft;
    aircraft.icao24 = flights[first].icao24;
    aircraft.grid = MakeGrid(flights[first], GridChoice());
    aircraft.fixes = fixes;
    if (!flights[first].messages.empty()) aircraft.first_t_s = flights[first].messages.front().t_s;
    int index = 0;
    for (size_t f = first; f < last; ++f) {
      const Flight& flight = flights[f];
      Flight kept_flight;
      kept_flight.source = flight.source;
      kept_flight.icao24 = flight.icao24;
      kept_flight.velocity_form = flight.velocity_form;
      for (const AdsbMessage& message : flight.messages) {
        const CartesianSample sample =
            ToCartesianSample(message, *aircraft.grid, flight.velocity_form, flight.source);
        if (IsHeldOut(index++, fixes, phase)) {
          aircraft.held_out.push_back(HeldOutFrom(sample, &message));
        } else {
          aircraft.kept.push_back(sample);
          if (feed) {
            segmenter.Add(flight.icao24, message);
          } else {
            kept_flight.messages.push_back(message);
          }
        }
      }
      if (!feed && !kept_flight.messages.empty()) kept_flights.push_back(std::move(kept_flight));
    }
    aircraft_index[aircraft.icao24] = split->aircraft.size();
    split->aircraft.push_back(std::move(aircraft));
    first = last;
  }
  if (feed) kept_flights = segmenter.Finish();
  for (const Flight& flight : kept_flights) {
    const auto found = aircraft_index.find(flight.icao24);
    if (found == aircraft_index.end()) {
      throw std::logic_error("crossval: a kept segment of " + flight.icao24 +
                             ", an aircraft the read did not find");
    }
    const size_t a = found->second;
    split->kept.tracks.push_back(ToCartesianTrack(flight, *split->aircraft[a].grid));
    split->kept.grids.emplace_back(*split->aircraft[a].grid);
    split->kept_track_aircraft.push_back(a);
  }
  split->kept.multi_aircraft = feed;
  split->kept.broadcast = read.broadcast;
}

void SplitCartesian(const CartesianTrack& track, int phase, CrossvalSplit* split) {
  CrossvalAircraft aircraft;
  aircraft.icao24 = track.icao24;
  aircraft.fixes = static_cast<int>(track.samples.size());
  if (!track.samples.empty()) aircraft.first_t_s = track.samples.front().t_s;
  CartesianTrack kept_track;
  kept_track.source = track.source;
  kept_track.icao24 = track.icao24;
  kept_track.geodetic = track.geodetic;
  for (size_t k = 0; k < track.samples.size(); ++k) {
    const CartesianSample& sample = track.samples[k];
    if (IsHeldOut(static_cast<int>(k), aircraft.fixes, phase)) {
      aircraft.held_out.push_back(HeldOutFrom(sample, nullptr));
    } else {
      aircraft.kept.push_back(sample);
      kept_track.samples.push_back(sample);
    }
  }
  split->aircraft.push_back(std::move(aircraft));
  if (!kept_track.samples.empty()) {
    split->kept.tracks.push_back(std::move(kept_track));
    split->kept.grids.emplace_back();
    split->kept_track_aircraft.push_back(0);
  }
}

// A method's horizontal estimate at one kept fix of an aircraft.
struct Estimate {
  bool valid = false;
  Eigen::Vector2d p_m = Eigen::Vector2d::Zero();
  Eigen::Vector2d v_mps = Eigen::Vector2d::Zero();
};
using AircraftEstimates = std::vector<std::vector<Estimate>>;  // [aircraft][kept fix]

AircraftEstimates RawEstimates(const CrossvalSplit& split) {
  AircraftEstimates estimates(split.aircraft.size());
  for (size_t a = 0; a < split.aircraft.size(); ++a) {
    for (const CartesianSample& sample : split.aircraft[a].kept) {
      // A fix without a reported velocity (NaN: a feed row kept for its position) is moved
      // by nothing: raw extrapolation holds it.
      const Eigen::Vector2d v_mps = sample.obs.segment<2>(3);
      estimates[a].push_back(
          {true, sample.obs.head<2>(), v_mps.allFinite() ? v_mps : Eigen::Vector2d::Zero()});
    }
  }
  return estimates;
}

// The method's rows placed at the kept fixes they estimate (matched by time: both are the
// reader's t_s of the same message). Kept fixes in no kept track stay invalid.
AircraftEstimates MethodEstimates(const CrossvalSplit& split, const FilterResult& result) {
  AircraftEstimates estimates(split.aircraft.size());
  for (size_t a = 0; a < split.aircraft.size(); ++a) {
    estimates[a].resize(split.aircraft[a].kept.size());
  }
  for (size_t i = 0; i < split.kept.tracks.size(); ++i) {
    const size_t a = split.kept_track_aircraft[i];
    const std::vector<CartesianSample>& kept = split.aircraft[a].kept;
    const CartesianTrack& track = split.kept.tracks[i];
    const FilterRun& run = result.runs[i];
    for (size_t k = 0; k < track.samples.size() && k < run.rows.size(); ++k) {
      const double t_s = track.samples[k].t_s;
      const auto at = std::lower_bound(
          kept.begin(), kept.end(), t_s,
          [](const CartesianSample& sample, double t) { return sample.t_s < t; });
      if (at == kept.end() || at->t_s != t_s) {
        throw std::logic_error("crossval: an estimate at a time that is not a kept fix");
      }
      const Vector6d& state = run.rows[k].state;
      Estimate& estimate = estimates[a][static_cast<size_t>(at - kept.begin())];
      estimate.p_m = state.head<2>();
      estimate.v_mps = state.segment<2>(3);
      estimate.valid = estimate.p_m.allFinite() && estimate.v_mps.allFinite();
    }
  }
  return estimates;
}

Eigen::Vector2d Predict(CrossvalKind kind, const Estimate& a, const Estimate& b, double t_a,
                        double t_b, double t_h) {
  if (kind == CrossvalKind::kOnline) return a.p_m + (t_h - t_a) * a.v_mps;
  return a.p_m + ((t_h - t_a) / (t_b - t_a)) * (b.p_m - a.p_m);
}

double HorizontalDistance(const CrossvalAircraft& aircraft, const CrossvalHeldOut& held,
                          const Eigen::Vector2d& p_m) {
  if (!aircraft.grid) return (p_m - held.p_m).norm();
  const GeodeticPoint point = aircraft.grid->ToGeodetic(Eigen::Vector3d(p_m.x(), p_m.y(), 0.0));
  double distance_m = kNaN;
  GeographicLib::Geodesic::WGS84().Inverse(held.lat_deg, held.lon_deg, point.lat_deg,
                                           point.lon_deg, distance_m);
  return distance_m;
}

double Seconds(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

const char* CrossvalKindName(CrossvalKind kind) {
  return kind == CrossvalKind::kOffline ? "offline" : "online";
}

std::vector<CrossvalMethod> CrossvalMethods(const CrossvalOptions& options) {
  std::vector<CrossvalMethod> methods;
  auto add = [&](const std::string& name, CrossvalKind kind, const std::string& filter_method,
                 bool smooth, bool with_params, const std::string& definition) {
    CrossvalMethod method;
    method.name = name;
    method.kind = kind;
    method.raw = filter_method.empty();
    method.request.method = filter_method.empty() ? "raw" : filter_method;
    method.request.smooth = smooth;
    method.request.run.gap_s = options.gap_s;
    // --noise=broadcast: over the methods that estimate each track's noise (imm, no params).
    if (!with_params && filter_method == "imm") method.request.noise_source = options.noise_source;
    if (with_params) {
      method.request.params = options.params;
      method.request.params_source = options.params_source;
    }
    method.definition = definition;
    methods.push_back(std::move(method));
  };
  const CrossvalKind offline = CrossvalKind::kOffline, online = CrossvalKind::kOnline;
  const bool params = options.params.has_value();
  add("raw-interp", offline, "", false, false,
      "the kept fixes, interpolated linearly in time between the two neighbours");
  add("filter-smooth", offline, "imm", true, false,
      "`filter --smooth`: the IMM smoother over the default filter");
  add("kf6d-smoother", offline, "kf6d-smoother", false, false,
      "traffic's KalmanSmoother6D, backward index aligned, stepped by the real interval "
      "(`filter --method=kf6d-smoother`; traffic steps 1 s)");
  if (params) {
    add("params-smooth", offline, "imm", true, true,
        "`filter --params=" + options.params_source + " --smooth`");
  }
  add("raw-extrap", online, "", false, false,
      "the last kept fix moved by its reported velocity");
  add("filter", online, "imm", false, false,
      "`filter` as it runs by default: the IMM with each track's noise estimated from the "
      "track");
  add("kf6d", online, "kf6d", false, false,
      "traffic's KalmanFilter6D stepped by the real interval (core/track/kf6d.h, "
      "`filter --method=kf6d`; traffic steps 1 s whatever the interval)");
  if (params) {
    add("params", online, "imm", false, true, "`filter --params=" + options.params_source + "`");
  }
  for (CrossvalMethod& method : methods) {
    if (method.request.noise_source == NoiseSource::kBroadcast) {
      method.definition += "; with `--noise=broadcast` (the aircraft's broadcast NACp/NUCp and "
                           "NACv over the estimate)";
    }
  }
  return methods;
}

CrossvalSplit SplitForCrossval(const std::string& path, const CrossvalOptions& options) {
  if (options.hold_out_phase < 0 || options.hold_out_phase >= kCrossvalHoldOutEvery) {
    throw UsageError("crossval: the hold-out phase must be in [0, " +
                     std::to_string(kCrossvalHoldOutEvery - 1) + "]");
  }
  const ReadInput read = ReadInputFile(path, options);
  CrossvalSplit split;
  split.source = path;
  split.format = read.format;
  if (read.cartesian) {
    SplitCartesian(*read.cartesian, options.hold_out_phase, &split);
  } else {
    SplitFlights(read, options.hold_out_phase, &split);
  }
  return split;
}

CrossvalScores ScoreCrossval(const CrossvalSplit& split,
                             const std::vector<CrossvalMethod>& methods) {
  CrossvalScores scores;
  scores.source = split.source;
  scores.format = FeedFormatName(split.format);
  scores.aircraft = static_cast<int>(split.aircraft.size());
  scores.kept_tracks = static_cast<int>(split.kept.tracks.size());
  for (const CrossvalAircraft& aircraft : split.aircraft) {
    scores.fixes += aircraft.fixes;
    scores.held_out += static_cast<int>(aircraft.held_out.size());
    if (aircraft.fixes >= kCrossvalMinFixes) ++scores.aircraft_holding_out;
  }
  const AircraftEstimates raw = RawEstimates(split);
  std::vector<AircraftEstimates> estimates;
  for (const CrossvalMethod& method : methods) {
    scores.methods.push_back(method.name);
    scores.kinds.push_back(method.kind);
    if (method.raw) {
      estimates.push_back(raw);
      continue;
    }
    DiscardingBuffer discard;
    std::ostream sink(&discard);
    estimates.push_back(MethodEstimates(split, FilterTracks(split.kept, method.request, sink)));
  }
  scores.error_m.resize(methods.size());
  scores.fallbacks.assign(methods.size(), 0);
  for (size_t a = 0; a < split.aircraft.size(); ++a) {
    const CrossvalAircraft& aircraft = split.aircraft[a];
    const std::vector<CartesianSample>& kept = aircraft.kept;
    for (const CrossvalHeldOut& held : aircraft.held_out) {
      const auto after = std::lower_bound(
          kept.begin(), kept.end(), held.t_s,
          [](const CartesianSample& sample, double t) { return sample.t_s < t; });
      if (after == kept.begin() || after == kept.end()) {
        ++scores.unscored_without_neighbour;
        continue;
      }
      const size_t b = static_cast<size_t>(after - kept.begin()), a_index = b - 1;
      const double t_a = kept[a_index].t_s, t_b = kept[b].t_s;
      if (!(t_b - t_a <= kCrossvalMaxBracketS)) {
        ++scores.unscored_wide_bracket;
        continue;
      }
      scores.fix_aircraft.push_back(static_cast<int>(a));
      scores.fix_offset_s.push_back(held.t_s - aircraft.first_t_s);
      for (size_t m = 0; m < methods.size(); ++m) {
        const CrossvalKind kind = methods[m].kind;
        const Estimate* ea = &estimates[m][a][a_index];
        const Estimate* eb = &estimates[m][a][b];
        if (!ea->valid || (kind == CrossvalKind::kOffline && !eb->valid)) {
          ea = &raw[a][a_index];
          eb = &raw[a][b];
          ++scores.fallbacks[m];
        }
        scores.error_m[m].push_back(
            HorizontalDistance(aircraft, held, Predict(kind, *ea, *eb, t_a, t_b, held.t_s)));
      }
    }
  }
  if (scores.fix_aircraft.empty()) {
    throw InputError(split.source, 0, "",
                     "no held-out fix can be scored (an aircraft needs " +
                         std::to_string(kCrossvalMinFixes) +
                         " fixes, and a held-out fix kept neighbours at most " +
                         std::to_string(static_cast<int>(kCrossvalMaxBracketS)) + " s apart)");
  }
  return scores;
}

CrossvalScores MergeCrossvalScores(const std::vector<CrossvalScores>& phases) {
  if (phases.empty()) throw std::logic_error("crossval: no phase to merge");
  CrossvalScores merged = phases.front();
  for (size_t p = 1; p < phases.size(); ++p) {
    const CrossvalScores& phase = phases[p];
    if (phase.aircraft != merged.aircraft || phase.fixes != merged.fixes ||
        phase.methods != merged.methods) {
      throw std::logic_error("crossval: the phases of " + merged.source + " differ");
    }
    merged.held_out += phase.held_out;
    merged.unscored_without_neighbour += phase.unscored_without_neighbour;
    merged.unscored_wide_bracket += phase.unscored_wide_bracket;
    merged.kept_tracks += phase.kept_tracks;
    merged.fix_aircraft.insert(merged.fix_aircraft.end(), phase.fix_aircraft.begin(),
                               phase.fix_aircraft.end());
    merged.fix_offset_s.insert(merged.fix_offset_s.end(), phase.fix_offset_s.begin(),
                               phase.fix_offset_s.end());
    for (size_t m = 0; m < merged.error_m.size(); ++m) {
      merged.error_m[m].insert(merged.error_m[m].end(), phase.error_m[m].begin(),
                               phase.error_m[m].end());
      merged.fallbacks[m] += phase.fallbacks[m];
    }
  }
  return merged;
}

CrossvalDifference DifferenceOfMeanSquares(const std::vector<double>& error_m,
                                           const std::vector<double>& reference_m,
                                           const std::vector<int>& unit, int resamples,
                                           std::uint64_t seed) {
  if (error_m.size() != reference_m.size() || error_m.size() != unit.size() || error_m.empty()) {
    throw std::invalid_argument("crossval: difference of mean squares needs paired errors");
  }
  std::map<int, std::pair<double, double>> units;  // unit -> (S_u, N_u)
  double total = 0.0;
  for (size_t h = 0; h < error_m.size(); ++h) {
    const double difference = error_m[h] * error_m[h] - reference_m[h] * reference_m[h];
    auto& [sum, count] = units[unit[h]];
    sum += difference;
    count += 1.0;
    total += difference;
  }
  const double n_fixes = static_cast<double>(error_m.size());
  CrossvalDifference result;
  result.mean_m2 = total / n_fixes;
  result.units = static_cast<int>(units.size());
  if (units.size() < 2) return result;
  const double n_units = static_cast<double>(units.size());
  std::vector<double> influence;
  for (const auto& [id, sums] : units) {
    influence.push_back(result.mean_m2 +
                        n_units * (sums.first - result.mean_m2 * sums.second) / n_fixes);
  }
  result.interval = BootstrapMean(influence, resamples, seed);
  result.interval.mean = result.mean_m2;  // the same D, without the rounding of the mean of v
  result.has_interval = true;
  return result;
}

Json RunCrossval(const CrossvalOptions& options) {
  if (options.inputs.empty()) throw UsageError("crossval: no input");
  const std::vector<CrossvalMethod> methods = CrossvalMethods(options);
  for (const CrossvalMethod& method : methods) ValidateFilterRequest(method.request);
  std::vector<CrossvalScores> files;
  for (const std::string& path : options.inputs) {
    const auto start = std::chrono::steady_clock::now();
    if (options.all_phases) {
      std::vector<CrossvalScores> phases;
      CrossvalOptions phase_options = options;
      for (int phase = 0; phase < kCrossvalHoldOutEvery; ++phase) {
        phase_options.hold_out_phase = phase;
        phases.push_back(ScoreCrossval(SplitForCrossval(path, phase_options), methods));
      }
      files.push_back(MergeCrossvalScores(phases));
    } else {
      files.push_back(ScoreCrossval(SplitForCrossval(path, options), methods));
    }
    const CrossvalScores& scores = files.back();
    LOG(INFO) << "crossval: " << path << ": " << scores.aircraft << " aircraft, "
              << scores.fixes << " fixes, " << scores.held_out << " held out, "
              << scores.fix_aircraft.size() << " scored, " << scores.kept_tracks
              << " kept tracks; " << Seconds(start) << " s";
  }
  const Json document = CrossvalDocument(files, methods, options);
  fs::create_directories(options.out_dir);
  AtomicFile json((fs::path(options.out_dir) / "crossval.json").string());
  json.stream() << document.Dump();
  AtomicFile markdown((fs::path(options.out_dir) / "crossval.md").string());
  markdown.stream() << CrossvalMarkdown(document);
  CommitAll({&json, &markdown});
  return document;
}

}  // namespace adsbtrack
