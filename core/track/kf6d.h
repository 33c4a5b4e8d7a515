// kf6d: the Kalman filter that ADS-B users of the `traffic` library run today,
// traffic.algorithms.filters.kalman.KalmanFilter6D (xoolive/traffic, MIT), as a baseline
// method: its algorithm, re-implemented on the project's Cartesian tracks (after the numpy
// transcription in traffic's numpy peer (traffic_kf6d.py)).
//
// State s = [x, y, z, vx, vy, vz] in the track's grid (m, m/s; z = altitude), observed
// directly (H = I). As traffic does:
//   - A = I + dt I(k=3): a constant-velocity step; traffic steps dt = 1 s whatever the real
//     interval (Kf6dDt::kUnit), kf6d by default the real interval t_k - t_{k-1}
//     (Kf6dDt::kReal), so that sparse data do not leave the estimate behind;
//   - R = diag(r_j^2), r_j the sample standard deviation (ddof 1) of component j minus its
//     17-sample trailing rolling mean, over the whole flight (hindsight: part of the
//     method); with fewer than 18 messages the window shrinks to n - 1;
//   - Q1 = 0.1 diag(0.25, 0.25, 0.25, 1, 1, 1) R, plus half of each velocity term on the
//     position-velocity off-diagonals (Q1[i][i+3] = Q1[i+3][i] = 0.5 Q1[i+3][i+3]): traffic's
//     Q for its 1 s step, per axis the pattern [1/4, 1/2; 1/2, 1] of the discrete white-noise
//     acceleration model sigma^2 [dt^4/4, dt^3/2; dt^3/2, dt^2] (Bar-Shalom, Li, Kirubarajan
//     2001, sec. 6.3.2) at dt = 1 s (with R's position term in the position entry). At a
//     step dt, Q(dt) = D Q1 D, D = diag(dt^2, dt^2, dt^2, dt, dt, dt) (D in s^2 and s per
//     second of step): that model's dt^4 / dt^3 / dt^2 growth of the position, cross and
//     velocity terms; Q(1 s) = Q1, and Q(dt) is positive semidefinite exactly when Q1 is;
//   - s_0 = the first observation, P_0 = 1e5 I;
//   - a message whose innovation nu has nu^T S^-1 nu > 3^2 * 6 is a fault: every component
//     j with (S^-1 nu)_j nu_j > 3^2 is replaced by the prediction and dropped from H;
//   - Joseph-form covariance update.
// No IMM: the mode probabilities of its rows are NaN (as for raw); the variances are the
// diagonal of P. Gaps and the track restarts of the IMM do not apply: this is the common
// practice as it is, so that every table shows where adsbtrack stands against it. Only a
// step whose state is not finite (an interval of 1e80 s overflows the prediction) starts
// the filter again at that message, as at the first (the smoother's backward pass from the
// forward pass there), where traffic would carry NaN on.
//
// WARNING 1: with Kf6dDt::kUnit on data sparser than 1 Hz the prediction covers 1 s of an
//   interval of several: the estimate lags ever further behind (traffic's users resample to
//   1 s first). kUnit is there to compare with traffic, not to track.
#pragma once

#include <Eigen/Core>

#include <string>

#include "core/track/flight.h"
#include "core/util/row_progress.h"
#include "core/track/run_imm.h"

namespace adsbtrack {

// How kf6d steps from one message to the next (`filter --kf6d_dt`).
enum class Kf6dDt {
  kReal,  // dt = t_k - t_{k-1}, s
  kUnit,  // dt = 1 s per message, whatever the interval: traffic's KalmanFilter6D as written
};
// "real" | "unit"; anything else is a UsageError naming --kf6d_dt.
Kf6dDt ParseKf6dDt(const std::string& text);
const char* Kf6dDtName(Kf6dDt dt);

// The step's transition and process noise at dt (s; negative for the smoother's backward
// pass): F = I + dt I(k=3), Q(|dt|) = D Q1 D as above.
Eigen::Matrix<double, 6, 6> Kf6dTransition(double dt_s);
Eigen::Matrix<double, 6, 6> Kf6dProcessNoise(const Eigen::Matrix<double, 6, 6>& q1, double dt_s);

struct Kf6dNoise {
  Eigen::Matrix<double, 6, 6> q = Eigen::Matrix<double, 6, 6>::Zero();  // Q1, the 1 s step's
  Eigen::Matrix<double, 6, 6> r = Eigen::Matrix<double, 6, 6>::Zero();
};

// R and Q from the whole track (above). R's diagonal is floored at 1e-12 (a constant
// component would make S singular).
Kf6dNoise Kf6dNoiseFromTrack(const CartesianTrack& track);

// One row per sample, as RunImm; `noise` (optional) receives the R and Q1 used.
void RunKf6d(const CartesianTrack& track, Kf6dDt dt, FilterRun* run,
             RowProgress* progress = nullptr, Kf6dNoise* noise = nullptr);
FilterRun RunKf6d(const CartesianTrack& track, Kf6dDt dt, Kf6dNoise* noise = nullptr);

// kf6d-smoother: traffic's KalmanSmoother6D with its backward index aligned (as
// traffic's numpy peer (traffic_kf6d.py) --smooth --aligned): the forward pass above; a backward
// pass with A = I - dt I(k=3) (dt the interval to the row after, or 1 s) over rows n-1 .. 0, started from the forward pass's last state
// with 100 times its covariance (row n-1 only initialises it), with the same Q, R and fault
// replacement; at every row the information-weighted fusion of the two,
//   x = (P1^-1 + P2^-1)^-1 (P1^-1 x1 + P2^-1 x2) = x1 + P1 (P1 + P2)^-1 (x2 - x1),
// computed in the second form (one LLT of P1 + P2). (traffic's own index keeps at row k the
// backward estimate that has used row k + 1 and not row k.) Gated messages are the forward
// pass's.
void RunKf6dSmoother(const CartesianTrack& track, Kf6dDt dt, FilterRun* run,
                     RowProgress* progress = nullptr);

}  // namespace adsbtrack
