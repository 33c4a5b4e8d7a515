// Observation and process noise estimated from a track itself, without truth: what `filter`
// uses when no parameters are given (`--params` absent), so that the default adapts to the
// receiver, the aircraft and the sampling instead of assuming the peer reference's
// 10 m / 1 m/s.
//
// The estimate is the noise of a constant-velocity filter that predicts each observation best
// from all the others (the leave-one-out fit of core/noise/cv_axis_likelihood.h), per axis
// group: horizontal (x, y together) and vertical (z), each
// giving sigma_p (m), sigma_v (m/s) and sigma_a (m s^-3/2). The IMM takes
//   r_sigma  = (sigma_p,h, sigma_p,h, sigma_p,z, sigma_v,h, sigma_v,h, sigma_v,z),
//   sigma_vw = (sigma_a,h, sigma_a,h, sigma_a,z)              (its CV model is that model),
//   sigma_jw = kJerkPerAcceleration x sigma_vw (1/s^2)         (the manoeuvre model).
// The process noise comes from the data at their own interval: no scaling with the interval
// is needed (a sparse track's fitted sigma_a says how much its motion departs from a straight
// line between fixes). A track of fewer than kMinMessagesToFit messages keeps the defaults
// (NoiseParameters<double>()).
//
// The smoother (`filter --smooth`) takes the same noise, except on a track seen every
// kSmootherSparseIntervalS or more (its median interval): there its horizontal process-noise
// sigmas (sigma_vw and sigma_jw, x and y) are kSmootherSparseProcessNoiseFactor times the
// estimate's (SmootherNoise). The fit is that of a constant-velocity smoother; with its noise the
// IMM smoother, which mixes CV and CJ, was worse than the filter on six of the nine sparse
// development flights (fixes 5-19 s apart). The factor was chosen on
// `real-dev/sparse` by leaving one flight out (1, 1.5, 2, 3, 4 or 6: 3 for every flight left
// out), and it is not applied at 1 Hz, where the same factor makes `real-dev` worse
// (docs/design.md, "Choices and evidence").
#pragma once

#include "core/estimation/noise_parameters.h"
#include "core/noise/cv_axis_likelihood.h"
#include "core/noise/velocity_consistency.h"
#include "core/track/flight.h"

namespace adsbtrack {

inline constexpr int kMinMessagesToFit = 8;
inline constexpr double kJerkPerAcceleration = 0.3;  // sigma_jw / sigma_vw, 1/s^2
inline constexpr double kSmootherSparseIntervalS = 3.0;
inline constexpr double kSmootherSparseProcessNoiseFactor = 3.0;

struct TrackNoiseEstimate {
  NoiseParameters<double> noise;
  // The median of the positive message intervals, rounded to 0.1 s (at least 0.1 s); 1 when
  // there is none.
  double median_interval_s = 1.0;
  bool fitted = false;   // false: fewer than kMinMessagesToFit messages, the defaults kept
  CvAxisFit horizontal;  // x and y
  CvAxisFit vertical;    // z
  // EstimateCheckedTrackNoise: the velocities left out for contradicting the positions.
  ContradictedVelocities contradicted;
};

// The estimate of a whole track; its restarts follow the filter's (TrackGapS with the floor
// `gap_floor_s`, core/track/track_gap.h).
TrackNoiseEstimate EstimateTrackNoise(const CartesianTrack& track, double gap_floor_s = 30.0);

// EstimateTrackNoise, then the velocities that contradict the positions found
// (FindContradictedVelocities, core/noise/velocity_consistency.h, with the fitted sigma_p,h and
// sigma_p,z). When there are any (estimate.contradicted.any()), *checked is `track` without them
// and the estimate is refined on it (RefineTrackNoise); otherwise *checked is not touched (the
// track is filtered as it is, with no copy). `verdicts` (may be null) gets the check's verdict
// per message (the streamed flight CSV applies them to its blocks).
TrackNoiseEstimate EstimateCheckedTrackNoise(const CartesianTrack& track, double gap_floor_s,
                                             CartesianTrack* checked,
                                             VelocityVerdicts* verdicts = nullptr);

// Its second half, for a fitted *estimate of `track`: the velocity check with the estimate's
// sigma_p,h and sigma_p,z, and, when it leaves any out, *checked = `track` without them
// (checked may be &track) and *estimate refined on it (RefineTrackNoise); its contradicted
// counts set. Returns the verdicts. An unfitted estimate is left as it is (no verdicts).
VelocityVerdicts CheckVelocitiesAndRefine(const CartesianTrack& track, double gap_floor_s,
                                          TrackNoiseEstimate* estimate, CartesianTrack* checked);

// The same from a fitted estimate of earlier messages of the aircraft, refined locally
// (RefineCvAxisNoise) instead of searched afresh; a full fit when `previous` is not fitted.
TrackNoiseEstimate RefineTrackNoise(const CartesianTrack& track,
                                    const TrackNoiseEstimate& previous,
                                    double gap_floor_s = 30.0);

// The factor SmootherNoise applies to `estimate`'s horizontal process-noise sigmas: 1, or
// kSmootherSparseProcessNoiseFactor on a fitted track seen every kSmootherSparseIntervalS or
// more.
double SmootherProcessNoiseFactor(const TrackNoiseEstimate& estimate);
// The noise the smoother runs with from `estimate` (the header).
NoiseParameters<double> SmootherNoise(const TrackNoiseEstimate& estimate);

}  // namespace adsbtrack
