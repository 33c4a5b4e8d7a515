// The IMM modules (core/isa/): each one the CPU runs gives the portable run's estimate to
// rounding, with the same events; the choice follows ADSBTRACK_ISA; a module refuses a
// caller whose object layout differs.
#include <dlfcn.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <string>

#include "core/util/errors.h"
#include "core/isa/imm_dispatch.h"
#include "core/isa/imm_module.h"
#include "core/track/run_imm.h"

namespace adsbtrack::isa {
namespace {

// Irregular intervals (0.2-2.9 s), a 40 s gap (a restart at gap_s = 30), a turn, and 8
// consecutive 2 km outliers (gated: a divergence restart after 5), so that every event
// counter and both restart paths run in the module as well.
CartesianTrack MakeTrack() {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> interval(0.2, 2.9);
  CartesianTrack track;
  Eigen::Vector3d p(1000.0, -2000.0, 500.0), v(30.0, 5.0, 1.0);
  double t = 0.0;
  for (int k = 0; k < 1500; ++k) {
    const double dt = k == 0 ? 0.0 : (k == 700 ? 40.0 : interval(rng));
    t += dt;
    const double turn = (k >= 300 && k < 360) ? 2.0 * M_PI / 180.0 * dt : 0.0;
    v = Eigen::Vector3d(std::cos(turn) * v.x() - std::sin(turn) * v.y(),
                        std::sin(turn) * v.x() + std::cos(turn) * v.y(), v.z());
    p += dt * v;
    CartesianSample s;
    s.t_s = t;
    s.has_truth = true;
    s.truth << p, v;
    for (int i = 0; i < 3; ++i) {
      s.obs(i) = p(i) + 10.0 * normal(rng);
      s.obs(i + 3) = v(i) + 0.5 * normal(rng);
    }
    if (k >= 1000 && k < 1008) {  // another aircraft's messages: gated whole, then a restart
      s.obs.head<3>() += Eigen::Vector3d(2000.0, -1500.0, 1000.0);
      s.obs.tail<3>() += Eigen::Vector3d(300.0, -200.0, 100.0);
    }
    if (k == 1200) s.obs(2) += 2000.0;  // one bad altitude: left out alone (a gross field)
    track.samples.push_back(s);
  }
  return track;
}

ImmSettings AsymmetricSettings() {
  ImmSettings settings;
  settings.trans << 0.9, 0.1, 0.03, 0.97;
  settings.mu0 << 0.8, 0.2;
  settings.gross_field_gate = true;  // the truth-free default's, whose step 2c is checked too
  return settings;
}

NoiseParameters<double> Noise() {
  NoiseParameters<double> noise;
  noise.sigma_vw << 0.5, 0.7, 0.2;
  noise.sigma_jw << 0.05, 0.04, 0.02;
  noise.r_sigma << 10, 12, 8, 0.5, 0.6, 0.4;
  return noise;
}

FilterRun PortableRun(const CartesianTrack& track) {
  ConstantNoise provider(Noise());
  FilterRun run;
  RunImm(track, AsymmetricSettings(), RunOptions(), &provider, &run);
  return run;
}

void ExpectSameToRounding(const FilterRun& expected, const FilterRun& actual) {
  ASSERT_EQ(actual.rows.size(), expected.rows.size());
  EXPECT_EQ(actual.events.reinitialisations, expected.events.reinitialisations);
  EXPECT_EQ(actual.events.divergence_resets, expected.events.divergence_resets);
  EXPECT_EQ(actual.events.gated_messages, expected.events.gated_messages);
  EXPECT_EQ(actual.events.gated_model_updates, expected.events.gated_model_updates);
  EXPECT_EQ(actual.events.failed_updates, expected.events.failed_updates);
  double max_state = 0.0, max_variance = 0.0, max_mu = 0.0, max_nees = 0.0;
  for (size_t k = 0; k < expected.rows.size(); ++k) {
    const EstimateRow& e = expected.rows[k];
    const EstimateRow& a = actual.rows[k];
    ASSERT_EQ(a.t_s, e.t_s) << k;
    ASSERT_EQ(a.reinitialised, e.reinitialised) << k;
    ASSERT_EQ(a.gated, e.gated) << k;
    max_state = std::max(max_state, (a.state - e.state).cwiseAbs().maxCoeff());
    max_variance = std::max(
        max_variance, ((a.variance - e.variance).cwiseQuotient(e.variance)).cwiseAbs().maxCoeff());
    max_mu = std::max(max_mu, (a.mu - e.mu).cwiseAbs().maxCoeff());
    max_nees = std::max(max_nees, std::abs(a.nees - e.nees) / (1.0 + e.nees));
  }
  // Rounding only: positions of ~10^4 m agree to 1e-7 m (the modules give ~1e-11 here).
  EXPECT_LT(max_state, 1e-7);
  EXPECT_LT(max_variance, 1e-9);
  EXPECT_LT(max_mu, 1e-9);
  EXPECT_LT(max_nees, 1e-9);
}

class ScopedIsaVariable {
 public:
  explicit ScopedIsaVariable(const char* value) {
    if (const char* old = std::getenv("ADSBTRACK_ISA")) old_ = old, had_ = true;
    if (value != nullptr) {
      setenv("ADSBTRACK_ISA", value, 1);
    } else {
      unsetenv("ADSBTRACK_ISA");
    }
  }
  ~ScopedIsaVariable() {
    if (had_) {
      setenv("ADSBTRACK_ISA", old_.c_str(), 1);
    } else {
      unsetenv("ADSBTRACK_ISA");
    }
  }

 private:
  std::string old_;
  bool had_ = false;
};

TEST(ImmDispatch, TheEnvironmentChoosesAndAnUnknownValueIsAUsageError) {
  {
    const ScopedIsaVariable unset(nullptr);
    EXPECT_EQ(IsaFromEnvironment(), Isa::kAuto);
  }
  for (const Isa isa : {Isa::kAuto, Isa::kPortable, Isa::kX86_64_V3, Isa::kX86_64_V4}) {
    const ScopedIsaVariable set(IsaName(isa));
    EXPECT_EQ(IsaFromEnvironment(), isa);
  }
  const ScopedIsaVariable bad("avx9");
  try {
    IsaFromEnvironment();
    FAIL() << "no error";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("ADSBTRACK_ISA"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("avx9"), std::string::npos) << e.what();
  }
}

TEST(ImmDispatch, PortableIsTheLibraryRunBitForBit) {
  const CartesianTrack track = MakeTrack();
  const FilterRun expected = PortableRun(track);
  FilterRun run;
  EXPECT_EQ(RunConstantImm(Isa::kPortable, track, AsymmetricSettings(), RunOptions(), Noise(),
                           &run),
            Isa::kPortable);
  ASSERT_EQ(run.rows.size(), expected.rows.size());
  for (size_t k = 0; k < run.rows.size(); ++k) {
    ASSERT_EQ(run.rows[k].state, expected.rows[k].state) << k;
    ASSERT_EQ(run.rows[k].mu, expected.rows[k].mu) << k;
  }
  EXPECT_GE(expected.events.reinitialisations, 1);
  EXPECT_GE(expected.events.divergence_resets, 1);
  EXPECT_GE(expected.events.gated_messages, 5);
  EXPECT_GE(expected.events.rejected_position_components, 1);
}

class EveryModule : public ::testing::TestWithParam<Isa> {};

TEST_P(EveryModule, GivesThePortableEstimateToRoundingAndPublishesEveryRow) {
  const Isa isa = GetParam();
  if (!CpuSupports(isa)) GTEST_SKIP() << "this CPU does not run " << IsaName(isa);
  const CartesianTrack track = MakeTrack();
  const FilterRun expected = PortableRun(track);
  FilterRun run;
  RowProgress progress;
  ASSERT_EQ(RunConstantImm(isa, track, AsymmetricSettings(), RunOptions(), Noise(), &run,
                           &progress),
            isa);
  EXPECT_EQ(progress.WaitFor(track.samples.size()), track.samples.size());
  ExpectSameToRounding(expected, run);
}

TEST_P(EveryModule, RefusesACallerWithAnotherLayout) {
  const Isa isa = GetParam();
  if (!CpuSupports(isa)) GTEST_SKIP() << "this CPU does not run " << IsaName(isa);
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe");
  const std::string path = (exe.parent_path().parent_path() / "lib" /
                            (std::string("libadsbtrack_imm_") + IsaName(isa) + ".so"))
                               .string();
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  ASSERT_NE(handle, nullptr) << dlerror();
  const auto entry =
      reinterpret_cast<AdsbtrackRunConstantImmV1>(dlsym(handle, kRunConstantImmSymbol));
  ASSERT_NE(entry, nullptr);
  const CartesianTrack track = MakeTrack();
  const ImmSettings settings = AsymmetricSettings();
  const RunOptions options;
  const NoiseParameters<double> noise = Noise();
  FilterRun run;
  char error[256] = {0};
  EXPECT_EQ(entry(LayoutFingerprint() + 1, &track, &settings, &options, &noise, &run, nullptr,
                  error, sizeof(error)),
            kModuleLayoutMismatch);
  EXPECT_TRUE(run.rows.empty());
  EXPECT_NE(std::string(error).find("layout"), std::string::npos) << error;
  EXPECT_EQ(entry(LayoutFingerprint(), &track, &settings, &options, &noise, &run, nullptr,
                  error, sizeof(error)),
            0);
  EXPECT_EQ(run.rows.size(), track.samples.size());
}

INSTANTIATE_TEST_SUITE_P(Isas, EveryModule, ::testing::Values(Isa::kX86_64_V3, Isa::kX86_64_V4),
                         [](const ::testing::TestParamInfo<Isa>& param) {
                           return param.param == Isa::kX86_64_V3 ? std::string("v3")
                                                                : std::string("v4");
                         });

TEST(ImmDispatch, AutoRunsTheBestModuleThisCpuRuns) {
  const Isa best = CpuSupports(Isa::kX86_64_V4)   ? Isa::kX86_64_V4
                   : CpuSupports(Isa::kX86_64_V3) ? Isa::kX86_64_V3
                                                  : Isa::kPortable;
  const CartesianTrack track = MakeTrack();
  FilterRun run;
  EXPECT_EQ(RunConstantImm(Isa::kAuto, track, AsymmetricSettings(), RunOptions(), Noise(), &run),
            best);
  ExpectSameToRounding(PortableRun(track), run);
}

}  // namespace
}  // namespace adsbtrack::isa
