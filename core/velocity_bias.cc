#include "core/velocity_bias.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace adsbtrack {

namespace {

double Median(std::vector<double>* values) {
  const size_t middle = values->size() / 2;
  std::nth_element(values->begin(), values->begin() + middle, values->end());
  return (*values)[middle];
}

}  // namespace

TrailingVelocityBias::Fit TrailingVelocityBias::Add(double t_s, const Vector6d& obs) {
  const double dt_s = t_s - last_t_s_;
  if (!started_ || !(dt_s > 0.0) || dt_s > kVelocityBiasMaxIntervalS) {
    window_.clear();
    r_m_ = {0.0, 0.0, 0.0};
  } else {
    for (int j = 0; j < 3; ++j) {
      r_m_[j] += (obs(j) - last_obs_(j)) - 0.5 * (obs(j + 3) + last_obs_(j + 3)) * dt_s;
    }
  }
  started_ = true;
  last_t_s_ = t_s;
  last_obs_ = obs;
  window_.push_back({t_s, r_m_});
  while (window_.front().t_s < t_s - kVelocityBiasWindowS) window_.pop_front();

  Fit fit;
  fit.messages = static_cast<int>(window_.size());
  if (!fit.valid()) return fit;
  // Least squares r = a + s (t - mean t) per axis, over the window.
  const double m = static_cast<double>(window_.size());
  double mean_t_s = 0.0;
  std::array<double, 3> mean_r{};
  for (const Point& point : window_) {
    mean_t_s += point.t_s;
    for (int j = 0; j < 3; ++j) mean_r[j] += point.r_m[j];
  }
  mean_t_s /= m;
  for (double& value : mean_r) value /= m;
  double sum_tt = 0.0;
  std::array<double, 3> sum_tr{};
  for (const Point& point : window_) {
    const double dt = point.t_s - mean_t_s;
    sum_tt += dt * dt;
    for (int j = 0; j < 3; ++j) sum_tr[j] += dt * (point.r_m[j] - mean_r[j]);
  }
  if (!(sum_tt > 0.0)) {
    fit.messages = 0;  // every message at one time: no slope
    return fit;
  }
  for (int j = 0; j < 3; ++j) fit.bias_mps[j] = -sum_tr[j] / sum_tt;
  if (!with_snr_) return fit;
  // sum_q beta_q^2 (the header's), with C_q the suffix sums of c_i = (t_i - mean t) / S.
  const size_t n = window_.size();
  double sum_beta2 = 0.0;
  double suffix_next = 0.0;  // C_{q+1}
  for (size_t q = n; q-- > 0;) {
    const double c_q = (window_[q].t_s - mean_t_s) / sum_tt;
    const double suffix = suffix_next + c_q;  // C_q
    const double dt_q = q > 0 ? window_[q].t_s - window_[q - 1].t_s : 0.0;
    const double dt_next = q + 1 < n ? window_[q + 1].t_s - window_[q].t_s : 0.0;
    const double beta = 0.5 * (dt_q * suffix + dt_next * suffix_next);
    sum_beta2 += beta * beta;
    suffix_next = suffix;
  }
  for (int j = 0; j < 3; ++j) {
    const double s_p = white_sigma_(j), s_v = white_sigma_(j + 3);
    const double variance = s_p * s_p / sum_tt + s_v * s_v * sum_beta2;
    const double slope = -fit.bias_mps[j];
    fit.snr[j] = variance > 0.0 ? slope * slope / variance : 0.0;
  }
  return fit;
}

VelocityBiasDecision DecideVelocityBias(const CartesianTrack& track, const Vector6d& white_sigma) {
  VelocityBiasDecision decision;
  TrailingVelocityBias fit(white_sigma);
  std::array<std::vector<double>, 3> snr;
  bool counted = false;
  double last_counted_t_s = 0.0;
  for (const CartesianSample& sample : track.samples) {
    const TrailingVelocityBias::Fit f = fit.Add(sample.t_s, sample.obs);
    // Disjoint windows: each fit covers [t - W, t], so one counted W after the last shares at
    // most the last one's end message with it.
    if (!f.valid() || (counted && sample.t_s < last_counted_t_s + kVelocityBiasWindowS)) continue;
    counted = true;
    last_counted_t_s = sample.t_s;
    for (int j = 0; j < 3; ++j) snr[j].push_back(f.snr[j]);
  }
  decision.windows = static_cast<int>(snr[0].size());
  if (decision.windows < kVelocityBiasMinWindows) return decision;
  for (int j = 0; j < 3; ++j) {
    decision.median_snr[j] = Median(&snr[j]);
    decision.corrected[j] = decision.median_snr[j] > kVelocityBiasMinSnr;
  }
  return decision;
}

void VelocityBiasCorrector::Correct(CartesianSample* sample) {
  const TrailingVelocityBias::Fit fit = fit_.Add(sample->t_s, sample->obs);
  if (!fit.valid()) return;
  for (int j = 0; j < 3; ++j) {
    if (corrected_[j]) sample->obs(j + 3) -= fit.bias_mps[j];
  }
}

VelocityBiasDecision CorrectVelocityBias(CartesianTrack* track, const Vector6d& white_sigma) {
  VelocityBiasDecision decision = DecideVelocityBias(*track, white_sigma);
  if (!decision.any()) return decision;
  VelocityBiasCorrector corrector(decision.corrected);
  std::array<std::vector<double>, 3> corrections;
  for (CartesianSample& sample : track->samples) {
    const Vector6d before = sample.obs;
    corrector.Correct(&sample);
    for (int j = 0; j < 3; ++j) {
      if (decision.corrected[j] && sample.obs(j + 3) != before(j + 3)) {
        corrections[j].push_back(std::fabs(sample.obs(j + 3) - before(j + 3)));
      }
    }
  }
  for (int j = 0; j < 3; ++j) {
    if (!corrections[j].empty()) decision.median_correction_mps[j] = Median(&corrections[j]);
  }
  return decision;
}

}  // namespace adsbtrack
