// The oracle's RMSE modules (tuning/isa/): each one the CPU runs gives the portable
// residuals and Jacobian to rounding; the oracle records where it ran and reaches a minimum
// as good as the portable one's on a smooth flight.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "core/isa/isa.h"
#include "tuning/log_sigma.h"
#include "tuning/oracle.h"
#include "tuning/rmse_dispatch.h"
#include "tuning/rmse_objective.h"
#include "tuning/synthetic_track.h"

namespace adsbtrack::isa {
namespace {

CartesianTrack Flight(int steps) {
  SyntheticTrackOptions options;
  options.steps = steps;
  options.gap_before_step = steps / 2;  // a restart inside the pass
  return MakeSyntheticTrack(options);
}

struct Evaluation {
  bool ok = false;
  std::vector<double> residuals;
  std::vector<double> jacobian;
};

Evaluation Evaluate(ceres::CostFunction* cost, const LogSigmaVector& log_sigma, bool jacobian) {
  Evaluation e;
  e.residuals.assign(static_cast<size_t>(cost->num_residuals()), 0.0);
  e.jacobian.assign(e.residuals.size() * kThetaSize, 0.0);
  const double* parameters[] = {log_sigma.data()};
  double* jacobians[] = {e.jacobian.data()};
  e.ok = cost->Evaluate(parameters, e.residuals.data(), jacobian ? jacobians : nullptr);
  return e;
}

double MaxAbs(const std::vector<double>& v) {
  double m = 0.0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

double MaxAbsDifference(const std::vector<double>& a, const std::vector<double>& b) {
  double m = 0.0;
  for (size_t i = 0; i < a.size(); ++i) m = std::max(m, std::abs(a[i] - b[i]));
  return m;
}

class EveryRmseModule : public ::testing::TestWithParam<Isa> {};

TEST_P(EveryRmseModule, GivesThePortableResidualsAndJacobianToRounding) {
  const Isa isa = GetParam();
  if (!CpuSupports(isa)) GTEST_SKIP() << "this CPU does not run " << IsaName(isa);
  ASSERT_EQ(ResolveRmseIsa(isa), isa);
  const CartesianTrack track = Flight(600);
  ImmSettings settings;
  settings.trans << 0.9, 0.1, 0.03, 0.97;
  const double scale = 1.0 / std::sqrt(3.0 * CountTruthRows(track));
  const std::unique_ptr<ceres::CostFunction> portable(
      NewRmseCostFunction(&track, settings, RunOptions(), scale));
  const std::unique_ptr<ceres::CostFunction> module(
      NewRmseCostFunctionOn(isa, &track, settings, RunOptions(), scale));
  ASSERT_EQ(module->num_residuals(), portable->num_residuals());
  ASSERT_EQ(module->parameter_block_sizes(), portable->parameter_block_sizes());
  NoiseParameters<double> noise;
  noise.sigma_vw << 0.5, 0.8, 0.3;
  noise.r_sigma << 14, 16, 21, 1.1, 0.9, 1.4;
  const LogSigmaVector log_sigma = ToLogSigma(noise);
  for (const bool with_jacobian : {false, true}) {
    const Evaluation a = Evaluate(portable.get(), log_sigma, with_jacobian);
    const Evaluation b = Evaluate(module.get(), log_sigma, with_jacobian);
    ASSERT_TRUE(a.ok);
    ASSERT_TRUE(b.ok);
    EXPECT_LT(MaxAbsDifference(a.residuals, b.residuals), 1e-10 * MaxAbs(a.residuals));
    if (with_jacobian) {
      EXPECT_GT(MaxAbs(a.jacobian), 0.0);
      EXPECT_LT(MaxAbsDifference(a.jacobian, b.jacobian), 1e-8 * MaxAbs(a.jacobian));
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Isas, EveryRmseModule,
                         ::testing::Values(Isa::kX86_64_V3, Isa::kX86_64_V4),
                         [](const ::testing::TestParamInfo<Isa>& param) {
                           return param.param == Isa::kX86_64_V3 ? std::string("v3")
                                                                : std::string("v4");
                         });

TEST(RmseDispatch, AutoResolvesToTheBestModuleThisCpuRuns) {
  const Isa best = CpuSupports(Isa::kX86_64_V4)   ? Isa::kX86_64_V4
                   : CpuSupports(Isa::kX86_64_V3) ? Isa::kX86_64_V3
                                                  : Isa::kPortable;
  EXPECT_EQ(ResolveRmseIsa(Isa::kAuto), best);
  EXPECT_EQ(ResolveRmseIsa(Isa::kPortable), Isa::kPortable);
}

// The same small oracle design on the portable code and on the best module: the module
// ran (the record says so) and its minimum is no worse than the portable one's by more
// than 0.5 %. The two differ in their last bits (FMA, summation order), so the multi-start
// may follow another path: on the AVX-512 module it reaches another point of the same flat
// minimum (within 0.5 %), on the AVX2 module a lower basin (4.672 against 4.733 m). A module
// that broke the Jet pass would end far above.
TEST(RmseDispatch, OracleOnTheBestModuleReachesThePortableMinimum) {
  const std::vector<CartesianTrack> tracks = {Flight(200)};
  TuneOptions options;
  options.starts = 1;
  options.threads = 1;
  options.polish_max_iterations = 100;
  options.perturbation_rounds = 0;
  options.progress = false;
  const TuneResult portable = TuneOracle(tracks, ImmParameters(), options);
  options.isa = Isa::kAuto;
  const TuneResult best = TuneOracle(tracks, ImmParameters(), options);
  EXPECT_EQ(portable.isa, "portable");
  EXPECT_EQ(best.isa, IsaName(ResolveRmseIsa(Isa::kAuto)));
  EXPECT_LT(best.rmse_after_m, best.rmse_before_m);
  EXPECT_LE(best.rmse_after_m, portable.rmse_after_m * (1.0 + 5e-3));
}

}  // namespace
}  // namespace adsbtrack::isa
