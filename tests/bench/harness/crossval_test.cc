// The held-out-fix cross-validation (bench/harness/crossval.h) on small synthetic
// recordings whose answer is known: which fixes are held out, that no method sees them,
// the scoring geometry against the noise algebra, the fallback to raw, the ratio bootstrap,
// and the document's determinism.
#include "bench/harness/crossval.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "bench/harness/crossval_report.h"
#include "core/track/geodesy.h"
#include "core/util/errors.h"
#include "tests/support/temp_dir_test.h"

namespace adsbtrack {
namespace {

constexpr char kOpenSkyHeader[] =
    "time,icao24,lat,lon,velocity,heading,vertrate,callsign,onground,alert,spi,squawk,"
    "baroaltitude,geoaltitude,lastposupdate,lastcontact,hour\n";

// One state-vector row: the position is received at lastposupdate, the row written at
// time_s (>= it; rows repeating a lastposupdate repeat the position).
std::string OpenSkyRow(const std::string& icao24, double time_s, double lastposupdate_s,
                       const GeodeticPoint& fix, double speed_mps, double track_deg) {
  char row[512];
  std::snprintf(row, sizeof(row),
                "%.3f,%s,%.9f,%.9f,%.4f,%.4f,0,TEST,False,False,False,,%.2f,%.2f,%.3f,%.3f,0\n",
                time_s, icao24.c_str(), fix.lat_deg, fix.lon_deg, speed_mps, track_deg,
                fix.alt_m, fix.alt_m, lastposupdate_s, time_s);
  return row;
}

// An aircraft flying a straight line at 100 m/s, course 045 in the grid of its start,
// one fix a second, each fix with Gaussian horizontal noise sigma_m per grid axis and
// its speed with 1 m/s; `displace_held_out_m` moves the fixes the protocol holds out
// (i mod 5 = 4) by that much east.
struct StraightLine {
  std::string icao24;
  GeodeticPoint start;
  int fixes = 600;
  double sigma_m = 20.0;
  double t0_s = 1.5e9;
  std::uint64_t seed = 1;
};

std::string StraightLineRows(const StraightLine& line, double displace_held_out_m = 0.0) {
  const GaussKrugerGrid grid(line.start.lon_deg, line.start);
  std::mt19937_64 position_noise(line.seed), speed_noise(line.seed + 1000);
  std::normal_distribution<double> position(0.0, line.sigma_m), speed(0.0, 1.0);
  const Eigen::Vector3d v_grid_mps(100.0 / std::sqrt(2.0), 100.0 / std::sqrt(2.0), 0.0);
  std::string rows;
  for (int i = 0; i < line.fixes; ++i) {
    const double t_s = static_cast<double>(i);
    Eigen::Vector3d p_m = v_grid_mps * t_s;
    p_m.z() = 3000.0;
    const GeodeticPoint truth = grid.ToGeodetic(p_m);
    const VelocityReport report = grid.VelocityToReport(truth, v_grid_mps);
    p_m.x() += position(position_noise);
    p_m.y() += position(position_noise);
    if (i % kCrossvalHoldOutEvery == kCrossvalHoldOutEvery - 1) p_m.x() += displace_held_out_m;
    const GeodeticPoint fix = grid.ToGeodetic(p_m);
    rows += OpenSkyRow(line.icao24, line.t0_s + t_s, line.t0_s + t_s, fix,
                       report.ground_speed_mps + speed(speed_noise), report.heading_deg);
  }
  return rows;
}

std::vector<StraightLine> SixStraightLines() {
  std::vector<StraightLine> lines;
  for (int k = 0; k < 6; ++k) {
    StraightLine line;
    line.icao24 = "a0000" + std::to_string(k);
    line.start = {46.0 + 0.3 * k, 7.0 + 0.2 * k, 0.0};
    line.seed = 100 + static_cast<std::uint64_t>(k);
    lines.push_back(line);
  }
  return lines;
}

std::string SixStraightLinesFile(double displace_held_out_m = 0.0) {
  std::string text = kOpenSkyHeader;
  for (const StraightLine& line : SixStraightLines()) {
    text += StraightLineRows(line, displace_held_out_m);
  }
  return text;
}

CrossvalOptions TestOptions() {
  CrossvalOptions options;
  options.bootstrap_resamples = 2000;
  options.seed = 7;
  return options;
}

size_t MethodIndex(const CrossvalScores& scores, const std::string& name) {
  for (size_t m = 0; m < scores.methods.size(); ++m) {
    if (scores.methods[m] == name) return m;
  }
  ADD_FAILURE() << "no method " << name;
  return 0;
}

double Rms(const std::vector<double>& errors_m) {
  double sum = 0.0;
  for (double e : errors_m) sum += e * e;
  return std::sqrt(sum / static_cast<double>(errors_m.size()));
}

const Json& MethodEntry(const Json& set, const std::string& name) {
  const Json* methods = set.Find("methods");
  EXPECT_NE(methods, nullptr);
  const Json* entry = methods->Find(name);
  EXPECT_NE(entry, nullptr) << name;
  return *entry;
}

class Crossval : public testing::TempDirTest {};

TEST_F(Crossval, HoldsOutEveryFifthFixOfAircraftWithAtLeastTen) {
  StraightLine ten, nine;
  ten.icao24 = "a00010";
  ten.fixes = 10;
  ten.start = {46.0, 7.0, 0.0};
  nine.icao24 = "a00009";
  nine.fixes = 9;
  nine.start = {46.5, 7.5, 0.0};
  const std::string path =
      Write("fixes.csv", kOpenSkyHeader + StraightLineRows(ten) + StraightLineRows(nine));
  const CrossvalSplit split = SplitForCrossval(path, TestOptions());
  ASSERT_EQ(split.aircraft.size(), 2u);
  const CrossvalAircraft& small = split.aircraft[0];  // sorted by icao24: a00009 first
  const CrossvalAircraft& held = split.aircraft[1];
  EXPECT_EQ(small.icao24, "a00009");
  EXPECT_EQ(small.fixes, 9);
  EXPECT_TRUE(small.held_out.empty());
  EXPECT_EQ(small.kept.size(), 9u);
  EXPECT_EQ(held.fixes, 10);
  ASSERT_EQ(held.held_out.size(), 2u);
  EXPECT_EQ(held.held_out[0].t_s, ten.t0_s + 4.0);  // the 5th and the 10th fix
  EXPECT_EQ(held.held_out[1].t_s, ten.t0_s + 9.0);
  EXPECT_EQ(held.kept.size(), 8u);
}

TEST_F(Crossval, HoldOutPhaseChoosesWhichFixOfFiveIsHeldOut) {
  StraightLine line;
  line.icao24 = "a00011";
  line.fixes = 12;
  line.start = {46.0, 7.0, 0.0};
  const std::string path = Write("phase.csv", kOpenSkyHeader + StraightLineRows(line));
  CrossvalOptions options = TestOptions();
  options.hold_out_phase = 0;
  const CrossvalSplit split = SplitForCrossval(path, options);
  ASSERT_EQ(split.aircraft.at(0).held_out.size(), 3u);  // fixes 0, 5 and 10
  EXPECT_EQ(split.aircraft[0].held_out[0].t_s, line.t0_s);
  EXPECT_EQ(split.aircraft[0].held_out[2].t_s, line.t0_s + 10.0);
  const CrossvalScores scores = ScoreCrossval(split, CrossvalMethods(options));
  EXPECT_EQ(scores.unscored_without_neighbour, 1);  // fix 0 has no kept fix before it
  EXPECT_EQ(scores.fix_offset_s, (std::vector<double>{5.0, 10.0}));
  options.hold_out_phase = kCrossvalHoldOutEvery;
  EXPECT_THROW(SplitForCrossval(path, options), UsageError);
}

// With all_phases every fix of an aircraft is held out once, in five runs: each interior
// fix of a 40-fix line (1 s apart) is scored exactly once (the first and the last have no
// neighbour on one side), with the errors its own phase gives it; the document says "all".
TEST_F(Crossval, AllPhasesHoldsOutEveryFixOnceAndPoolsTheRuns) {
  StraightLine line;
  line.icao24 = "a00040";
  line.fixes = 40;
  line.start = {46.0, 7.0, 0.0};
  const std::string path = Write("all.csv", kOpenSkyHeader + StraightLineRows(line));
  CrossvalOptions options = TestOptions();
  const std::vector<CrossvalMethod> methods = CrossvalMethods(options);
  std::vector<CrossvalScores> phases;
  for (int phase = 0; phase < kCrossvalHoldOutEvery; ++phase) {
    options.hold_out_phase = phase;
    phases.push_back(ScoreCrossval(SplitForCrossval(path, options), methods));
  }
  const CrossvalScores merged = MergeCrossvalScores(phases);
  EXPECT_EQ(merged.held_out, 40);
  EXPECT_EQ(merged.unscored_without_neighbour, 2);
  std::vector<double> offsets = merged.fix_offset_s;
  std::sort(offsets.begin(), offsets.end());
  std::vector<double> interior;
  for (int i = 1; i < 39; ++i) interior.push_back(i);
  EXPECT_EQ(offsets, interior);
  // The errors are the phases' own, in phase order.
  const size_t filter = MethodIndex(merged, "filter");
  std::vector<double> expected;
  for (const CrossvalScores& phase : phases) {
    expected.insert(expected.end(), phase.error_m[filter].begin(), phase.error_m[filter].end());
  }
  EXPECT_EQ(merged.error_m[filter], expected);
  // Phases of different splits do not merge.
  StraightLine other = line;
  other.fixes = 30;
  const std::string other_path = Write("other.csv", kOpenSkyHeader + StraightLineRows(other));
  phases.push_back(ScoreCrossval(SplitForCrossval(other_path, options), methods));
  EXPECT_THROW(MergeCrossvalScores(phases), std::logic_error);

  options.all_phases = true;
  options.inputs = {path};
  options.out_dir = Path("out");
  const Json document = RunCrossval(options);
  EXPECT_EQ(document.Find("hold_out_phase")->string(), "all");
  EXPECT_EQ(document.Find("files")->items().at(0).Find("scored")->number(), 38.0);
  EXPECT_NE(CrossvalMarkdown(document).find("has every fix held out once, in 5 runs"),
            std::string::npos);
}

TEST_F(Crossval, RowsRepeatingAPositionTimeAreOneFix) {
  // Each position reported on three rows one second apart, as OpenSky's 1 s grid repeats
  // the last known position: 12 fixes in 36 rows.
  const GeodeticPoint start{52.4, 5.5, 1000.0};
  const GaussKrugerGrid grid(start.lon_deg, start);
  std::string text = kOpenSkyHeader;
  for (int i = 0; i < 12; ++i) {
    const double fix_t_s = 1.5e9 + 3.0 * i;
    const GeodeticPoint fix = grid.ToGeodetic(Eigen::Vector3d(150.0 * i, 0.0, 1000.0));
    for (int repeat = 0; repeat < 3; ++repeat) {
      text += OpenSkyRow("4840d6", fix_t_s + repeat, fix_t_s, fix, 50.0, 90.0);
    }
  }
  const CrossvalSplit split = SplitForCrossval(Write("repeats.csv", text), TestOptions());
  ASSERT_EQ(split.aircraft.size(), 1u);
  EXPECT_EQ(split.aircraft[0].fixes, 12);
  ASSERT_EQ(split.aircraft[0].held_out.size(), 2u);
  EXPECT_EQ(split.aircraft[0].held_out[0].t_s, 1.5e9 + 12.0);
  for (const CartesianTrack& track : split.kept.tracks) {
    for (const CartesianSample& sample : track.samples) {
      EXPECT_NE(sample.t_s, 1.5e9 + 12.0);  // no repeat of a held-out fix slips in
      EXPECT_NE(sample.t_s, 1.5e9 + 27.0);
    }
  }
}

TEST_F(Crossval, SbsFixesAreTheMsg3Positions) {
  const std::string path = std::string(ADSBTRACK_SOURCE_DIR) + "/tests/core/io/data/sbs_sample.txt";
  const CrossvalSplit split = SplitForCrossval(path, TestOptions());
  EXPECT_EQ(split.format, FeedFormat::kSbs);
  int fixes = 0, held_out = 0;
  for (const CrossvalAircraft& aircraft : split.aircraft) {
    fixes += aircraft.fixes;
    held_out += static_cast<int>(aircraft.held_out.size());
    EXPECT_EQ(static_cast<int>(aircraft.held_out.size()), aircraft.fixes / kCrossvalHoldOutEvery);
  }
  EXPECT_EQ(fixes, 244);  // the file's merged MSG,3 positions (docs: 244 estimates)
  EXPECT_EQ(split.aircraft.size(), 3u);
  EXPECT_GT(held_out, 40);
}

TEST_F(Crossval, AHeldOutFixIsNeverSeenByAnyMethod) {
  // The same recording with every held-out fix moved 900 m: what the methods get is the
  // same, bit for bit, and holds no held-out time; only the scores change. (Moved further
  // than 1 km plus 1,000 m/s x the interval, the moved fixes would be read as a second
  // aircraft on the address, core/io/address_twins.h, and the kept tracks be cut there.)
  const CrossvalOptions options = TestOptions();
  const CrossvalSplit split = SplitForCrossval(Write("a.csv", SixStraightLinesFile()), options);
  const CrossvalSplit moved =
      SplitForCrossval(Write("b.csv", SixStraightLinesFile(900.0)), options);
  ASSERT_EQ(split.kept.tracks.size(), moved.kept.tracks.size());
  ASSERT_FALSE(split.kept.tracks.empty());
  for (size_t i = 0; i < split.kept.tracks.size(); ++i) {
    const auto& a = split.kept.tracks[i].samples;
    const auto& b = moved.kept.tracks[i].samples;
    ASSERT_EQ(a.size(), b.size());
    for (size_t k = 0; k < a.size(); ++k) {
      EXPECT_EQ(a[k].t_s, b[k].t_s);
      EXPECT_EQ(a[k].obs, b[k].obs);
    }
  }
  for (size_t i = 0; i < split.kept.tracks.size(); ++i) {
    const CrossvalAircraft& aircraft = split.aircraft[split.kept_track_aircraft[i]];
    std::set<double> held_times;
    for (const CrossvalHeldOut& held : aircraft.held_out) held_times.insert(held.t_s);
    for (const CartesianSample& sample : split.kept.tracks[i].samples) {
      EXPECT_EQ(held_times.count(sample.t_s), 0u);
    }
  }
  const std::vector<CrossvalMethod> methods = CrossvalMethods(options);
  const CrossvalScores scores = ScoreCrossval(split, methods);
  const CrossvalScores moved_scores = ScoreCrossval(moved, methods);
  // kf6d steps 1 s whatever the interval: at each 2 s kept interval its prediction falls a
  // second of flight (100 m) short, and with its small process noise it lags ever further
  // behind (1.5 km after 125 s).
  for (size_t m = 0; m < methods.size(); ++m) {
    EXPECT_GT(Rms(moved_scores.error_m[m]), 700.0) << methods[m].name;
    if (methods[m].request.method == "kf6d" || methods[m].request.method == "kf6d-smoother") {
      continue;
    }
    EXPECT_LT(Rms(scores.error_m[m]), 100.0) << methods[m].name;
  }
}

TEST_F(Crossval, RawInterpolationErrorMatchesTheNoiseAlgebra) {
  // Fixes 1 s apart with noise sigma per axis: the held-out fix midway between its
  // neighbours is off the interpolation by n_h - (n_a + n_b) / 2, variance 1.5 sigma^2 per
  // axis, so the horizontal RMS is sqrt(3) sigma (34.64 m). Extrapolating from the fix
  // before: n_h - n_a - 1 s * speed noise, RMS sqrt(4 sigma^2 + 1 m^2) (40.01 m). 714
  // scored fixes (each line's last fix is held out and has no neighbour after it): the RMS
  // has a relative standard error of about 1/(2 sqrt(714)), 1.9 %.
  const CrossvalOptions options = TestOptions();
  const CrossvalScores scores = ScoreCrossval(
      SplitForCrossval(Write("lines.csv", SixStraightLinesFile()), options),
      CrossvalMethods(options));
  EXPECT_EQ(scores.held_out, 720);
  ASSERT_EQ(scores.fix_aircraft.size(), 714u);
  EXPECT_EQ(scores.unscored_without_neighbour, 6);
  EXPECT_NEAR(Rms(scores.error_m[MethodIndex(scores, "raw-interp")]), std::sqrt(3.0) * 20.0,
              0.1 * std::sqrt(3.0) * 20.0);
  EXPECT_NEAR(Rms(scores.error_m[MethodIndex(scores, "raw-extrap")]), std::sqrt(1601.0),
              0.1 * std::sqrt(1601.0));
}

TEST_F(Crossval, SmootherAndFilterBeatRawOnANoisyStraightLine) {
  // A smoother's estimate of a straight line averages many fixes, so its error at the
  // held-out fix tends to the fix's own noise, sqrt(2) sigma (28.3 m), against raw
  // interpolation's sqrt(3) sigma; the filter's, to less than raw extrapolation's 2 sigma.
  CrossvalOptions options = TestOptions();
  const std::vector<CrossvalMethod> methods = CrossvalMethods(options);
  const CrossvalScores scores = ScoreCrossval(
      SplitForCrossval(Write("lines.csv", SixStraightLinesFile()), options), methods);
  const Json document = CrossvalDocument({scores}, methods, options);
  const Json& file = document.Find("files")->items().at(0);
  EXPECT_EQ(file.Find("resampling")->string(), "aircraft");
  EXPECT_EQ(file.Find("units")->number(), 6.0);
  for (const char* name : {"filter-smooth", "filter"}) {
    const Json& entry = MethodEntry(file, name);
    const Json& vs_raw = *entry.Find("vs_raw");
    EXPECT_EQ(vs_raw.Find("reference")->string(),
              std::string(name) == "filter" ? "raw-extrap" : "raw-interp");
    EXPECT_LT(vs_raw.Find("hi_m2")->number(), 0.0) << name;  // better, beyond the interval
    EXPECT_TRUE(vs_raw.Find("at_least_as_close_as_raw")->boolean()) << name;
    EXPECT_EQ(entry.Find("fallbacks")->number(), 0.0) << name;
  }
  EXPECT_LT(MethodEntry(file, "filter-smooth").Find("rms_m")->number(), 31.0);
  EXPECT_GT(MethodEntry(file, "filter-smooth").Find("rms_m")->number(), 27.0);
  EXPECT_LT(MethodEntry(file, "filter-smooth").Find("rms_m")->number(),
            MethodEntry(file, "raw-interp").Find("rms_m")->number());
  EXPECT_LT(MethodEntry(file, "filter").Find("rms_m")->number(),
            MethodEntry(file, "raw-extrap").Find("rms_m")->number());
}

// Fix times 0 10 20 30 [40] 75 120 130 140 [150] 160 170 ([..]: held out). Kept, the fix at
// 75 s is 45 s from both neighbours, beyond the gap (4 x the 10 s interval): a segment of one
// message, which the readers keep and the filters pass through, so every method has an
// estimate there and no fix falls back to raw.
TEST_F(Crossval, AOneMessageSegmentHasEstimatesOfItsOwn) {
  const double times_s[] = {0, 10, 20, 30, 40, 75, 120, 130, 140, 150, 160, 170};
  const GeodeticPoint start{45.0, 6.0, 2000.0};
  const GaussKrugerGrid grid(start.lon_deg, start);
  std::string text = kOpenSkyHeader;
  for (double t_s : times_s) {
    const GeodeticPoint fix = grid.ToGeodetic(Eigen::Vector3d(60.0 * t_s, 0.0, 2000.0));
    text += OpenSkyRow("3c0001", 1.6e9 + t_s, 1.6e9 + t_s, fix, 60.0, 90.0);
  }
  const CrossvalOptions options = TestOptions();
  const CrossvalSplit split = SplitForCrossval(Write("gappy.csv", text), options);
  EXPECT_EQ(split.kept.tracks.size(), 3u);
  const CrossvalScores scores = ScoreCrossval(split, CrossvalMethods(options));
  ASSERT_EQ(scores.fix_aircraft.size(), 2u);
  for (const char* name : {"filter-smooth", "kf6d-smoother", "filter", "kf6d"}) {
    EXPECT_EQ(scores.fallbacks[MethodIndex(scores, name)], 0) << name;
  }
}

// One address whose fixes jump 20 km north (fixes 10, 12, 14) and then 20 km south (16-22):
// the read gives the address a twin, 3c0003#2 (core/io/address_twins.h), that holds the
// second fix of each jump. Among the twin's own fixes the jump from north to south would
// make a twin of the twin; the kept fixes are segmented as the read split them, so every
// kept track is an aircraft's the read found, and every method scores every held-out fix.
TEST_F(Crossval, AnAddressSplitByTheReadStaysSplitAsItWas) {
  const GeodeticPoint start{47.0, 8.0, 3000.0};
  const GaussKrugerGrid grid(start.lon_deg, start);
  std::string text = kOpenSkyHeader;
  for (int i = 0; i < 60; ++i) {
    const double along_m = 100.0 * i / std::sqrt(2.0);
    const double jump_m = (i == 10 || i == 12 || i == 14)   ? 20000.0
                          : (i >= 16 && i <= 22 && i % 2 == 0) ? -20000.0
                                                               : 0.0;
    const GeodeticPoint fix = grid.ToGeodetic(Eigen::Vector3d(along_m, along_m + jump_m, 3000.0));
    text += OpenSkyRow("3c0003", 1.6e9 + i, 1.6e9 + i, fix, 100.0, 45.0);
  }
  const CrossvalOptions options = TestOptions();
  const CrossvalSplit split = SplitForCrossval(Write("twins.csv", text), options);
  ASSERT_EQ(split.aircraft.size(), 2u);
  EXPECT_EQ(split.aircraft[0].icao24, "3c0003");
  EXPECT_EQ(split.aircraft[1].icao24, "3c0003#2");
  for (size_t a : split.kept_track_aircraft) EXPECT_LT(a, split.aircraft.size());
  size_t kept = 0;
  for (const CartesianTrack& track : split.kept.tracks) kept += track.samples.size();
  size_t aircraft_kept = 0;
  for (const CrossvalAircraft& aircraft : split.aircraft) aircraft_kept += aircraft.kept.size();
  EXPECT_EQ(kept, aircraft_kept);
  const CrossvalScores scores = ScoreCrossval(split, CrossvalMethods(options));
  for (const char* name : {"filter-smooth", "kf6d-smoother", "filter", "kf6d"}) {
    EXPECT_EQ(scores.fallbacks[MethodIndex(scores, name)], 0) << name;
  }
}

TEST_F(Crossval, NeighboursOverSixtySecondsApartLeaveTheFixUnscored) {
  // Fixes 35 s apart: every held-out fix has kept neighbours 70 s apart.
  const GeodeticPoint start{45.0, 6.0, 2000.0};
  const GaussKrugerGrid grid(start.lon_deg, start);
  std::string text = kOpenSkyHeader;
  for (int i = 0; i < 20; ++i) {
    const GeodeticPoint fix = grid.ToGeodetic(Eigen::Vector3d(35.0 * 50.0 * i, 0.0, 2000.0));
    text += OpenSkyRow("3c0002", 1.6e9 + 35.0 * i, 1.6e9 + 35.0 * i, fix, 50.0, 90.0);
  }
  CrossvalOptions options = TestOptions();
  options.gap_s = 100.0;
  const CrossvalSplit split = SplitForCrossval(Write("sparse.csv", text), options);
  EXPECT_EQ(split.aircraft.at(0).held_out.size(), 4u);
  try {
    ScoreCrossval(split, CrossvalMethods(options));
    FAIL() << "a file without a scorable fix was accepted";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("sparse.csv"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("60 s"), std::string::npos) << error.what();
  }
}

TEST_F(Crossval, CartesianInputIsScoredInItsOwnFrame) {
  // A noise-free constant-velocity line: interpolation and extrapolation are exact.
  std::string text = "t,x,y,z,vx,vy,vz\n";
  for (int i = 0; i < 50; ++i) {
    const double t_s = 2.0 * i;
    text += std::to_string(t_s) + "," + std::to_string(30.0 * t_s) + "," +
            std::to_string(-40.0 * t_s) + ",500,30,-40,0\n";
  }
  const CrossvalOptions options = TestOptions();
  const CrossvalSplit split = SplitForCrossval(Write("line.csv", text), options);
  EXPECT_EQ(split.format, FeedFormat::kCartesian);
  EXPECT_FALSE(split.aircraft.at(0).grid.has_value());
  const CrossvalScores scores = ScoreCrossval(split, CrossvalMethods(options));
  EXPECT_EQ(scores.fix_aircraft.size(), 9u);  // fixes 4, 9, .., 44; 49 has no neighbour after
  for (const char* name : {"raw-interp", "raw-extrap"}) {
    for (double e : scores.error_m[MethodIndex(scores, name)]) EXPECT_NEAR(e, 0.0, 1e-9) << name;
  }
}

TEST_F(Crossval, FlightCsvIsOneAircraft) {
  const std::string path = std::string(ADSBTRACK_SOURCE_DIR) + "/data/uav10/flight10.csv";
  const CrossvalOptions options = TestOptions();
  const CrossvalSplit split = SplitForCrossval(path, options);
  EXPECT_EQ(split.format, FeedFormat::kFlight);
  ASSERT_EQ(split.aircraft.size(), 1u);
  const CrossvalAircraft& aircraft = split.aircraft[0];
  EXPECT_EQ(static_cast<int>(aircraft.held_out.size()), aircraft.fixes / kCrossvalHoldOutEvery);
  ASSERT_EQ(split.kept.tracks.size(), 1u);
  EXPECT_EQ(split.kept.tracks[0].samples.size(), aircraft.kept.size());
  const CrossvalScores scores = ScoreCrossval(split, CrossvalMethods(options));
  EXPECT_LT(Rms(scores.error_m[MethodIndex(scores, "filter-smooth")]),
            Rms(scores.error_m[MethodIndex(scores, "raw-interp")]));
}

TEST(CrossvalDifference, IsTheRatioOverAllFixesNotTheMeanOfUnits) {
  // Unit 0: one fix whose squared error is 10 m^2 above the reference's; unit 1: three
  // fixes 2 m^2 above. D = (10 + 3 * 2) / 4 = 4, where the mean of the unit means is 6.
  const std::vector<double> reference = {1.0, 1.0, 1.0, 1.0};
  const std::vector<double> method = {std::sqrt(11.0), std::sqrt(3.0), std::sqrt(3.0),
                                      std::sqrt(3.0)};
  const CrossvalDifference difference =
      DifferenceOfMeanSquares(method, reference, {0, 1, 1, 1}, 4000, 3);
  EXPECT_NEAR(difference.mean_m2, 4.0, 1e-12);
  EXPECT_EQ(difference.units, 2);
  ASSERT_TRUE(difference.has_interval);
  EXPECT_LE(difference.interval.lo, difference.mean_m2);
  EXPECT_GE(difference.interval.hi, difference.mean_m2);
  // The linearised resample means lie between the all-unit-0 and all-unit-1 draws:
  // D + n (S_u - D N_u) / N is 4 + 2 (10 - 4) / 4 = 7 and 4 + 2 (6 - 12) / 4 = 1.
  EXPECT_GE(difference.interval.lo, 1.0 - 1e-12);
  EXPECT_LE(difference.interval.hi, 7.0 + 1e-12);
}

TEST(CrossvalDifference, ConstantDifferenceHasAZeroWidthInterval) {
  const std::vector<double> reference = {1.0, 2.0, 3.0, 4.0, 5.0};
  std::vector<double> method;
  for (double r : reference) method.push_back(std::sqrt(r * r + 5.0));
  const CrossvalDifference difference =
      DifferenceOfMeanSquares(method, reference, {0, 0, 1, 2, 2}, 1000, 1);
  EXPECT_NEAR(difference.mean_m2, 5.0, 1e-9);
  EXPECT_NEAR(difference.interval.lo, 5.0, 1e-9);
  EXPECT_NEAR(difference.interval.hi, 5.0, 1e-9);
}

TEST(CrossvalDifference, OneUnitHasNoInterval) {
  const CrossvalDifference difference =
      DifferenceOfMeanSquares({2.0, 2.0}, {1.0, 1.0}, {4, 4}, 100, 1);
  EXPECT_NEAR(difference.mean_m2, 3.0, 1e-12);
  EXPECT_FALSE(difference.has_interval);
}

TEST_F(Crossval, DocumentIsTheSameBytesForOneSeedAndNamesItsResampling) {
  StraightLine line;
  line.icao24 = "a00042";
  line.start = {47.0, 8.0, 0.0};
  line.fixes = 300;
  const std::string path = Write("one.csv", kOpenSkyHeader + StraightLineRows(line));
  CrossvalOptions options = TestOptions();
  options.inputs = {path, path};
  options.out_dir = Path("out");
  const Json first = RunCrossval(options);
  const Json second = RunCrossval(options);
  EXPECT_EQ(first.Dump(), second.Dump());
  // One aircraft per file: 120 s blocks (300 fixes 1 s apart, 59 scored between 4 and 294 s:
  // 3 blocks); pooled over the two files, two aircraft.
  const Json& file = first.Find("files")->items().at(0);
  EXPECT_EQ(file.Find("resampling")->string(), "blocks of 120 s of one aircraft");
  EXPECT_EQ(file.Find("units")->number(), 3.0);
  EXPECT_EQ(first.Find("pooled")->Find("resampling")->string(), "aircraft");
  EXPECT_EQ(first.Find("pooled")->Find("scored")->number(), 118.0);
  options.seed = 8;
  const Json reseeded = RunCrossval(options);
  const Json& vs = *MethodEntry(*reseeded.Find("pooled"), "filter").Find("vs_raw");
  const Json& vs_first = *MethodEntry(*first.Find("pooled"), "filter").Find("vs_raw");
  EXPECT_EQ(vs.Find("difference_m2")->number(), vs_first.Find("difference_m2")->number());
  const std::string markdown = CrossvalMarkdown(first);
  EXPECT_NE(markdown.find("| one.csv | 59 |"), std::string::npos) << markdown;
  EXPECT_NE(markdown.find("| pooled | 118 |"), std::string::npos) << markdown;
  EXPECT_EQ(markdown.find("nan"), std::string::npos) << markdown;
}

TEST_F(Crossval, OptionsWithParamsAddTheParamsMethods) {
  CrossvalOptions options = TestOptions();
  std::vector<std::string> names;
  for (const CrossvalMethod& method : CrossvalMethods(options)) names.push_back(method.name);
  EXPECT_EQ(names, (std::vector<std::string>{"raw-interp", "filter-smooth", "kf6d-smoother",
                                             "raw-extrap", "filter", "kf6d"}));
  options.params = ImmParameters();
  options.params_source = "p.json";
  const std::vector<CrossvalMethod> with_params = CrossvalMethods(options);
  ASSERT_EQ(with_params.size(), 8u);
  EXPECT_EQ(with_params[3].name, "params-smooth");
  EXPECT_TRUE(with_params[3].request.smooth);
  EXPECT_TRUE(with_params[3].request.params.has_value());
  EXPECT_EQ(with_params[7].name, "params");
  EXPECT_EQ(with_params[7].kind, CrossvalKind::kOnline);
}

}  // namespace
}  // namespace adsbtrack
