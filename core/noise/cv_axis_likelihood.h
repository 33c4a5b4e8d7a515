// Measurement and process noise of one track, per group of axes, fitted under a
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
// not fused (the state keeps its prediction) and is counted. The first message of a track
// and of each restart (an interval above the gap, or not positive) initialises the state,
//   s = [p_obs, v_obs],  P = diag(sigma_p^2, sigma_v^2)
// (the fusion of both observations with a flat prior).
//
// Two scores of a pass, in the log domain (log-sum-exp of the mixture's parts):
//   - the one-step log-likelihood, sum over the updates after a start of log f(e_k) with e_k
//     the innovation against the prediction from the past (Schweppe 1965);
//   - the leave-one-out log pseudo-likelihood, sum over every observed component z_k,j of
//     log f(z_k,j | all other observations): the innovation against the prediction from the
//     past AND the future without z_k,j (Besag 1975; the cross-validation criterion of
//     Stone 1974). One Rauch-Tung-Striebel pass backwards gives the smoothed p_s, P_s; the
//     deleted residual of a fused z of noise variance r is
//       e = (z - H s_s) r / (r - H P_s H^T),   S = r^2 / (r - H P_s H^T).
// The fit maximises the second (CvFitObjective::kLeaveOneOut). Why: the CV model is wrong for
// a turning aircraft seen every 5-30 s, and the one-step likelihood, which has to predict each
// fix from the past alone, gives what the model cannot predict of a turn to the position
// noise (a calibration flight's fixes, good to a few metres, came out at 10-90 m). A turn is
// smooth, so its fixes are predicted well from both sides; a white error is not. The fit is
// then the noise that interpolates the track best, which is what the smoother does and what a
// held-out fix measures (docs/design.md, "Default parameters").
//
// A velocity that disagrees with the positions (a heading for a track, a stale or wrapped
// value) raises sigma_v or falls to the outlier part, component by component, instead of
// being fused.
//
// The fit: coordinate-wise golden-section search in log sigma over [kMin*, kMax*],
// kFitSweeps sweeps, kGoldenSteps steps per coordinate, in two stages: sigma_p and sigma_a
// from (10 m, 1 m s^-3/2) with the velocities unused, then sigma_v, sigma_p, sigma_a from
// there (FitCvAxisNoise says why). Cost: kFitSweeps x 5 x (kGoldenSteps + 3) passes of a
// two-state filter and its backward pass per axis, O(n) time each, O(n) memory.
//
// References: Schweppe (1965), the innovations form of the likelihood; Bar-Shalom, Li &
// Kirubarajan (2001), 5.2.5 (likelihood of a Kalman filter), 2.5 (white-noise acceleration
// model); Rauch, Tung & Striebel (1965); Besag (1975), "Statistical analysis of non-lattice
// data" (pseudo-likelihood); Stone (1974), cross-validatory choice; the outlier mixture, e.g.
// Agamennoni, Nieto & Nebot (2011) and the clutter density of probabilistic data association
// (Bar-Shalom & Tse 1975).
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
// The largest position sigma a fit may end with. ADS-B positions are GNSS fixes (a few metres)
// or outliers, which the mixture's outlier part takes; a larger sigma is motion that the CV
// model cannot follow between fixes read as noise: an aircraft circling over a fire, seen
// every 15-130 s, fitted at 0.6-2.6 km with sigma_a at its lower bound, its estimates
// 4-6 km from its own fixes. A fit that ends above it is searched again (sigma_v and sigma_a)
// with sigma_p there, and reports sigma_p at a bound.
inline constexpr double kMaxPlausiblePositionSigmaM = 500.0;
inline constexpr double kMinVelocitySigmaMps = 0.1;
// The smallest velocity sigma a fit may end with: one step of the ADS-B velocity's resolution.
// An airborne velocity message (DF17 TC 19, subtypes 1-2) gives the east-west and north-south
// ground speed in steps of 1 kt and the vertical rate in steps of 64 ft/min. On a steady track
// the rounding error is a constant of up to half a step per component, shared by every
// message, which the leave-one-out score (each velocity against its neighbours) reads as
// agreement: fits ended at kMinVelocitySigmaMps on 208 of 1,244 Switzerland tracks, 178 of
// 222 calfire tracks and the pyModeS recording, whose reported speed runs 0.6 m/s above its
// fixes' for 11 minutes, and there the smoother drifted 300 m along the track. A fit that ends
// below the floor searches sigma_v again from the floor up, sigma_p and sigma_a kept, and
// reports sigma_v at a bound when it stays there. (Searching all three again from there moved
// the 30-message start of `track`'s causal estimate into another basin: real-dev dev01 live
// 17.31 m against 12.64 m.)
inline constexpr double kMinPlausibleHorizontalVelocitySigmaMps = 0.514444;  // 1 kt
inline constexpr double kMinPlausibleVerticalVelocitySigmaMps = 0.32512;     // 64 ft/min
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
  // With leave_one_out: the positions' leave-one-out log-likelihood (nats) and how many
  // positions it scored.
  double leave_one_out_log_likelihood = 0.0;
  int leave_one_out_scored = 0;
};

// What a fit maximises (the header's two scores).
enum class CvFitObjective {
  kLeaveOneOut,  // the leave-one-out log pseudo-likelihood: the default
  kOneStep,      // the one-step log-likelihood (the exact likelihood of the model)
};

// One pass over the axes `axes` (indices 0, 1, 2 into obs: x, y, z; the velocity of axis a is
// obs(a + 3)), restarting at intervals above `gap_s` or not positive.
// With `leave_one_out`, also the positions' leave-one-out score (a backward pass; O(n) memory).
CvAxisPass RunCvAxisFilter(const CartesianTrack& track, const std::vector<int>& axes,
                           const CvAxisNoise& noise, double gap_s, bool leave_one_out = false);

struct CvAxisFit {
  CvAxisNoise noise;
  CvAxisPass pass;          // at the fitted noise, with the leave-one-out score
  int evaluations = 0;      // passes the search made
  bool at_bound[3] = {false, false, false};  // sigma_p, sigma_v, sigma_a at a search bound
};

// The maximum-likelihood noise of `axes` (the search above), sigma_p at most
// kMaxPlausiblePositionSigmaM and sigma_v at least the floor of its axes (vertical when `axes`
// is {2}, horizontal otherwise); `track` needs at least two messages after a start to score
// anything (with none, the starting values are returned).
CvAxisFit FitCvAxisNoise(const CartesianTrack& track, const std::vector<int>& axes,
                         double gap_s,
                         CvFitObjective objective = CvFitObjective::kLeaveOneOut);

// One local sweep from `from` (a fit of earlier messages of the same aircraft): the live
// tracker's re-estimate, about a tenth of a full fit's passes. The objective the sweep reaches
// is at least that of `from` on this track once `from`'s sigma_v is raised to the floor of its
// axes, where the sweep's sigma_v bracket starts; sigma_p is then capped as above, and a sweep
// that ended beyond the cap is searched again from there, which need not keep that bound.
CvAxisFit RefineCvAxisNoise(const CartesianTrack& track, const std::vector<int>& axes,
                            double gap_s, const CvAxisNoise& from,
                            CvFitObjective objective = CvFitObjective::kLeaveOneOut);

}  // namespace adsbtrack
