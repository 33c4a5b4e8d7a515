// IMM behaviour: transition-matrix orientation, embedding pair, numerical robustness.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "core/estimation/imm_filter.h"
#include "core/estimation/model_embedding.h"

#include <limits>

namespace adsbtrack {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

NoiseParameters<double> TestNoise() {
  NoiseParameters<double> noise;
  noise.sigma_vw << 0.5, 0.6, 0.2;
  noise.sigma_jw << 0.05, 0.04, 0.02;
  noise.r_sigma << 8.0, 9.0, 5.0, 0.7, 0.8, 0.4;
  return noise;
}

// Starts `filter` at `*o` flying 20 m/s along x (o(3) set; o(0) is 0 there) and steps it
// `steps` times, 1 s apart, on fixes 20 m further along each time; `*o` ends as the last.
void FlyAlongX(ImmFilter<double>* filter, const NoiseParameters<double>& noise, int steps,
               ObsVector<double>* o) {
  (*o)(3) = 20.0;
  filter->Initialize(*o, noise);
  for (int k = 1; k <= steps; ++k) {
    (*o)(0) = 20.0 * k;
    filter->Step(1.0, *o, noise);
  }
}

TEST(ModelEmbedding, EmbedThenTruncateIsIdentityAndPadsWithZeros) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> normal;
  CvState<double> x_cv;
  CvCovariance<double> root;
  for (int i = 0; i < 6; ++i) {
    x_cv(i) = normal(rng);
    for (int j = 0; j < 6; ++j) root(i, j) = normal(rng);
  }
  const CvCovariance<double> p_cv = root * root.transpose();
  CjState<double> x_cj;
  CjCovariance<double> p_cj;
  EmbedCvInCj(x_cv, p_cv, &x_cj, &p_cj);
  EXPECT_TRUE(x_cj.tail<6>().isZero(0.0));
  EXPECT_TRUE(p_cj.bottomRows<6>().isZero(0.0));
  EXPECT_TRUE(p_cj.rightCols<6>().isZero(0.0));
  CvState<double> x_back;
  CvCovariance<double> p_back;
  TruncateCjToCv(x_cj, p_cj, &x_back, &p_back);
  EXPECT_EQ(x_back, x_cv);
  EXPECT_EQ(p_back, p_cv);
}

// With trans = [[0.9, 0.1], [0.3, 0.7]] and mu0 = [0.2, 0.8] the predicted mode
// probabilities are cbar = mu0^T trans = [0.42, 0.58]; the transposed reading would give
// [0.26, 0.74]. After the update mu_j = cbar_j L_j / sum_l cbar_l L_l.
TEST(ImmFilter, ModeProbabilitiesFollowRowStochasticTransition) {
  ImmSettings settings;
  settings.trans << 0.9, 0.1, 0.3, 0.7;
  settings.mu0 << 0.2, 0.8;
  ImmFilter<double> filter(settings);
  const NoiseParameters<double> noise = TestNoise();
  ObsVector<double> o0;
  o0 << 100.0, -50.0, 300.0, 20.0, 5.0, -1.0;
  filter.Initialize(o0, noise);
  EXPECT_NEAR(filter.mode_probabilities()(0), 0.2, 1e-15);
  ObsVector<double> o1;
  o1 << 121.0, -44.0, 299.0, 21.0, 5.5, -1.2;
  const ImmStepInfo<double> info = filter.Step(1.0, o1, noise);
  ASSERT_TRUE(info.ok);
  const double l_cv = std::exp(info.log_likelihood[0]);
  const double l_cj = std::exp(info.log_likelihood[1]);
  const double cbar_cv = 0.2 * 0.9 + 0.8 * 0.3;
  const double cbar_cj = 0.2 * 0.1 + 0.8 * 0.7;
  const double expected_cv = cbar_cv * l_cv / (cbar_cv * l_cv + cbar_cj * l_cj);
  EXPECT_NEAR(filter.mode_probabilities()(0), expected_cv, 1e-12);
  EXPECT_NEAR(filter.mode_probabilities().sum(), 1.0, 1e-12);
  // The transposed convention gives a measurably different answer.
  const double transposed_cv = 0.26 * l_cv / (0.26 * l_cv + 0.74 * l_cj);
  EXPECT_GT(std::fabs(expected_cv - transposed_cv), 1e-3);
}

// Hand-computed first step: both models start from o0, so mixing leaves CV untouched and
// the CV predicted innovation covariance is S = diag(r^2) + [F P F^T + Q]_(6x6).
TEST(ImmFilter, FirstStepCvLikelihoodMatchesHandComputation) {
  ImmSettings settings;
  settings.trans << 0.8, 0.2, 0.4, 0.6;
  ImmFilter<double> filter(settings);
  const NoiseParameters<double> noise = TestNoise();
  ObsVector<double> o0 = ObsVector<double>::Zero();
  ObsVector<double> o1;
  o1 << 3.0, -2.0, 1.0, 0.5, -0.25, 0.1;
  filter.Initialize(o0, noise);
  const double dt = 2.0;
  const ImmStepInfo<double> info = filter.Step(dt, o1, noise);
  double expected_ll = 0.0;
  for (int axis = 0; axis < 3; ++axis) {
    const double rp = noise.r_sigma(axis) * noise.r_sigma(axis);
    const double rv = noise.r_sigma(axis + 3) * noise.r_sigma(axis + 3);
    const double q = noise.sigma_vw(axis) * noise.sigma_vw(axis);
    // P- = F diag(rp, rv) F^T + q [dt^3/3 dt^2/2; dt^2/2 dt] with F = [1 dt; 0 1].
    const double p00 = rp + dt * dt * rv + q * dt * dt * dt / 3.0;
    const double p01 = dt * rv + q * dt * dt / 2.0;
    const double p11 = rv + q * dt;
    Eigen::Matrix2d s;
    s << p00 + rp, p01, p01, p11 + rv;
    const Eigen::Vector2d y(o1(axis), o1(axis + 3));
    expected_ll += -0.5 * (y.dot(s.inverse() * y) + std::log(s.determinant()) +
                           2.0 * std::log(2.0 * M_PI));
  }
  EXPECT_NEAR(info.log_likelihood[kCvModel], expected_ll, 1e-10);
}

TEST(ImmFilter, HugeInnovationLeavesFiniteModeProbabilities) {
  ImmSettings settings;
  settings.gate_nis = 0.0;  // no gate: the update is applied and mu must survive it
  ImmFilter<double> filter(settings);
  const NoiseParameters<double> noise = TestNoise();
  ObsVector<double> o = ObsVector<double>::Zero();
  filter.Initialize(o, noise);
  for (int k = 1; k < 5; ++k) filter.Step(1.0, o, noise);
  // 10^4 sigma of the position observation noise on every axis.
  ObsVector<double> outlier = o;
  outlier.head<3>() = 1e4 * noise.r_sigma.head<3>();
  const ImmStepInfo<double> info = filter.Step(1.0, outlier, noise);
  EXPECT_TRUE(info.ok);
  EXPECT_LT(info.log_likelihood[0], -1e6);  // exp() of this underflows to 0 in both models
  EXPECT_LT(info.log_likelihood[1], -1e6);
  const Eigen::Vector2d mu = filter.mode_probabilities();
  EXPECT_TRUE(mu.allFinite());
  EXPECT_NEAR(mu.sum(), 1.0, 1e-12);
  EXPECT_TRUE(filter.state().allFinite());
  // And the filter goes on.
  filter.Step(1.0, o, noise);
  EXPECT_TRUE(filter.mode_probabilities().allFinite());
}

TEST(ImmFilter, MillionStepsStayFiniteWithSymmetricPositiveDefiniteCovariances) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> interval(0.2, 3.0);
  ImmFilter<double> filter;
  const NoiseParameters<double> noise = TestNoise();
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  Eigen::Vector3d v(25.0, 0.0, 1.0);
  auto observe = [&]() {
    ObsVector<double> o;
    for (int i = 0; i < 3; ++i) {
      o(i) = p(i) + noise.r_sigma(i) * normal(rng);
      o(i + 3) = v(i) + noise.r_sigma(i + 3) * normal(rng);
    }
    return o;
  };
  filter.Initialize(observe(), noise);
  double t_s = 0.0;
  for (int k = 1; k <= 1000000; ++k) {
    const double dt = interval(rng);
    t_s += dt;
    // A slow turn keeps both models busy.
    v = Eigen::AngleAxisd(0.01 * dt * std::sin(t_s / 500.0), Eigen::Vector3d::UnitZ()) * v;
    p += v * dt;
    filter.Step(dt, observe(), noise);
    if (k % 100000 == 0) {
      for (const auto* cov : {&filter.cj_covariance()}) {
        EXPECT_TRUE(cov->allFinite());
        EXPECT_TRUE(cov->isApprox(cov->transpose(), 1e-12));
        EXPECT_EQ(Eigen::LLT<CjCovariance<double>>(*cov).info(), Eigen::Success) << k;
      }
      EXPECT_TRUE(filter.cv_covariance().isApprox(filter.cv_covariance().transpose(), 1e-12));
      EXPECT_EQ(Eigen::LLT<CvCovariance<double>>(filter.cv_covariance()).info(), Eigen::Success);
      EXPECT_EQ(Eigen::LLT<CjCovariance<double>>(filter.covariance()).info(), Eigen::Success);
      EXPECT_TRUE(filter.state().allFinite());
      EXPECT_NEAR(filter.mode_probabilities().sum(), 1.0, 1e-12);
      EXPECT_LT((filter.state().head<3>() - p).norm(), 100.0);
    }
  }
}

TEST(ImmFilter, GatedOutlierLeavesThePredictionAndPredictedModes) {
  ImmSettings settings;
  settings.trans << 0.9, 0.1, 0.3, 0.7;
  ImmFilter<double> filter(settings);
  const NoiseParameters<double> noise = TestNoise();
  ObsVector<double> o = ObsVector<double>::Zero();
  FlyAlongX(&filter, noise, 10, &o);
  const Eigen::Vector2d mu_before = filter.mode_probabilities();
  ObsVector<double> outlier = o;
  outlier(0) += 20.0;
  outlier(1) += 2000.0;  // 2 km off
  const ImmStepInfo<double> info = filter.Step(1.0, outlier, noise);
  EXPECT_TRUE(info.all_gated());
  EXPECT_NEAR(filter.state()(1), 0.0, 1.0);  // the estimate ignored the jump
  const Eigen::Vector2d cbar(mu_before(0) * 0.9 + mu_before(1) * 0.3,
                             mu_before(0) * 0.1 + mu_before(1) * 0.7);
  EXPECT_NEAR(filter.mode_probabilities()(0), cbar(0), 1e-12);
}

// The per-component outlier test (ImmSettings::outlier_probability): a velocity 10 m/s off
// is left out while the position of the same message is fused; the same component is fused
// at the next message (a run of outliers is the filter's error, not the data's); with the
// test off the bad velocity is fused and drags the estimate.
TEST(ImmFilter, AnOutlierComponentIsLeftOutAndTheOthersFused) {
  const NoiseParameters<double> noise = TestNoise();
  auto run = [&](double outlier_probability, ImmStepInfo<double>* bad_step,
                 ImmStepInfo<double>* next_step) {
    ImmSettings settings;
    settings.outlier_probability = outlier_probability;
    ImmFilter<double> filter(settings);
    ObsVector<double> o = ObsVector<double>::Zero();
    FlyAlongX(&filter, noise, 20, &o);
    ObsVector<double> bad = o;
    bad(0) += 20.0;
    bad(4) = 10.0;  // vy: 10 m/s where the aircraft flies along x (below the NIS gate)
    *bad_step = filter.Step(1.0, bad, noise);
    const double vy_after = filter.state()(4);
    const double x_after = filter.state()(0);
    EXPECT_NEAR(x_after, bad(0), 3.0);  // the position was fused either way
    *next_step = filter.Step(1.0, bad, noise);
    return vy_after;
  };
  ImmStepInfo<double> bad_step, next_step;
  const double vy_tested = run(0.01, &bad_step, &next_step);
  EXPECT_EQ(bad_step.rejected_components, 1u << 4);
  EXPECT_FALSE(bad_step.all_gated());
  EXPECT_EQ(next_step.rejected_components & (1u << 4), 0u);
  EXPECT_NEAR(vy_tested, 0.0, 0.5);
  const double vy_fused = run(0.0, &bad_step, &next_step);
  EXPECT_EQ(bad_step.rejected_components, 0u);
  EXPECT_GT(vy_fused, 2.0);
}

// The gross-field gate (step 2c): a message whose geometric altitude is 20 km off (a bad
// altitude source; calfire a50e83) has its altitude left out and its horizontal fix and
// velocity fused, where the whole-message gate threw all of it away. The same altitude at
// the next message is not left out again (the run rule): that message is gated whole.
TEST(ImmFilter, AGrossAltitudeIsLeftOutAndTheHorizontalFixFused) {
  const NoiseParameters<double> noise = TestNoise();
  ImmSettings settings;
  settings.gross_field_gate = true;
  ImmFilter<double> filter(settings);
  ObsVector<double> o = ObsVector<double>::Zero();
  o(2) = 1000.0;
  FlyAlongX(&filter, noise, 10, &o);
  ImmFilter<double> good_altitude = filter;
  ObsVector<double> fix = o;
  fix(0) += 20.0;
  fix(1) = 25.0;  // 25 m off the predicted track: consistent with it
  ObsVector<double> bad = fix;
  bad(2) = 21000.0;  // 20 km above the track
  const ImmStepInfo<double> info = filter.Step(1.0, bad, noise);
  EXPECT_EQ(info.gross_components, 1u << 2);
  EXPECT_EQ(info.rejected_components, 1u << 2);
  EXPECT_FALSE(info.all_gated());
  EXPECT_TRUE(info.partly_gated());
  EXPECT_NEAR(filter.state()(2), 1000.0, 1.0);  // the altitude was not fused
  // The horizontal fix was, as in the same message with a good altitude (the axes are
  // independent; only the mode probabilities, whose likelihoods lose the altitude term,
  // differ).
  good_altitude.Step(1.0, fix, noise);
  EXPECT_GT(good_altitude.state()(1), 2.0);
  EXPECT_NEAR(filter.state()(1), good_altitude.state()(1), 0.5);
  EXPECT_NEAR(filter.state()(0), good_altitude.state()(0), 0.5);
  bad(0) += 20.0;
  const ImmStepInfo<double> next = filter.Step(1.0, bad, noise);
  EXPECT_EQ(next.gross_components, 0u);
  EXPECT_TRUE(next.all_gated());
  EXPECT_NEAR(filter.state()(2), 1000.0, 1.0);
  // A gross altitude in a message whose other components are all ten sigma off (a burst of
  // noise): the rest is not consistent with the model either, and the message is gated whole.
  ImmFilter<double> burst = good_altitude;
  ObsVector<double> noisy = fix;
  noisy(0) += 20.0 + 10.0 * noise.r_sigma(0);
  noisy(1) += 10.0 * noise.r_sigma(1);
  noisy(2) = 21000.0;
  noisy.tail<3>() += 10.0 * noise.r_sigma.tail<3>();
  const double x_predicted = burst.state()(0) + burst.state()(3);
  const ImmStepInfo<double> gated = burst.Step(1.0, noisy, noise);
  EXPECT_EQ(gated.gross_components, 1u << 2);
  EXPECT_TRUE(gated.all_gated());
  EXPECT_NEAR(burst.state()(0), x_predicted, 1.0);
  // Off (ImmSettings' default, the paper's filter): the whole message is gated.
  ImmFilter<double> off;
  ObsVector<double> start = ObsVector<double>::Zero();
  start(2) = 1000.0;
  FlyAlongX(&off, noise, 10, &start);
  const ImmStepInfo<double> whole = off.Step(1.0, bad, noise);
  EXPECT_TRUE(whole.all_gated());
  EXPECT_EQ(whole.gross_components, 0u);
}

// With the gross-field gate, a horizontal fix inconsistent with the track (beyond the
// chi-square 99.9 % point of 2 components once a 1-s stamp error along the track is
// forgiven) is flagged: fused, but partly gated, so that it does not confirm a tentative
// track. Flying 20 m/s along x with R 8-9 m, a fix 45 m ahead is 25 m beyond one second's
// motion and consistent; the same 45 m across the track is not.
TEST(ImmFilter, AFixInconsistentWithTheTrackIsFlaggedButAStampErrorIsForgiven) {
  const NoiseParameters<double> noise = TestNoise();
  ImmSettings settings;
  settings.gross_field_gate = true;
  ImmFilter<double> filter(settings);
  ObsVector<double> o = ObsVector<double>::Zero();
  FlyAlongX(&filter, noise, 10, &o);
  const auto step = [&](const ImmFilter<double>& from, double ahead_m, double across_m) {
    ImmFilter<double> copy = from;
    ObsVector<double> fix = o;
    fix(0) += 20.0 + ahead_m;
    fix(1) = across_m;
    return copy.Step(1.0, fix, noise);
  };
  EXPECT_FALSE(step(filter, 0.0, 0.0).fix_inconsistent);
  const ImmStepInfo<double> ahead = step(filter, 45.0, 0.0);
  EXPECT_FALSE(ahead.fix_inconsistent);
  EXPECT_FALSE(ahead.partly_gated());
  const ImmStepInfo<double> across = step(filter, 0.0, 45.0);
  EXPECT_TRUE(across.fix_inconsistent);
  EXPECT_TRUE(across.partly_gated());
  EXPECT_FALSE(across.all_gated());  // fused, not gated
  EXPECT_EQ(across.rejected_components, 0u);
  // Beyond the forgiven second along the track: 90 m ahead is 70 m more than 20 m/s x 1 s.
  EXPECT_TRUE(step(filter, 90.0, 0.0).fix_inconsistent);
  // Off (the paper's filter): never flagged.
  ImmFilter<double> off;
  ObsVector<double> start = ObsVector<double>::Zero();
  FlyAlongX(&off, noise, 10, &start);
  EXPECT_FALSE(step(off, 0.0, 45.0).fix_inconsistent);
  EXPECT_FALSE(step(off, 0.0, 45.0).partly_gated());
}

TEST(ImmFilter, ZeroIntervalStepIsAPureUpdate) {
  ImmFilter<double> filter;
  const NoiseParameters<double> noise = TestNoise();
  ObsVector<double> o = ObsVector<double>::Zero();
  filter.Initialize(o, noise);
  ObsVector<double> o2 = o;
  o2(0) = 10.0;
  filter.Step(0.0, o2, noise);
  // Two equal-variance position measurements average: x = 5 in both models.
  EXPECT_NEAR(filter.state()(0), 5.0, 1e-9);
}


// A message without a velocity (NaN components) is a position fix: the track starts with
// velocity 0 and sigma kUnobservedVelocitySigmaMps, and a step's log-likelihood is the density
// of the three positions alone. With mu0 = (1, 0) and no switching, the CV model is the IMM,
// so log L_cv = log N(o_p - z_p; 0, S_pp) with the predictive moments Step reports.
TEST(ImmFilter, AMessageWithoutVelocityIsScoredOnItsPositionsAlone) {
  ImmSettings settings;
  settings.trans.setIdentity();
  settings.mu0 << 1.0, 0.0;
  ImmFilter<double> filter(settings);
  const NoiseParameters<double> noise = TestNoise();
  ObsVector<double> o;
  o << 100.0, -50.0, 300.0, kNaN, kNaN, kNaN;
  filter.Initialize(o, noise);
  EXPECT_EQ(filter.state().segment<3>(3), Eigen::Vector3d::Zero());
  EXPECT_NEAR(std::sqrt(filter.position_velocity_variance()(3)), kUnobservedVelocitySigmaMps,
              1e-9);
  o << 118.0, -44.0, 301.0, kNaN, kNaN, -0.5;  // the vertical rate alone observed
  ImmPredictedObservation<double> predicted;
  const ImmStepInfo<double> info = filter.Step(1.0, o, noise, &predicted);
  ASSERT_TRUE(info.ok);
  EXPECT_EQ(info.unobserved_components, (1u << 3) | (1u << 4));
  EXPECT_EQ(info.rejected_components, 0u);
  // The observed components' block: x, y, z and vz.
  const int observed[4] = {0, 1, 2, 5};
  Eigen::Matrix4d s;
  Eigen::Vector4d y;
  for (int i = 0; i < 4; ++i) {
    y(i) = o(observed[i]) - predicted.z(observed[i]);
    for (int j = 0; j < 4; ++j) s(i, j) = predicted.s(observed[i], observed[j]);
  }
  const Eigen::LLT<Eigen::Matrix4d> llt(s);
  const double log_det = 2.0 * llt.matrixL().toDenseMatrix().diagonal().array().log().sum();
  const double expected =
      -0.5 * (llt.matrixL().solve(y).squaredNorm() + log_det + 4.0 * kLog2Pi);
  EXPECT_NEAR(info.log_likelihood[kCvModel], expected, 1e-6 * std::fabs(expected));
  EXPECT_TRUE(filter.state().allFinite());
}

// Positions alone still give the velocity: a target at constant velocity, its fixes 5 s
// apart without any reported velocity.
TEST(ImmFilter, PositionFixesAloneGiveTheVelocity) {
  ImmFilter<double> filter;
  NoiseParameters<double> noise = TestNoise();
  const Eigen::Vector3d v_mps(80.0, -30.0, 2.0);
  std::mt19937_64 rng(11);
  std::normal_distribution<double> normal;
  for (int k = 0; k < 40; ++k) {
    ObsVector<double> o;
    o.head<3>() = 5.0 * k * v_mps + Eigen::Vector3d(8.0 * normal(rng), 9.0 * normal(rng),
                                                   5.0 * normal(rng));
    o.tail<3>().setConstant(kNaN);
    if (k == 0) {
      filter.Initialize(o, noise);
    } else {
      filter.Step(5.0, o, noise);
    }
  }
  EXPECT_LT((filter.state().segment<3>(3) - v_mps).norm(), 3.0);
}

}  // namespace
}  // namespace adsbtrack
