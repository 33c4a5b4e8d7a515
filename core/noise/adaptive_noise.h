// Non-learned adaptive baseline: observation noise estimated online by residual-based
// covariance matching (Mohamed & Schwarz, "Adaptive Kalman filtering for INS/GPS",
// J. Geodesy 73, 1999, eq. 29; the diagonal, windowed form of Mehra's 1972 matching).
//
// With the post-update residual eps_k = o_k - H x_hat_k (fused estimate) and the fused
// covariance P_k of a filter run with the base (empirical) parameters,
// E[eps eps^T] = R - H P_k H^T, so over the last W messages
//   r_sigma_i^2 = mean_W(eps_i^2) + P_k(i, i),            i = x, y, z, vx, vy, vz,
// which is positive by construction. Q stays at the base values.
//
// The residuals come from a reference IMM-KF that this provider runs alongside with the
// base parameters, not from the filter whose R it sets. Matching on the adapted filter's own
// residuals is a feedback loop: a manoeuvre's lag shows as residual, R grows, the filter trusts the
// observations less and lags more, until R sits at its clamp (docs/design.md, "Evidence: tuning and
// speed").
// Each residual component also enters winsorised at c = 3 base sigmas (|eps_i| <= 3 r_i;
// Huber's clipping, Huber & Ronchetti, "Robust Statistics", 2009, 4.5), so that one outlier
// the chi-square gate lets through raises the windowed variance by at most
// (c^2 - 1) / W = 40 % of r_i^2. The price: a noise far above the base is under-estimated
// (at 2 base sigmas by 12 %, and no estimate much exceeds c base sigmas). Clipping at c of the
// sigma in force instead compounds from window to window (docs/design.md, "Evidence: tuning and
// speed"). Until W residuals exist the base r_sigma is used; estimates are clamped to [base / 10,
// base * 10]. Window W = 20 messages (20 s at 1 Hz: long enough for a 6-component variance to
// settle, short against the range-dependent change of the noise over a flight). Provider concept:
// core/track/run_imm.h.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <deque>

#include "core/estimation/imm_filter.h"
#include "core/estimation/noise_parameters.h"
#include "core/track/run_imm.h"

namespace adsbtrack {

class AdaptiveObservationNoise {
 public:
  static constexpr bool kReportsSigmas = true;
  static constexpr int kDefaultWindow = 20;
  static constexpr double kClipSigmas = 3.0;  // winsorising bound c, in base sigmas

  // `settings` are those of the adapted filter (gate, transition matrix, initial P), used
  // unchanged by the reference filter.
  AdaptiveObservationNoise(const NoiseParameters<double>& base, const ImmSettings& settings,
                           int window = kDefaultWindow)
      : base_(base), current_(base), window_(window), reference_(settings) {}

  const NoiseParameters<double>& NoiseFor(size_t, const CartesianSample&) const {
    return current_;
  }

  // Advances the reference filter with `sample` (it restarts exactly where the adapted one
  // does: Reset() precedes a restart) and updates the sigma for the next message.
  void Observe(size_t, const CartesianSample& sample, const ImmFilter<double>&) {
    if (!reference_started_) {
      reference_.Initialize(sample.obs, base_);
      reference_started_ = true;
    } else {
      reference_.Step(sample.t_s - last_t_s_, sample.obs, base_);
    }
    last_t_s_ = sample.t_s;
    const Vector6d limit = kClipSigmas * base_.r_sigma;
    const Vector6d residual =
        (sample.obs - reference_.state().head<6>()).cwiseMax(-limit).cwiseMin(limit);
    Vector6d squared = residual.cwiseProduct(residual);
    // An unobserved (NaN) component says nothing: its square is the base variance.
    for (int i = 0; i < 6; ++i) {
      if (!std::isfinite(sample.obs(i))) squared(i) = base_.r_sigma(i) * base_.r_sigma(i);
    }
    squares_.push_back(squared);
    sum_squares_ += squared;
    if (static_cast<int>(squares_.size()) > window_) {
      sum_squares_ -= squares_.front();
      squares_.pop_front();
    }
    if (static_cast<int>(squares_.size()) < window_) return;
    const Vector6d variance = sum_squares_ / static_cast<double>(window_) +
                              reference_.position_velocity_variance();
    for (int i = 0; i < 6; ++i) {
      const double sigma = std::sqrt(std::max(variance(i), 0.0));
      current_.r_sigma(i) =
          std::min(std::max(sigma, base_.r_sigma(i) / 10.0), base_.r_sigma(i) * 10.0);
    }
  }

  void Reset() {
    current_ = base_;
    squares_.clear();
    sum_squares_.setZero();
    reference_started_ = false;
  }

 private:
  NoiseParameters<double> base_;
  NoiseParameters<double> current_;
  int window_;
  ImmFilter<double> reference_;
  bool reference_started_ = false;
  double last_t_s_ = 0.0;
  std::deque<Vector6d> squares_;
  Vector6d sum_squares_ = Vector6d::Zero();
};

// Clairvoyant bound (`oracle-tv`): the observation noise the simulator actually used for
// each message (TrueObservationSigma, core/track/flight.h), with Q from a constant fit (bench fits
// Q for this provider: ObservationNoiseSource::kTrueColumns, tuning/filter_pass.h). Needs
// those columns; rows without them keep the base r_sigma.
class TrueObservationNoise {
 public:
  static constexpr bool kReportsSigmas = true;

  explicit TrueObservationNoise(const NoiseParameters<double>& base) : base_(base), current_(base) {}

  const NoiseParameters<double>& NoiseFor(size_t, const CartesianSample& sample) {
    current_.r_sigma = sample.has_noise_sigma ? TrueObservationSigma(sample) : base_.r_sigma;
    return current_;
  }
  void Observe(size_t, const CartesianSample&, const ImmFilter<double>&) {}
  void Reset() {}

 private:
  NoiseParameters<double> base_;
  NoiseParameters<double> current_;
};

}  // namespace adsbtrack
