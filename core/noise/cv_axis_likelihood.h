// Maximum-likelihood measurement and process noise of one track, per group of axes, under a
// constant-velocity Kalman filter with an outlier mixture: the fit behind `filter`'s default
// noise (core/noise/track_noise_estimate.h).
//
// Model, per axis a of the group (x and y share one set: a horizontal error has no preferred
// direction; z has its own), state s = [p, v] (m, m/s) in the track's grid:
//   s_k = F s_{k-1} + w,   F = [1, dt; 0, 1],   Q = q [dt^3/3, dt^2/2; dt^2/2, dt],
//   q = sigma_a^2 (white-noise acceleration spectral density, sigma_a in m s^-3/2),
//   observed p + e_p, v + e_v with e_p ~ N(0, sigma_p^2), e_v ~ N(0, sigma_v^2),
// dt the real interval between messages. The two observations are processed one after the
// other (R is diagonal, so the sequential scalar updates are the joint update). Each scalar
// innovation e with predicted variance S has the density of a two-part mixture,
//   f(e) = (1 - eps) N(e; 0, S) + eps / W,
// an inlier or, with probability eps = kOutlierProbability, a value from anywhere in a
// width W (kPositionOutlierWidthM, kVelocityOutlierWidthMps): a stale or wrapped velocity,
// a position of another aircraft. Where the outlier part is the likelier, the observation is
// not fused (the state keeps its prediction) and is counted. The log-likelihood is
//   log L = sum over the scored updates of log f(e_k),
// in the log domain (log-sum-exp of the two parts); the first message of a track and of each
// restart (an interval above the gap, or not positive) only initialises the state,
//   s = [p_obs, v_obs],  P = diag(sigma_p^2, sigma_v^2).
//
// Why it reads real ADS-B right: a white error and a manoeuvre leave different traces in the
// innovations (white noise a negative lag-one correlation, a manoeuvre a run of one sign), so
// the likelihood separates the two at any interval; a third-difference spread cannot, and at
// 5-30 s it reads a glider's circles as tens of metres of noise. And a velocity that
// disagrees with the positions (a heading for a track, a stale or wrapped value) raises
// sigma_v or falls to the outlier part, component by component, instead of being fused.
//
// The fit: coordinate-wise golden-section search in log sigma over [kMin*, kMax*],
// kFitSweeps sweeps, kGoldenSteps steps per coordinate, in two stages: sigma_p and sigma_a
// from (10 m, 1 m s^-3/2) with the velocities unused, then sigma_v, sigma_p, sigma_a from
// there (FitCvAxisNoise says why). Cost: kFitSweeps x 5 x (kGoldenSteps + 3) passes of a
// two-state filter per axis, O(n) each.
//
// References: the innovations form of the likelihood, Schweppe (1965); Bar-Shalom, Li &
// Kirubarajan (2001), 5.2.5 (likelihood of a Kalman filter), 2.5 (white-noise acceleration
// model); the outlier mixture, e.g. Agamennoni, Nieto & Nebot (2011) and the clutter density
// of probabilistic data association (Bar-Shalom & Tse 1975).
#pragma once

#include <vector>

#include "core/track/flight.h"

namespace adsbtrack {

inline constexpr double kOutlierProbability = 0.01;
inline constexpr double kPositionOutlierWidthM = 20000.0;
inline constexpr double kVelocityOutlierWidthMps = 400.0;

// Search ranges of the three sigmas (the fit reports when it ends at one).
inline constexpr double kMinPositionSigmaM = 1.0;
inline constexpr double kMaxPositionSigmaM = 5000.0;
inline constexpr double kMinVelocitySigmaMps = 0.1;
inline constexpr double kMaxVelocitySigmaMps = 200.0;
inline constexpr double kMinAccelerationSigma = 0.01;  // m s^-3/2
inline constexpr double kMaxAccelerationSigma = 100.0;

inline constexpr int kFitSweeps = 3;
// The warm-started refinement (RefineCvAxisNoise): one sweep, each coordinate searched within
// +- kRefineHalfWidth of its log value in kRefineSteps steps.
inline constexpr double kRefineHalfWidth = 0.7;
inline constexpr int kRefineSteps = 5;
inline constexpr double kMaxPositionOutlierFraction = 0.05;
inline constexpr int kGoldenSteps = 8;

struct CvAxisNoise {
  double position_sigma_m = 10.0;
  double velocity_sigma_mps = 1.0;
  double acceleration_sigma = 1.0;  // sigma_a, m s^-3/2
};

// What one pass of the filter over the track reports.
struct CvAxisPass {
  double log_likelihood = 0.0;  // nats, over the scored updates
  int scored_updates = 0;       // scalar updates that entered log L
  int position_updates = 0;     // of which position updates
  int position_outliers = 0;    // scalar position updates not fused
  int velocity_outliers = 0;    // scalar velocity updates not fused
};

// One pass over the axes `axes` (indices 0, 1, 2 into obs: x, y, z; the velocity of axis a is
// obs(a + 3)), restarting at intervals above `gap_s` or not positive.
CvAxisPass RunCvAxisFilter(const CartesianTrack& track, const std::vector<int>& axes,
                           const CvAxisNoise& noise, double gap_s);

struct CvAxisFit {
  CvAxisNoise noise;
  CvAxisPass pass;          // at the fitted noise
  int evaluations = 0;      // passes the search made
  bool at_bound[3] = {false, false, false};  // sigma_p, sigma_v, sigma_a at a search bound
};

// The maximum-likelihood noise of `axes` (the search above); `track` needs at least two
// messages after a start to score anything (with none, the starting values are returned).
CvAxisFit FitCvAxisNoise(const CartesianTrack& track, const std::vector<int>& axes,
                         double gap_s);

// One local sweep from `from` (a fit of earlier messages of the same aircraft): the live
// tracker's re-estimate, about a tenth of a full fit's passes. The likelihood it reaches is
// at least that of `from` on this track.
CvAxisFit RefineCvAxisNoise(const CartesianTrack& track, const std::vector<int>& axes,
                            double gap_s, const CvAxisNoise& from);

}  // namespace adsbtrack
