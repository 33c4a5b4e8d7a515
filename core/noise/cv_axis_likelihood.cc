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

// log(1 + exp(-d)) for d >= 0: the log-sum-exp's correction. Where the two parts differ by
// more than 40 nats it is below 5e-18 and left out; from 8 nats on, y = exp(-d) <= 3.4e-4 and
// the series y - y^2/2 + y^3/3 is log1p(y) to within y^4/4 <= 3.4e-15 of y (no log1p on the
// common path: most inliers lie 8-20 nats above the outlier part).
double LogOnePlusExpMinus(double d) {
  if (d > 40.0) return 0.0;
  const double y = std::exp(-d);
  if (d >= 8.0) return y * (1.0 - y * (0.5 - y / 3.0));
  return std::log1p(y);
}

// log_inlier_prior = log(1 - eps), log_outlier = log(eps / width).
MixtureTerm Mixture(double innovation, double variance, double log_inlier_prior,
                    double log_outlier) {
  const double log_inlier = LogInlierDensity(innovation, variance, log_inlier_prior);
  const double difference = log_inlier - log_outlier;
  const double high = std::max(log_inlier, log_outlier);
  return {high + LogOnePlusExpMinus(std::fabs(difference)), difference >= 0.0};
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

// What the backward pass reads of one forward step of one axis: the filtered state, the
// interval to the next step (its prediction is recomputed), the observations and whether they
// were fused.
struct AxisStep {
  AxisState filtered;
  double dt_next_s = 0.0;  // the interval to step k + 1 of the same segment; 0 at its end
  double zp = 0.0, zv = 0.0;
  bool position_fused = false;
  bool velocity_fused = false;  // false also when the velocities are not used
  bool velocity_observed = false;  // zv finite and the velocities used: scored
};

// The prediction over dt: x = F x, P = F P F^T + Q (the header's F and Q, q = sigma_a^2).
void Predict(double dt, double q, AxisState* s) {
  s->p += s->v * dt;
  s->p00 += dt * (2.0 * s->p01 + dt * s->p11) + q * dt * dt * dt / 3.0;
  s->p01 += dt * s->p11 + q * dt * dt / 2.0;
  s->p11 += q * dt;
}

// The leave-one-out score of the positions of one axis (the header's LeaveOneOut objective):
// a Rauch-Tung-Striebel pass backwards over each segment of `steps`, then, at each position,
// the density of the fix under its prediction from every other observation. With the smoothed
// p_s, P_s (P_s00 < r_p exactly when the other observations say anything about p_k), deleting
// the scalar observation z_k of noise variance r_p gives
//   e_loo = (z_k - p_s) r_p / (r_p - P_s00),   S_loo = r_p^2 / (r_p - P_s00)
// (the deleted residual; e.g. Cook & Weisberg 1982 for the regression form). A position the
// forward pass did not fuse is predicted by the smoothed state as it is: e = z_k - p_s,
// S = P_s00 + r_p.
void ScoreLeaveOneOut(const std::vector<AxisStep>& steps, double q, double rp2, double rv2,
                      bool score_velocity, double log_inlier_prior, double log_outlier_p,
                      double log_outlier_v, CvAxisPass* pass) {
  AxisState smoothed;
  for (size_t k = steps.size(); k-- > 0;) {
    const AxisStep& step = steps[k];
    if (step.dt_next_s == 0.0) {
      smoothed = step.filtered;
    } else {
      // G = P_f F^T (P_pred)^-1, F = [1, dt; 0, 1]; x_s = x_f + G (x_s' - x_pred'),
      // P_s = P_f + G (P_s' - P_pred') G^T.
      const AxisState& f = step.filtered;
      const double dt = step.dt_next_s;
      AxisState pr = f;
      Predict(dt, q, &pr);
      // P_f F^T = [[p00 + dt p01, p01], [p01 + dt p11, p11]].
      const double a00 = f.p00 + dt * f.p01, a01 = f.p01;
      const double a10 = f.p01 + dt * f.p11, a11 = f.p11;
      const double det = pr.p00 * pr.p11 - pr.p01 * pr.p01;
      const double i00 = pr.p11 / det, i01 = -pr.p01 / det, i11 = pr.p00 / det;
      const double g00 = a00 * i00 + a01 * i01, g01 = a00 * i01 + a01 * i11;
      const double g10 = a10 * i00 + a11 * i01, g11 = a10 * i01 + a11 * i11;
      const double dp = smoothed.p - pr.p, dv = smoothed.v - pr.v;
      const double d00 = smoothed.p00 - pr.p00, d01 = smoothed.p01 - pr.p01,
                   d11 = smoothed.p11 - pr.p11;
      AxisState s;
      s.p = f.p + g00 * dp + g01 * dv;
      s.v = f.v + g10 * dp + g11 * dv;
      // G D G^T, D symmetric.
      const double h00 = g00 * d00 + g01 * d01, h01 = g00 * d01 + g01 * d11;
      const double h10 = g10 * d00 + g11 * d01, h11 = g10 * d01 + g11 * d11;
      s.p00 = f.p00 + h00 * g00 + h01 * g01;
      s.p01 = f.p01 + h00 * g10 + h01 * g11;
      s.p11 = f.p11 + h10 * g10 + h11 * g11;
      smoothed = s;
    }
    // Each component deleted on its own (the other kept): the pseudo-likelihood
    // prod_j f(z_j | all but z_j) of Besag (1975).
    auto score = [&](double z, double mean, double variance, double r2, bool fused,
                     double log_outlier) {
      const double e = z - mean;
      double e_loo = e, s_loo = variance + r2;
      if (fused) {
        const double remaining = r2 - variance;
        // Nothing else informs the component (a one-message segment): nothing to score.
        if (!(remaining > 1e-9 * r2)) return;
        e_loo = e * r2 / remaining;
        s_loo = r2 * r2 / remaining;
      }
      pass->leave_one_out_log_likelihood +=
          Mixture(e_loo, s_loo, log_inlier_prior, log_outlier).log_density;
      ++pass->leave_one_out_scored;
    };
    score(step.zp, smoothed.p, smoothed.p00, rp2, step.position_fused, log_outlier_p);
    if (score_velocity && step.velocity_observed) {
      score(step.zv, smoothed.v, smoothed.p11, rv2, step.velocity_fused, log_outlier_v);
    }
  }
}

}  // namespace

CvAxisPass RunCvAxisFilter(const CartesianTrack& track, const std::vector<int>& axes,
                           const CvAxisNoise& noise, double gap_s, bool leave_one_out) {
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
  // Per axis, what the leave-one-out score's backward pass reads (unused without it); kept
  // per thread, since a fit makes a few hundred passes over the same track.
  thread_local std::vector<AxisStep> steps[3];
  if (leave_one_out) {
    for (size_t i = 0; i < axes.size(); ++i) steps[i].resize(n);
  }
  for (size_t k = 0; k < n; ++k) {
    const double dt = k == 0 ? 0.0 : samples[k].t_s - samples[k - 1].t_s;
    const bool restart = k == 0 || !(dt > 0.0) || dt > gap_s;
    for (size_t i = 0; i < axes.size(); ++i) {
      const int a = axes[i];
      AxisState& s = state[i];
      const double zp = samples[k].obs(a);
      const double zv = samples[k].obs(a + 3);
      // A NaN velocity is unobserved (core/estimation/imm_filter.h): not fused, not scored.
      const bool velocity_observed = std::isfinite(zv);
      bool position_fused = true, velocity_fused = use_velocity && velocity_observed;
      if (restart) {
        // The start is the fusion of [zp, zv] with a flat prior: P = diag(r_p, r_v); without
        // zv, v = 0 with the variance of the widest search bound.
        s = velocity_observed
                ? AxisState{zp, zv, rp2, 0.0, rv2}
                : AxisState{zp, 0.0, rp2, 0.0, kMaxVelocitySigmaMps * kMaxVelocitySigmaMps};
      } else {
        Predict(dt, q, &s);
        if (leave_one_out) steps[i][k - 1].dt_next_s = dt;
        // Position, then velocity (R diagonal: the sequential updates are the joint one).
        ++pass.position_updates;
        position_fused = FuseScalar(0, zp, rp2, log_inlier_prior, log_outlier_p, &s, &pass);
        if (!position_fused) ++pass.position_outliers;
        if (use_velocity && velocity_observed) {
          velocity_fused = FuseScalar(1, zv, rv2, log_inlier_prior, log_outlier_v, &s, &pass);
          if (!velocity_fused) ++pass.velocity_outliers;
        }
      }
      if (leave_one_out) {
        AxisStep& step = steps[i][k];
        step.filtered = s;
        step.dt_next_s = 0.0;  // until step k + 1 continues the segment
        step.zp = zp;
        step.zv = zv;
        step.position_fused = position_fused;
        step.velocity_fused = velocity_fused;
        step.velocity_observed = use_velocity && velocity_observed;
      }
    }
  }
  if (leave_one_out) {
    for (size_t i = 0; i < axes.size(); ++i) {
      ScoreLeaveOneOut(steps[i], q, rp2, rv2, use_velocity, log_inlier_prior, log_outlier_p,
                       log_outlier_v, &pass);
    }
  }
  return pass;
}

namespace {

// The score `objective` names of a pass (the leave-one-out one needs the pass run with it).
double ObjectiveOf(const CvAxisPass& pass, CvFitObjective objective) {
  return objective == CvFitObjective::kLeaveOneOut ? pass.leave_one_out_log_likelihood
                                                   : pass.log_likelihood;
}

// One coordinate-wise golden-section search from `start` (the header's fit); adds its passes
// to *evaluations.
// `coordinates` lists the coordinates searched (0: sigma_p, 1: sigma_v, 2: sigma_a), the others
// kept at `start`'s values.
// `half_width` > 0 limits each coordinate's bracket to +- half_width around its current log
// value (within the bounds); `steps` golden-section steps per coordinate;
// `min_velocity_sigma_mps` the lower bound of sigma_v's bracket.
CvAxisFit SearchFrom(const CartesianTrack& track, const std::vector<int>& axes, double gap_s,
                     CvFitObjective objective, const CvAxisNoise& start,
                     const std::vector<int>& coordinates, int sweeps, int* evaluations,
                     double half_width = 0.0, int steps = kGoldenSteps,
                     double min_velocity_sigma_mps = kMinVelocitySigmaMps) {
  const bool leave_one_out = objective == CvFitObjective::kLeaveOneOut;
  CvAxisFit fit;
  double log_sigma[3] = {std::log(start.position_sigma_m), std::log(start.velocity_sigma_mps),
                         std::log(start.acceleration_sigma)};
  const double lower[3] = {std::log(kMinPositionSigmaM), std::log(min_velocity_sigma_mps),
                           std::log(kMinAccelerationSigma)};
  const double upper[3] = {std::log(kMaxPositionSigmaM), std::log(kMaxVelocitySigmaMps),
                           std::log(kMaxAccelerationSigma)};
  auto noise_of = [](const double (&ls)[3]) {
    return CvAxisNoise{std::exp(ls[0]), std::exp(ls[1]), std::exp(ls[2])};
  };
  // The negative objective at log_sigma with coordinate c set to value.
  auto cost = [&](int c, double value) {
    double trial[3] = {log_sigma[0], log_sigma[1], log_sigma[2]};
    trial[c] = value;
    ++*evaluations;
    return -ObjectiveOf(RunCvAxisFilter(track, axes, noise_of(trial), gap_s, leave_one_out),
                        objective);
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
  fit.pass = RunCvAxisFilter(track, axes, fit.noise, gap_s, true);
  ++*evaluations;
  for (const int c : coordinates) {
    const double tolerance = 0.02 * (upper[c] - lower[c]);
    fit.at_bound[c] = log_sigma[c] - lower[c] < tolerance || upper[c] - log_sigma[c] < tolerance;
  }
  return fit;
}

// The floor of sigma_v for `axes` (the header's kMinPlausible*VelocitySigmaMps).
double VelocitySigmaFloorMps(const std::vector<int>& axes) {
  const bool vertical = axes.size() == 1 && axes[0] == 2;
  return vertical ? kMinPlausibleVerticalVelocitySigmaMps
                  : kMinPlausibleHorizontalVelocitySigmaMps;
}

// `fit` when its sigma_p is at most kMaxPlausiblePositionSigmaM; otherwise sigma_v (from the
// floor of its axes up) and sigma_a searched again from it with sigma_p there (the header
// says why).
CvAxisFit CapPositionSigma(const CartesianTrack& track, const std::vector<int>& axes,
                           double gap_s, CvFitObjective objective, const CvAxisFit& fit,
                           int* evaluations) {
  if (!(fit.noise.position_sigma_m > kMaxPlausiblePositionSigmaM)) return fit;
  const double floor_mps = VelocitySigmaFloorMps(axes);
  CvAxisNoise start = fit.noise;
  start.position_sigma_m = kMaxPlausiblePositionSigmaM;
  start.velocity_sigma_mps = std::max(start.velocity_sigma_mps, floor_mps);
  CvAxisFit capped = SearchFrom(track, axes, gap_s, objective, start, {1, 2}, kFitSweeps,
                                evaluations, 0.0, kGoldenSteps, floor_mps);
  capped.at_bound[0] = true;
  return capped;
}

// `fit` when its sigma_v is at least the floor of its axes; otherwise sigma_v searched again
// from the floor up, sigma_p and sigma_a kept (the header says why).
CvAxisFit FloorVelocitySigma(const CartesianTrack& track, const std::vector<int>& axes,
                             double gap_s, CvFitObjective objective, const CvAxisFit& fit,
                             int* evaluations) {
  const double floor_mps = VelocitySigmaFloorMps(axes);
  if (!(fit.noise.velocity_sigma_mps < floor_mps)) return fit;
  CvAxisNoise start = fit.noise;
  start.velocity_sigma_mps = floor_mps;
  CvAxisFit floored = SearchFrom(track, axes, gap_s, objective, start, {1}, 1,
                                 evaluations, 0.0, kGoldenSteps, floor_mps);
  floored.at_bound[0] = fit.at_bound[0];
  floored.at_bound[2] = fit.at_bound[2];
  return floored;
}

}  // namespace

CvAxisFit FitCvAxisNoise(const CartesianTrack& track, const std::vector<int>& axes,
                         double gap_s, CvFitObjective objective) {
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
  CvAxisNoise anchored =
      SearchFrom(track, axes, gap_s, objective, CvAxisNoise{10.0, no_velocity, 1.0}, {0, 2},
                 kFitSweeps, &evaluations)
          .noise;
  anchored.velocity_sigma_mps = kMaxVelocitySigmaMps;
  fit = SearchFrom(track, axes, gap_s, objective, anchored, {1, 0, 2}, kFitSweeps,
                   &evaluations);
  fit = CapPositionSigma(track, axes, gap_s, objective, fit, &evaluations);
  fit = FloorVelocitySigma(track, axes, gap_s, objective, fit, &evaluations);
  fit.evaluations = evaluations;
  return fit;
}

CvAxisFit RefineCvAxisNoise(const CartesianTrack& track, const std::vector<int>& axes,
                            double gap_s, const CvAxisNoise& from, CvFitObjective objective) {
  int evaluations = 0;
  const double floor_mps = VelocitySigmaFloorMps(axes);
  CvAxisNoise start = from;
  start.velocity_sigma_mps = std::max(start.velocity_sigma_mps, floor_mps);
  CvAxisFit fit = SearchFrom(track, axes, gap_s, objective, start, {1, 0, 2}, 1, &evaluations,
                             kRefineHalfWidth, kRefineSteps, floor_mps);
  fit = CapPositionSigma(track, axes, gap_s, objective, fit, &evaluations);
  fit.evaluations = evaluations;
  return fit;
}

}  // namespace adsbtrack
