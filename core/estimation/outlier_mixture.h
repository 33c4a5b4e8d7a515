// The inlier part of the outlier mixture that the IMM filter's outlier test
// (imm_filter.h, OutlierComponents; ImmSettings::outlier_probability) and the noise fit's
// likelihood (core/noise/cv_axis_likelihood.h) give a scalar innovation e of predicted
// variance S:
//   f(e) = (1 - eps) N(e; 0, S) + eps / W,
// an inlier, or with probability eps a value from anywhere in a width W (m or m/s). Both
// compare the log of the inlier part with log(eps / W) to call the innovation an outlier.
//
// WARNING 1: log 2 pi here is the correctly rounded double (1.8378770664093453);
//            kalman.h's kLog2Pi is the next double up. Both are in the committed estimates'
//            bits, so neither is changed to the other.
#pragma once

#include <cmath>

namespace adsbtrack {

// log((1 - eps) N(e; 0, S)) = log(1 - eps) - (e^2 / S + log S + log 2 pi) / 2, with
// log_inlier_prior = log(1 - eps) = log1p(-eps) and variance = S > 0 (units of e squared).
inline double LogInlierDensity(double innovation, double variance, double log_inlier_prior) {
  constexpr double kLogTwoPi = 1.8378770664093453;
  return log_inlier_prior -
         0.5 * (innovation * innovation / variance + std::log(variance) + kLogTwoPi);
}

}  // namespace adsbtrack
