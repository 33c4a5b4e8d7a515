#include "data/adsb_observation.h"

#include <GeographicLib/Constants.hpp>
#include <GeographicLib/Ellipsoid.hpp>
#include <GeographicLib/TransverseMercator.hpp>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

#include "data/dataset.h"
#include "data/mission.h"

namespace adsbtrack {
namespace {

// Chi-square quantile by Wilson-Hilferty (relative error < 1e-3 for n > 100).
double ChiSquareQuantile(double n, double z) {
  const double a = 2.0 / (9.0 * n);
  return n * std::pow(1.0 - a + z * std::sqrt(a), 3.0);
}
constexpr double kZ99_95 = 3.2905;  // two-sided 99.9 %: quantiles 0.0005 and 0.9995

std::vector<SimulatedRow> SimulateRows(std::uint64_t seed, int flights,
                                       const AdsbNoiseModel& noise) {
  const GaussKrugerGrid grid = DatasetGrid();
  std::vector<SimulatedRow> rows;
  for (int index = 0; index < flights; ++index) {
    const FlightScenario scenario = FlightScenario::FromMission(GenerateMission(seed, index));
    const std::vector<SimulatedRow> flight = ObserveFlight(scenario, grid, noise, seed, index);
    rows.insert(rows.end(), flight.begin(), flight.end());
  }
  return rows;
}

TEST(AdsbObservation, SigmasFollowTheRangeLaw) {
  const AdsbNoiseModel noise = AdsbNoiseModel::Paper();
  EXPECT_DOUBLE_EQ(noise.SigmaHorizontalM(0.0), 3.0);
  EXPECT_DOUBLE_EQ(noise.SigmaHorizontalM(20000.0), 23.0);
  EXPECT_DOUBLE_EQ(noise.SigmaVerticalM(20000.0), 12.0);
  EXPECT_DOUBLE_EQ(noise.SigmaVelocityMps(20000.0), 0.8);
  const GaussKrugerGrid grid = DatasetGrid();
  for (const SimulatedRow& row : SimulateRows(3, 2, noise)) {
    const double r_km = grid.ToGrid({row.message.true_lat_deg, row.message.true_lon_deg, 0.0})
                            .head<2>()
                            .norm() /
                        1000.0;
    ASSERT_NEAR(row.message.noise_sigma_h_m, 3.0 + r_km, 1e-6);
    ASSERT_NEAR(row.message.noise_sigma_v_m, 2.0 + 0.5 * r_km, 1e-6);
    ASSERT_NEAR(row.message.noise_sigma_vel_mps, 0.2 + 0.03 * r_km, 1e-6);
  }
}

// Residuals (observed - truth in the grid, recomputed from the message fields as a reader
// would) divided by sigma(r) are N(0, 1): sum of squares within the chi-square 99.9 %
// interval, in every range bin and for every component.
TEST(AdsbObservation, NoiseStandardDeviationsMatchSigmaOfRangeInRangeBins) {
  const GaussKrugerGrid grid = DatasetGrid();
  const std::vector<SimulatedRow> rows = SimulateRows(1, 12, AdsbNoiseModel::Paper());
  constexpr int kBins = 4;
  const double bin_edges_km[kBins + 1] = {0.0, 8.0, 16.0, 25.0, 45.0};
  std::array<std::array<double, 6>, kBins> sum_z2{};
  std::array<std::array<double, 6>, kBins> sum_e2{};
  std::array<std::array<double, 6>, kBins> sum_sigma2{};
  std::array<int, kBins> count{};
  for (const SimulatedRow& row : rows) {
    const AdsbMessage& m = row.message;
    const Eigen::Vector3d p_obs = grid.ToGrid({m.lat_deg, m.lon_deg, m.alt_m});
    const Eigen::Vector3d p_true = grid.ToGrid({m.true_lat_deg, m.true_lon_deg, m.true_alt_m});
    const Eigen::Vector3d v_obs = grid.VelocityFromSpeedHeadingPitch(
        {m.lat_deg, m.lon_deg, m.alt_m}, m.speed_mps, m.heading_deg, m.pitch_deg);
    const Eigen::Vector3d v_true =
        grid.VelocityFromSpeedHeadingPitch({m.true_lat_deg, m.true_lon_deg, m.true_alt_m},
                                           m.true_speed_mps, m.true_heading_deg,
                                           m.true_pitch_deg);
    const double r_km = p_true.head<2>().norm() / 1000.0;
    int bin = 0;
    while (bin + 1 < kBins && r_km >= bin_edges_km[bin + 1]) ++bin;
    const double sigma[6] = {m.noise_sigma_h_m,     m.noise_sigma_h_m,     m.noise_sigma_v_m,
                             m.noise_sigma_vel_mps, m.noise_sigma_vel_mps, m.noise_sigma_vel_mps};
    const Eigen::Matrix<double, 6, 1> e =
        (Eigen::Matrix<double, 6, 1>() << p_obs - p_true, v_obs - v_true).finished();
    for (int c = 0; c < 6; ++c) {
      sum_z2[bin][c] += (e[c] / sigma[c]) * (e[c] / sigma[c]);
      sum_e2[bin][c] += e[c] * e[c];
      sum_sigma2[bin][c] += sigma[c] * sigma[c];
    }
    ++count[bin];
  }
  const char* names[6] = {"x", "y", "z", "vx", "vy", "vz"};
  for (int bin = 0; bin < kBins; ++bin) {
    ASSERT_GT(count[bin], 500) << "bin " << bin;
    const double n = count[bin];
    for (int c = 0; c < 6; ++c) {
      EXPECT_GT(sum_z2[bin][c], ChiSquareQuantile(n, -kZ99_95)) << names[c] << " bin " << bin;
      EXPECT_LT(sum_z2[bin][c], ChiSquareQuantile(n, kZ99_95)) << names[c] << " bin " << bin;
      // The raw residual spread grows with range as sigma(r) does.
      const double ratio = std::sqrt(sum_e2[bin][c] / sum_sigma2[bin][c]);
      EXPECT_NEAR(ratio, 1.0, 0.1) << names[c] << " bin " << bin;
    }
  }
  // Far-bin residuals are several times the near-bin ones.
  EXPECT_GT(std::sqrt(sum_e2[3][0] / count[3]), 2.5 * std::sqrt(sum_e2[0][0] / count[0]));
}

TEST(AdsbObservation, TrueHeadingIsGridCourseplusMeridianConvergence) {
  // A flight due grid north at the station: the true heading is the convergence gamma,
  // which GeographicLib gives independently (positive east of the central meridian in the
  // northern hemisphere), turned by the two height ratios, and the true speed the grid speed
  // over k and those ratios (core/track/geodesy.h): the aircraft at 300 m flies faster than
  // the point below it.
  const GaussKrugerGrid grid = DatasetGrid();
  const FlightScenario scenario(
      MakeFixedWingState(0.0, 0.0, 300.0, 20.0, 0.0),
      [](double, const FixedWingState&) { return FixedWingCommand{300.0, 20.0, 0.0}; },
      FixedWingGains(), SteadyWind(), 600.0);
  const std::vector<SimulatedRow> rows =
      ObserveFlight(scenario, grid, AdsbNoiseModel::Paper(), 1, 0);
  GeographicLib::TransverseMercator projection(GeographicLib::Constants::WGS84_a(),
                                              GeographicLib::Constants::WGS84_f(), 1.0);
  double x = 0.0, y = 0.0, gamma_deg = 0.0, k = 0.0;
  projection.Forward(kCentralMeridianDeg, rows[0].message.true_lat_deg,
                     rows[0].message.true_lon_deg, x, y, gamma_deg, k);
  EXPECT_GT(gamma_deg, 0.5);
  const double lat_deg = rows[0].message.true_lat_deg, h_m = rows[0].message.true_alt_m;
  const GeographicLib::Ellipsoid& wgs84 = GeographicLib::Ellipsoid::WGS84();
  const double n_m = wgs84.TransverseCurvatureRadius(lat_deg);
  const double m_m = wgs84.MeridionalCurvatureRadius(lat_deg);
  const double gamma_rad = gamma_deg * M_PI / 180.0;
  // Grid (0, 20) rotated back to true east and north, then each over its ratio.
  const double east_mps = 20.0 / k * std::sin(gamma_rad) * (n_m + h_m) / n_m;
  const double north_mps = 20.0 / k * std::cos(gamma_rad) * (m_m + h_m) / m_m;
  EXPECT_NEAR(h_m, 300.0, 1e-9);
  EXPECT_NEAR(rows[0].message.true_heading_deg,
              std::atan2(east_mps, north_mps) * 180.0 / M_PI, 1e-9);
  EXPECT_NEAR(rows[0].message.true_speed_mps, std::hypot(east_mps, north_mps), 1e-9);
  EXPECT_GT(rows[0].message.true_speed_mps, 20.0 / k + 5e-4);  // 20 m/s x 300 / 6.4e6 more
  EXPECT_NEAR(rows[0].message.true_lat_deg, kGroundStationLatDeg, 1e-9);
  EXPECT_NEAR(rows[0].message.true_lon_deg, kGroundStationLonDeg, 1e-9);
  EXPECT_GT(rows[600].message.true_lat_deg, kGroundStationLatDeg + 0.1);
}

TEST(AdsbObservation, HarshPresetDropsJittersQuantisesAndAddsOutliers) {
  const std::vector<SimulatedRow> paper = SimulateRows(2, 8, AdsbNoiseModel::Paper());
  const std::vector<SimulatedRow> harsh = SimulateRows(2, 8, AdsbNoiseModel::Harsh());
  const double n = static_cast<double>(paper.size());
  const double kept = static_cast<double>(harsh.size()) / n;
  const double binomial_sd = std::sqrt(0.02 * 0.98 / n);
  EXPECT_NEAR(kept, 0.98, 4.0 * binomial_sd);
  int outliers = 0;
  double max_jitter_s = 0.0;
  for (size_t i = 0; i < harsh.size(); ++i) {
    const AdsbMessage& m = harsh[i].message;
    const double jitter_s = m.t_s - std::round(m.t_s);
    EXPECT_LE(std::abs(jitter_s), 0.05 + 1e-9);
    max_jitter_s = std::max(max_jitter_s, std::abs(jitter_s));
    const double alt_steps = m.alt_m / (25.0 * kFootM);
    EXPECT_NEAR(alt_steps, std::round(alt_steps), 1e-6);
    const double speed_steps = m.speed_mps / kKnotMps;
    EXPECT_NEAR(speed_steps, std::round(speed_steps), 1e-6);
    if (harsh[i].outlier) {
      ++outliers;
      const double base_sigma_h = 3.0 + harsh[i].true_range_m / 1000.0;
      EXPECT_NEAR(m.noise_sigma_h_m, 10.0 * base_sigma_h, 1e-6);
    }
  }
  EXPECT_GT(max_jitter_s, 0.04);
  EXPECT_NEAR(outliers / n, 0.005, 4.0 * std::sqrt(0.005 * 0.995 / n) + 1.0 / n);
  EXPECT_GT(outliers, 0);
  EXPECT_EQ(harsh.front().message.t_s, 0.0);
  // Paper preset: exact 1 Hz, no outliers, and t_s from 0.
  for (size_t i = 0; i < paper.size(); ++i) ASSERT_FALSE(paper[i].outlier);
  EXPECT_EQ(paper.front().message.t_s, 0.0);
  EXPECT_EQ(paper[1].message.t_s, 1.0);
}

}  // namespace
}  // namespace adsbtrack
