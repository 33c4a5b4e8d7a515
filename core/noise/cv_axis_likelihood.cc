#include "core/noise/cv_axis_likelihood.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/estimation/outlier_mixture.h"

namespace adsbtrack {
namespace {

// One axis: state [p, v], covariance [[p00, p01], [p01, p11]] (symmetric, stored once).
struct AxisState {
  double p = 0.0, v = 0.0;
  double p00 = 0.0, p01 = 0.0, p11 = 0.0;
};

// log((1 - eps) N(e; 0, s) + eps / width) and whether the inlier part is the likelier.
struct MixtureTerm {
  double log_density;
  bool inlier;
};

// log_inlier_prior = log(1 - eps), log_outlier = log(eps / width). Where the two parts differ by
// more than 40 nats the smaller changes the sum by less than 5e-18 of it and is left out (no
// exp or log1p on the common path).
MixtureTerm Mixture(double innovation, double variance, double log_inlier_prior,
                    double log_outlier) {
  const double log_inlier = LogInlierDensity(innovation, variance, log_inlier_prior);
  const double difference = log_inlier - log_outlier;
  if (difference > 40.0) return {log_inlier, true};
  if (difference < -40.0) return {log_outlier, false};
  const double high = std::max(log_inlier, log_outlier);
  return {high + std::log1p(std::exp(-std::fabs(difference))), difference >= 0.0};
}

// The sequential update of `s` with one scalar observation z of state component j (0: p,
// 1: v) and noise variance r2: with c = P e_j, S = c_j + r2, K = c / S,
//   x += K e,  P -= K c^T,
// unless the mixture's outlier part is the likelier, when nothing is fused. Scores it in
// *pass and returns whether it was fused.
bool FuseScalar(int j, double z, double r2, double log_inlier_prior, double log_outlier,
                AxisState* s, CvAxisPass* pass) {
  const double c0 = j == 0 ? s->p00 : s->p01;
  const double c1 = j == 0 ? s->p01 : s->p11;
  const double variance = (j == 0 ? c0 : c1) + r2;
  const double e = z - (j == 0 ? s->p : s->v);
  const MixtureTerm term = Mixture(e, variance, log_inlier_prior, log_outlier);
  pass->log_likelihood += term.log_density;
  ++pass->scored_updates;
  if (!term.inlier) return false;
  const double k0 = c0 / variance, k1 = c1 / variance;
  s->p += k0 * e;
  s->v += k1 * e;
  s->p00 -= k0 * c0;
  s->p01 -= k0 * c1;
  s->p11 -= k1 * c1;
  return true;
}

}  // namespace

CvAxisPass RunCvAxisFilter(const CartesianTrack& track, const std::vector<int>& axes,
                           const CvAxisNoise& noise, double gap_s) {
  const auto& samples = track.samples;
  const size_t n = samples.size();
  const double rp2 = noise.position_sigma_m * noise.position_sigma_m;
  // An infinite velocity sigma: the velocities are not used (only the start reads one, with
  // the variance of the widest search bound).
  const bool use_velocity = std::isfinite(noise.velocity_sigma_mps);
  const double rv2 = use_velocity ? noise.velocity_sigma_mps * noise.velocity_sigma_mps
                                  : kMaxVelocitySigmaMps * kMaxVelocitySigmaMps;
  const double q = noise.acceleration_sigma * noise.acceleration_sigma;
  const double log_inlier_prior = std::log1p(-kOutlierProbability);
  const double log_outlier_p = std::log(kOutlierProbability / kPositionOutlierWidthM);
  const double log_outlier_v = std::log(kOutlierProbability / kVelocityOutlierWidthMps);
  CvAxisPass pass;
  AxisState state[3];
  for (size_t k = 0; k < n; ++k) {
    const double dt = k == 0 ? 0.0 : samples[k].t_s - samples[k - 1].t_s;
    const bool restart = k == 0 || !(dt > 0.0) || dt > gap_s;
    for (size_t i = 0; i < axes.size(); ++i) {
      const int a = axes[i];
      AxisState& s = state[i];
      const double zp = samples[k].obs(a);
      const double zv = samples[k].obs(a + 3);
      if (restart) {
        s = {zp, zv, rp2, 0.0, rv2};
        continue;
      }
      // Predict: x = F x, P = F P F^T + Q.
      s.p += s.v * dt;
      s.p00 += dt * (2.0 * s.p01 + dt * s.p11) + q * dt * dt * dt / 3.0;
      s.p01 += dt * s.p11 + q * dt * dt / 2.0;
      s.p11 += q * dt;
      // Position, then velocity (R diagonal: the sequential updates are the joint one).
      ++pass.position_updates;
      if (!FuseScalar(0, zp, rp2, log_inlier_prior, log_outlier_p, &s, &pass)) {
        ++pass.position_outliers;
      }
      if (use_velocity && !FuseScalar(1, zv, rv2, log_inlier_prior, log_outlier_v, &s, &pass)) {
        ++pass.velocity_outliers;
      }
    }
  }
  return pass;
}

namespace {

// One coordinate-wise golden-section search from `start` (the header's fit); adds its passes
// to *evaluations.
// `coordinates` lists the coordinates searched (0: sigma_p, 1: sigma_v, 2: sigma_a), the others
// kept at `start`'s values.
// `half_width` > 0 limits each coordinate's bracket to +- half_width around its current log
// value (within the bounds); `steps` golden-section steps per coordinate.
CvAxisFit SearchFrom(const CartesianTrack& track, const std::vector<int>& axes, double gap_s,
                     const CvAxisNoise& start, const std::vector<int>& coordinates, int sweeps,
                     int* evaluations, double half_width = 0.0, int steps = kGoldenSteps) {
  CvAxisFit fit;
  double log_sigma[3] = {std::log(start.position_sigma_m), std::log(start.velocity_sigma_mps),
                         std::log(start.acceleration_sigma)};
  const double lower[3] = {std::log(kMinPositionSigmaM), std::log(kMinVelocitySigmaMps),
                           std::log(kMinAccelerationSigma)};
  const double upper[3] = {std::log(kMaxPositionSigmaM), std::log(kMaxVelocitySigmaMps),
                           std::log(kMaxAccelerationSigma)};
  auto noise_of = [](const double (&ls)[3]) {
    return CvAxisNoise{std::exp(ls[0]), std::exp(ls[1]), std::exp(ls[2])};
  };
  // The negative log-likelihood at log_sigma with coordinate c set to value.
  auto cost = [&](int c, double value) {
    double trial[3] = {log_sigma[0], log_sigma[1], log_sigma[2]};
    trial[c] = value;
    ++*evaluations;
    return -RunCvAxisFilter(track, axes, noise_of(trial), gap_s).log_likelihood;
  };
  const double golden = 0.5 * (std::sqrt(5.0) - 1.0);  // 0.618...
  for (int sweep = 0; sweep < sweeps; ++sweep) {
    for (const int c : coordinates) {
      // Golden-section search of the cost along coordinate c over [lower, upper]; the current
      // value is kept unless a probe beats it, so no sweep makes the fit worse.
      double a = lower[c], b = upper[c];
      if (half_width > 0.0) {
        a = std::max(a, log_sigma[c] - half_width);
        b = std::min(b, log_sigma[c] + half_width);
      }
      double x1 = b - golden * (b - a), x2 = a + golden * (b - a);
      double f1 = cost(c, x1), f2 = cost(c, x2);
      for (int step = 0; step < steps; ++step) {
        if (f1 <= f2) {
          b = x2;
          x2 = x1;
          f2 = f1;
          x1 = b - golden * (b - a);
          f1 = cost(c, x1);
        } else {
          a = x1;
          x1 = x2;
          f1 = f2;
          x2 = a + golden * (b - a);
          f2 = cost(c, x2);
        }
      }
      const double best = f1 <= f2 ? x1 : x2;
      if (std::min(f1, f2) < cost(c, log_sigma[c])) log_sigma[c] = best;
    }
  }
  fit.noise = noise_of(log_sigma);
  fit.pass = RunCvAxisFilter(track, axes, fit.noise, gap_s);
  ++*evaluations;
  for (const int c : coordinates) {
    const double tolerance = 0.02 * (upper[c] - lower[c]);
    fit.at_bound[c] = log_sigma[c] - lower[c] < tolerance || upper[c] - log_sigma[c] < tolerance;
  }
  return fit;
}

}  // namespace

CvAxisFit FitCvAxisNoise(const CartesianTrack& track, const std::vector<int>& axes,
                         double gap_s) {
  CvAxisFit fit;
  const CvAxisPass start = RunCvAxisFilter(track, axes, fit.noise, gap_s);
  fit.evaluations = 1;
  if (start.scored_updates == 0) {
    fit.pass = start;
    return fit;
  }
  // From the positions alone first (velocities unused while sigma_p and sigma_a are searched),
  // then all three from there, sigma_v first. The positions anchor the fit: a stale or frozen
  // velocity is perfectly predictable, and a search that starts by trusting the velocities can
  // end in the basin where they are exact and the positions kilometres of noise or outliers.
  int evaluations = 1;
  const double no_velocity = std::numeric_limits<double>::infinity();
  CvAxisNoise anchored = SearchFrom(track, axes, gap_s, CvAxisNoise{10.0, no_velocity, 1.0},
                                    {0, 2}, kFitSweeps, &evaluations)
                             .noise;
  anchored.velocity_sigma_mps = kMaxVelocitySigmaMps;
  fit = SearchFrom(track, axes, gap_s, anchored, {1, 0, 2}, kFitSweeps, &evaluations);
  fit.evaluations = evaluations;
  return fit;
}

CvAxisFit RefineCvAxisNoise(const CartesianTrack& track, const std::vector<int>& axes,
                            double gap_s, const CvAxisNoise& from) {
  int evaluations = 0;
  CvAxisFit fit = SearchFrom(track, axes, gap_s, from, {1, 0, 2}, 1, &evaluations,
                             kRefineHalfWidth, kRefineSteps);
  fit.evaluations = evaluations;
  return fit;
}

}  // namespace adsbtrack
