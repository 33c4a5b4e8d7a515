// Theta: the 12 noise standard deviations of the IMM-KF, and the fixed IMM settings.
//
// Theta = {sigma_vw[3], sigma_jw[3], r_sigma[6]} (paper: Theta_QCV, Theta_QCJ, Theta_R):
//   sigma_vw  CV white-noise acceleration, per axis x, y, z, m s^-3/2
//   sigma_jw  CJ white-noise jerk rate, per axis x, y, z, m s^-7/2
//   r_sigma   observation noise of [x, y, z] (m) and [vx, vy, vz] (m/s); R = diag(r_sigma^2)
// Flat order (kThetaSize = 12) is exactly that: the order of tune's parameter block, of the
// network's outputs and of the sigma columns in estimate CSVs.
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>

namespace adsbtrack {

inline constexpr int kThetaSize = 12;

// The sigmas a parameters file or model may set, in their natural units (m, m/s, m s^-3/2,
// m s^-7/2): outside this range the covariances (sigma^2 dt^7 / 252 for the jerk noise
// over a 30 s step, sigma^-2 in the likelihood) overflow or lose every digit.
inline constexpr double kMinSigma = 1e-9;
inline constexpr double kMaxSigma = 1e6;

template <typename T>
struct NoiseParameters {
  // Defaults: the peer reference's values (tests/golden/filterpy-imm-cv-cj/params.json).
  Eigen::Matrix<T, 3, 1> sigma_vw = Eigen::Matrix<T, 3, 1>::Constant(T(0.5));
  Eigen::Matrix<T, 3, 1> sigma_jw = Eigen::Matrix<T, 3, 1>::Constant(T(0.05));
  Eigen::Matrix<T, 6, 1> r_sigma =
      (Eigen::Matrix<T, 6, 1>() << T(10.0), T(10.0), T(10.0), T(1.0), T(1.0), T(1.0)).finished();

  // theta -> flat [sigma_vw, sigma_jw, r_sigma].
  Eigen::Matrix<T, kThetaSize, 1> Flat() const {
    Eigen::Matrix<T, kThetaSize, 1> flat;
    flat << sigma_vw, sigma_jw, r_sigma;
    return flat;
  }
  static NoiseParameters FromFlat(const Eigen::Matrix<T, kThetaSize, 1>& flat) {
    NoiseParameters p;
    p.sigma_vw = flat.template segment<3>(0);
    p.sigma_jw = flat.template segment<3>(3);
    p.r_sigma = flat.template segment<6>(6);
    return p;
  }
  template <typename U>
  NoiseParameters<U> Cast() const {
    NoiseParameters<U> p;
    p.sigma_vw = sigma_vw.template cast<U>();
    p.sigma_jw = sigma_jw.template cast<U>();
    p.r_sigma = r_sigma.template cast<U>();
    return p;
  }
};

// Column names of the 12 sigmas in estimate CSVs, in flat order.
inline const std::array<std::string, kThetaSize>& ThetaColumnNames() {
  static const std::array<std::string, kThetaSize> kNames = {
      "sigma_vw_x", "sigma_vw_y", "sigma_vw_z", "sigma_jw_x", "sigma_jw_y", "sigma_jw_z",
      "r_sigma_x_m", "r_sigma_y_m", "r_sigma_z_m", "r_sigma_vx_mps", "r_sigma_vy_mps",
      "r_sigma_vz_mps"};
  return kNames;
}

// IMM settings that are not tuned: Markov transition matrix, initial mode probabilities and
// the initial acceleration / jerk standard deviations of the CJ model.
struct ImmSettings {
  // trans(i, j) = P(model j at k | model i at k-1), rows sum to one; 0 = CV, 1 = CJ.
  Eigen::Matrix2d trans = (Eigen::Matrix2d() << 0.95, 0.05, 0.05, 0.95).finished();
  Eigen::Vector2d mu0 = Eigen::Vector2d(0.5, 0.5);
  Eigen::Vector3d p0_acc_mps2 = Eigen::Vector3d::Constant(1.0);    // initial sigma of a
  Eigen::Vector3d p0_jerk_mps3 = Eigen::Vector3d::Constant(0.1);   // initial sigma of j
  // Per-model validation gate on the normalised innovation squared (chi-square, 6 degrees
  // of freedom). 1000 is far beyond any consistent filter's NIS (p ~ 1e-210) and beyond the
  // NIS of a manoeuvre onset under a mis-tuned Q (a few hundred on uav10; a gate at 100
  // rejected those and let the track run off by 160 m), while gross outliers are still
  // left out: a 2 km jump has NIS ~ 4e4 against 10 m noise and ~ 2e3 against 43 m (40 km
  // from the station). <= 0 disables.
  double gate_nis = 1000.0;
  // Per-component outlier test of the update (core/estimation/imm_filter.h, step 2b): each
  // component j of the observation is an inlier N(z_j, S_jj) with probability 1 - eps or, with
  // probability eps = outlier_probability, a value from anywhere in a width W_j
  // (outlier_width_m for x, y, z; outlier_width_mps for vx, vy, vz). A component whose outlier
  // part is the likelier is not fused at that message (its R is raised to
  // kRejectedComponentSigma), the others are. 0 disables the test (every component fused).
  double outlier_probability = 0.0;
  double outlier_width_m = 20000.0;
  double outlier_width_mps = 400.0;
  // The gross-field gate (core/estimation/imm_filter.h, step 2c): a message that the NIS gate
  // would reject whole for one grossly wrong field (the horizontal fix, the altitude, the
  // horizontal velocity, the vertical rate) keeps its other fields. Off here, the paper's
  // filter that `tune`, `bench` and `study` fit; on in the truth-free default
  // (TrackDefaultParameters) and wherever a parameters JSON sets it.
  bool gross_field_gate = false;
};

// The observation sigma of a component the outlier test rejects (m or m/s): its weight in
// the update is then below (sigma_prior / 1e5)^2 of an inlier's.
inline constexpr double kRejectedComponentSigma = 1e5;
// The stamp error forgiven along the track when a fix's consistency with the track is judged
// (ImmFilter::StampTolerantFixNis, core/estimation/imm_filter.h): the resolution of a
// whole-second position stamp.
inline constexpr double kFixStampToleranceS = 1.0;

// The prior sigma (m/s) of a velocity component a track starts without (a message with no
// usable velocity, core/estimation/imm_filter.h): the envelope's ground speed, 600 m/s
// (core/track/filter_run.h), is two of them.
inline constexpr double kUnobservedVelocitySigmaMps = 300.0;

// Everything a constant-parameter IMM-KF run needs (the parameters JSON).
struct ImmParameters {
  NoiseParameters<double> noise;
  ImmSettings settings;
};

// The parameters of a run without a parameters JSON (`filter`, `track`, `crossval` and the
// Python package on real recordings): the defaults with the gross-field gate on. Each
// track's noise estimate replaces `noise` where the run estimates it.
inline ImmParameters TrackDefaultParameters() {
  ImmParameters p;
  p.settings.gross_field_gate = true;
  return p;
}

}  // namespace adsbtrack
