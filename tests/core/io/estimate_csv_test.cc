// The estimate CSV's analysis columns (segment, sigma_*_m, nis, innov_*) and its number
// format (core/io/estimate_csv.h), and the IMM's predictive innovation behind nis.
#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "core/track/imm_track_stepper.h"
#include "core/io/estimate_csv.h"
#include "core/io/load_tracks.h"
#include "core/track/geodesy.h"
#include "core/track/run_imm.h"

namespace adsbtrack {
namespace {

// 1 Hz, 40 m/s straight and level, noise 10 m / 0.5 m/s (the parameters' R).
CartesianTrack MakeTrack(int steps, std::uint64_t seed, const std::string& icao24 = "") {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal;
  CartesianTrack track;
  track.icao24 = icao24;
  for (int k = 0; k < steps; ++k) {
    CartesianSample s;
    s.t_s = k;
    const Eigen::Vector3d p(40.0 * k, 0.0, 1000.0), v(40.0, 0.0, 0.0);
    for (int i = 0; i < 3; ++i) {
      s.obs(i) = p(i) + 10.0 * normal(rng);
      s.obs(i + 3) = v(i) + 0.5 * normal(rng);
    }
    track.samples.push_back(s);
  }
  return track;
}

ImmParameters Parameters() {
  ImmParameters p;
  p.noise.sigma_vw.setConstant(0.05);
  p.noise.sigma_jw.setConstant(0.001);
  p.noise.r_sigma << 10, 10, 10, 0.5, 0.5, 0.5;
  return p;
}

FilterRun RunConstant(const CartesianTrack& track) {
  const ImmParameters p = Parameters();
  ConstantNoise provider(p.noise);
  return RunImm(track, p.settings, RunOptions(), &provider);
}

// The file's rows as maps from column name to field.
std::vector<std::map<std::string, std::string>> Rows(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  {
    std::istringstream split(line);
    for (std::string name; std::getline(split, name, ',');) header.push_back(name);
  }
  std::vector<std::map<std::string, std::string>> rows;
  while (std::getline(in, line)) {
    std::map<std::string, std::string> row;
    size_t begin = 0;
    for (const std::string& name : header) {
      const size_t end = std::min(line.find(',', begin), line.size());
      row[name] = line.substr(begin, end - begin);
      begin = end + 1;
    }
    rows.push_back(row);
  }
  return rows;
}

std::string Number(double value, int decimals) {
  std::string out;
  AppendEstimateNumber(&out, value, decimals);
  return out;
}

TEST(EstimateCsvNumbers, RoundToTheResolutionTheDataCarry) {
  EXPECT_EQ(Number(342.90000000000003, kMetreDecimals), "342.900");
  EXPECT_EQ(Number(-0.0004, kMetreDecimals), "0.000");  // no "-0.000"
  EXPECT_EQ(Number(-0.0006, kMetreDecimals), "-0.001");
  EXPECT_EQ(Number(5.1234567891234, kDegreeDecimals), "5.123456789");
  EXPECT_EQ(Number(0.25, -1), "0.25");
  EXPECT_EQ(Number(std::nan(""), kMetreDecimals), "");
  // The largest double in fixed form fits and reads back.
  const std::string huge = Number(1.7976931348623157e308, kMetreDecimals);
  EXPECT_EQ(huge.size(), 309u + 4u);
  EXPECT_EQ(std::stod(huge), 1.7976931348623157e308);
  std::string sigma;
  AppendSignificantNumber(&sigma, 1.23456789e-7, kSigmaSignificantDigits);
  EXPECT_EQ(sigma, "1.23457e-07");
}

// The fixed-decimal fast path is std::to_chars' text (with "-0.000" made "0.000"): over
// magnitudes from 2^-80 to 2^60 (the fast path ends at 2^53), exact halves at every decimal,
// integers, signed zeros and the largest doubles below 2^53.
TEST(EstimateCsvNumbers, FixedDecimalsAreStdToCharsText) {
  const auto reference = [](double value, int decimals) {
    char buffer[400];
    const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value,
                                      std::chars_format::fixed, decimals);
    std::string text(buffer, result.ptr);
    if (text[0] == '-' && text.find_first_not_of("0.", 1) == std::string::npos) text.erase(0, 1);
    return text;
  };
  const auto check = [&](double value, int decimals) {
    std::string line;
    AppendEstimateNumber(&line, value, decimals);
    if (line != reference(value, decimals)) {
      ADD_FAILURE() << std::hexfloat << value << " " << decimals << ": " << line << " against "
                    << reference(value, decimals);
      return false;
    }
    return true;
  };
  std::mt19937_64 rng(34);
  std::uniform_real_distribution<double> exponent(-80.0, 60.0);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  int failures = 0;
  for (int i = 0; i < 300000 && failures < 10; ++i) {
    const double value = unit(rng) * std::exp2(exponent(rng));
    for (const int decimals : {0, 1, 3, 6, 9}) failures += check(value, decimals) ? 0 : 1;
  }
  for (int decimals = 0; decimals <= 9; ++decimals) {
    for (int k = -4000; k <= 4000 && failures < 10; ++k) {
      // k / 2^j: exact halves of the last decimal for j = decimals + 1 and more
      for (const int j : {1, 2, decimals + 1, decimals + 2, 12}) {
        failures += check(k / std::exp2(j), decimals) ? 0 : 1;
        failures += check((k + 0.5) * std::pow(10.0, -decimals), decimals) ? 0 : 1;
      }
    }
    for (const double value : {0.0, -0.0, 1.0, -1.0, 0.5, 2.5, -2.5, 1e-300, -1e-300,
                               4.9e-324, 9007199254740991.0, -9007199254740991.0,
                               9007199254740992.0, 1e17, -1e300, 0.0005, 0.0015, 0.0025,
                               1.0005, 123456.0625}) {
      failures += check(value, decimals) ? 0 : 1;
      failures += check(std::nextafter(value, 1e308), decimals) ? 0 : 1;
      failures += check(std::nextafter(value, -1e308), decimals) ? 0 : 1;
    }
  }
  EXPECT_EQ(failures, 0);
}

TEST(EstimateCsvHeader, AddsTheAnalysisThenTheRecordGroupAfterEveryOptionalGroup) {
  const std::string header = EstimateCsvHeader(true, true, true, true);
  EXPECT_EQ(header.rfind("icao24,t_s,x_m,y_m,z_m,vx_mps,vy_mps,vz_mps,lon_deg,lat_deg,alt_m,"
                         "mu_cv,mu_cj,sigma_vw_x",
                         0),
            0u);
  const std::string tail =
      ",noise_sigma_vel_mps,segment,sigma_x_m,sigma_y_m,sigma_z_m,nis,innov_x_m,innov_y_m,"
      "innov_z_m,innov_vx_mps,innov_vy_mps,innov_vz_mps,callsign,time_utc,grid_origin_lat_deg,"
      "grid_origin_lon_deg,grid_central_meridian_deg";
  ASSERT_GE(header.size(), tail.size());
  EXPECT_EQ(header.substr(header.size() - tail.size()), tail);
  EXPECT_EQ(EstimateCsvHeader(false, false, false, false),
            "t_s,x_m,y_m,z_m,vx_mps,vy_mps,vz_mps,lon_deg,lat_deg,alt_m,mu_cv,mu_cj,segment,"
            "sigma_x_m,sigma_y_m,sigma_z_m,nis,innov_x_m,innov_y_m,innov_z_m,innov_vx_mps,"
            "innov_vy_mps,innov_vz_mps,callsign,time_utc,grid_origin_lat_deg,"
            "grid_origin_lon_deg,grid_central_meridian_deg");
}

TEST(EstimateCsvRecord, CallsignAndUtcTimeOfTheOpenSkySample) {
  // opensky-belevingsvlucht-head.csv, first row: TRA051, lastposupdate 1527699598.707.
  const LoadedTracks loaded =
      LoadTracks(ADSBTRACK_SOURCE_DIR "/data/samples/opensky-belevingsvlucht-head.csv", "auto",
                 LoadOptions());
  ASSERT_EQ(loaded.tracks.size(), 1u);
  const FilterRun run = RunConstant(loaded.tracks[0]);
  std::ostringstream out;
  WriteEstimateCsv(out, {{&loaded.tracks[0], &run, &*loaded.grids[0]}}, true);
  const auto rows = Rows(out.str());
  ASSERT_EQ(rows.size(), loaded.tracks[0].samples.size());
  EXPECT_EQ(rows[0].at("t_s"), "1527699598.707");
  EXPECT_EQ(rows[0].at("time_utc"), "2018-05-30T16:59:58.707Z");
  EXPECT_EQ(rows[1].at("time_utc"), "2018-05-30T17:00:01.798Z");  // lastposupdate .798
  for (const auto& row : rows) EXPECT_EQ(row.at("callsign"), "TRA051");
  // The grid is the file's first fix, written to read back exactly.
  EXPECT_EQ(rows[0].at("grid_origin_lat_deg"), "52.41746520996094");
  EXPECT_EQ(rows[0].at("grid_origin_lon_deg"), "6.055450439453125");
  EXPECT_EQ(rows[0].at("grid_central_meridian_deg"), "6.055450439453125");
}

TEST(EstimateCsvRecord, AnyRowMapsBackToItsLonLatThroughItsRecordedGrid) {
  // Two aircraft 30 deg of longitude apart: the second gets a grid of its own
  // (GridForTrack), and each row's recorded grid takes its x_m, y_m to its lon_deg, lat_deg.
  const std::string csv =
      "time,icao24,lat,lon,velocity,heading,vertrate,callsign,baroaltitude,lastposupdate\n"
      "1000,aaaaaa,48.0,2.0,200,90,0,AFR12,10000,1000\n"
      "1001,aaaaaa,48.0,2.003,200,90,0,,10000,1001\n"
      "1002,aaaaaa,48.0,2.006,200,90,0,AFR12B,10000,1002\n"
      "1000,bbbbbb,40.0,32.0,200,0,0,,9000,1000\n"
      "1001,bbbbbb,40.002,32.0,200,0,0,,9000,1001\n";
  const LoadedTracks loaded = LoadTracksFromText(csv, "two.csv", "auto", LoadOptions());
  ASSERT_EQ(loaded.tracks.size(), 2u);
  const FilterRun run_a = RunConstant(loaded.tracks[0]), run_b = RunConstant(loaded.tracks[1]);
  std::ostringstream out;
  WriteEstimateCsv(out,
                   {{&loaded.tracks[0], &run_a, &*loaded.grids[0]},
                    {&loaded.tracks[1], &run_b, &*loaded.grids[1]}},
                   true);
  const auto rows = Rows(out.str());
  ASSERT_EQ(rows.size(), 5u);
  // The latest known callsign: carried over an empty field, replaced by a new one; none heard.
  EXPECT_EQ(rows[0].at("callsign"), "AFR12");
  EXPECT_EQ(rows[1].at("callsign"), "AFR12");
  EXPECT_EQ(rows[2].at("callsign"), "AFR12B");
  EXPECT_EQ(rows[3].at("callsign"), "");
  EXPECT_EQ(rows[0].at("time_utc"), "1970-01-01T00:16:40.000Z");
  EXPECT_NE(rows[0].at("grid_central_meridian_deg"), rows[3].at("grid_central_meridian_deg"));
  for (const auto& row : rows) {
    const GaussKrugerGrid grid(std::stod(row.at("grid_central_meridian_deg")),
                               {std::stod(row.at("grid_origin_lat_deg")),
                                std::stod(row.at("grid_origin_lon_deg")), 0.0});
    const GeodeticPoint p = grid.ToGeodetic(Eigen::Vector3d(
        std::stod(row.at("x_m")), std::stod(row.at("y_m")), std::stod(row.at("z_m"))));
    EXPECT_NEAR(p.lon_deg, std::stod(row.at("lon_deg")), 2e-8);  // x_m to 1 mm
    EXPECT_NEAR(p.lat_deg, std::stod(row.at("lat_deg")), 2e-8);
  }
}

TEST(EstimateCsvRecord, CartesianInputHasNoCallsignTimeOrGrid) {
  const CartesianTrack track = MakeTrack(5, 7);
  const FilterRun run = RunConstant(track);
  std::ostringstream out;
  WriteEstimateCsv(out, {{&track, &run, nullptr}}, false);
  for (const auto& row : Rows(out.str())) {
    for (const char* name : {"callsign", "time_utc", "grid_origin_lat_deg",
                             "grid_origin_lon_deg", "grid_central_meridian_deg"}) {
      EXPECT_EQ(row.at(name), "") << name;
    }
  }
}

TEST(EstimateCsvSegment, CountsRestartsPerAircraftAcrossItsTracks) {
  CartesianTrack a = MakeTrack(40, 1, "aaaaaa");
  for (size_t k = 20; k < a.samples.size(); ++k) a.samples[k].t_s += 100.0;  // a 101 s gap
  const CartesianTrack b = MakeTrack(10, 2, "bbbbbb");
  CartesianTrack a_later = MakeTrack(10, 3, "aaaaaa");  // the feed's next segment of aaaaaa
  for (CartesianSample& s : a_later.samples) s.t_s += 1000.0;
  const FilterRun run_a = RunConstant(a), run_b = RunConstant(b);
  const FilterRun run_a_later = RunConstant(a_later);
  std::ostringstream out;
  WriteEstimateCsv(out, {{&a, &run_a, nullptr}, {&b, &run_b, nullptr},
                         {&a_later, &run_a_later, nullptr}},
                   true);
  const auto rows = Rows(out.str());
  ASSERT_EQ(rows.size(), 60u);
  for (size_t k = 0; k < 60; ++k) {
    const std::string expected = k < 20 ? "0" : k < 40 ? "1" : k < 50 ? "0" : "2";
    EXPECT_EQ(rows[k].at("segment"), expected) << "row " << k;
  }
  // No prediction on a segment's first row: nis and the innovations are empty there.
  for (size_t k : {0u, 20u, 40u, 50u}) {
    EXPECT_EQ(rows[k].at("nis"), "") << k;
    EXPECT_EQ(rows[k].at("innov_x_m"), "") << k;
    EXPECT_NE(rows[k + 1].at("nis"), "") << k;
  }
}

TEST(EstimateCsvSigma, IsTheSquareRootOfTheFusedPositionVariance) {
  const CartesianTrack track = MakeTrack(30, 4);
  const FilterRun run = RunConstant(track);
  std::ostringstream out;
  WriteEstimateCsv(out, {{&track, &run, nullptr}}, false);
  const auto rows = Rows(out.str());
  ASSERT_EQ(rows.size(), 30u);
  const char* const names[] = {"sigma_x_m", "sigma_y_m", "sigma_z_m"};
  for (size_t k = 0; k < rows.size(); ++k) {
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(std::stod(rows[k].at(names[i])), std::sqrt(run.rows[k].variance(i)), 5e-4);
    }
    EXPECT_NEAR(std::stod(rows[k].at("x_m")), run.rows[k].state(0), 5e-4);
  }
  EXPECT_NEAR(std::stod(rows[0].at("sigma_x_m")), 10.0, 5e-4);  // P0 = R at the first fix
  const FilterRun raw = RunRaw(track);
  std::ostringstream raw_out;
  WriteEstimateCsv(raw_out, {{&track, &raw, nullptr}}, false);
  EXPECT_EQ(Rows(raw_out.str())[3].at("sigma_x_m"), "");
}

// dt = 0 from the first fix o0: both models predict o0 with P- = R, so z = o0,
// S = P- + R = 2 R, and NIS = sum_i (o1_i - o0_i)^2 / (2 r_i^2) whatever the mode weights.
TEST(EstimateRowNis, EqualsTheHandComputedMixtureNisOnATinyCase) {
  ImmParameters p = Parameters();
  p.settings.mu0 = Eigen::Vector2d(0.3, 0.7);
  ConstantNoise provider(p.noise);
  ImmTrackStepper<ConstantNoise> stepper(p.settings, RunOptions());
  CartesianSample s0, s1;
  s0.t_s = s1.t_s = 5.0;
  s0.obs << 100, 200, 300, 10, 20, 1;
  s1.obs << 112, 195, 309, 10.4, 19.1, 1.5;
  EstimateRow r0, r1;
  RunEvents events;
  stepper.Step(s0, &provider, &r0, &events);
  stepper.Step(s1, &provider, &r1, &events);
  EXPECT_TRUE(std::isnan(r0.nis));
  double expected = 0.0;
  for (int i = 0; i < 6; ++i) {
    const double d = s1.obs(i) - s0.obs(i);
    expected += d * d / (2.0 * p.noise.r_sigma(i) * p.noise.r_sigma(i));
    EXPECT_NEAR(r1.innovation(i), d, 1e-12);
  }
  EXPECT_NEAR(r1.nis, expected, 1e-9 * expected);
}

// With one model (mu0 = (1, 0), no switching), the mixture is that model: nis = nis_cv.
TEST(EstimateRowNis, WithOneModelIsThatModelsNis) {
  ImmParameters p = Parameters();
  p.settings.mu0 = Eigen::Vector2d(1.0, 0.0);
  p.settings.trans = Eigen::Matrix2d::Identity();
  const CartesianTrack track = MakeTrack(50, 5);
  ConstantNoise provider(p.noise);
  const FilterRun run = RunImm(track, p.settings, RunOptions(), &provider);
  for (size_t k = 1; k < run.rows.size(); ++k) {
    EXPECT_NEAR(run.rows[k].nis, run.rows[k].nis_cv, 1e-9 * run.rows[k].nis_cv) << k;
  }
}

// On a track the models describe, the mean NIS is its degrees of freedom, 6.
TEST(EstimateRowNis, AveragesSixOnAConsistentTrack) {
  const CartesianTrack track = MakeTrack(4000, 6);
  const FilterRun run = RunConstant(track);
  double sum = 0.0;
  int n = 0;
  for (size_t k = 50; k < run.rows.size(); ++k) {
    sum += run.rows[k].nis;
    ++n;
  }
  EXPECT_NEAR(sum / n, 6.0, 0.4);
}

// --origin=track: each track's x_m, y_m start at its own first fix; lon/lat unchanged.
TEST(LoadTracksGridPerTrack, PutsEachTrackAtItsOwnFirstFix) {
  const std::string sample =
      std::string(ADSBTRACK_SOURCE_DIR) + "/tests/core/io/data/sbs_sample.txt";
  LoadOptions file_options;
  LoadOptions track_options;
  track_options.grid_per_track = true;
  const LoadedTracks file = LoadTracks(sample, "auto", file_options);
  const LoadedTracks own = LoadTracks(sample, "auto", track_options);
  ASSERT_EQ(file.tracks.size(), own.tracks.size());
  ASSERT_GE(own.tracks.size(), 3u);
  double farthest_first_fix_m = 0.0;
  for (size_t i = 0; i < own.tracks.size(); ++i) {
    const Eigen::Vector3d first = own.tracks[i].samples.front().obs.head<3>();
    EXPECT_NEAR(first.head<2>().norm(), 0.0, 1e-6) << i;
    farthest_first_fix_m = std::max(
        farthest_first_fix_m, file.tracks[i].samples.front().obs.head<2>().norm());
    const GeodeticPoint a = file.grids[i]->ToGeodetic(file.tracks[i].samples.back().obs.head<3>());
    const GeodeticPoint b = own.grids[i]->ToGeodetic(own.tracks[i].samples.back().obs.head<3>());
    EXPECT_NEAR(a.lat_deg, b.lat_deg, 1e-9);
    EXPECT_NEAR(a.lon_deg, b.lon_deg, 1e-9);
  }
  EXPECT_GT(farthest_first_fix_m, 1000.0);  // the shared grid puts others kilometres away
}

}  // namespace
}  // namespace adsbtrack
