#include "core/noise/track_noise_estimate.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "core/track/track_gap.h"

namespace adsbtrack {

namespace {

// The IMM's parameters from the two groups' fits (the header's mapping).
void SetNoiseFromFits(TrackNoiseEstimate* estimate) {
  const CvAxisNoise& h = estimate->horizontal.noise;
  const CvAxisNoise& z = estimate->vertical.noise;
  NoiseParameters<double>& noise = estimate->noise;
  noise.r_sigma << h.position_sigma_m, h.position_sigma_m, z.position_sigma_m,
      h.velocity_sigma_mps, h.velocity_sigma_mps, z.velocity_sigma_mps;
  noise.sigma_vw << h.acceleration_sigma, h.acceleration_sigma, z.acceleration_sigma;
  noise.sigma_jw = kJerkPerAcceleration * noise.sigma_vw;
}

TrackNoiseEstimate Unfitted(const CartesianTrack& track) {
  TrackNoiseEstimate estimate;
  const double median_s = MedianPositiveIntervalS(track);
  if (median_s > 0.0) {
    estimate.median_interval_s = std::max(0.1, std::round(median_s * 10.0) / 10.0);
  }
  return estimate;
}

}  // namespace

TrackNoiseEstimate EstimateTrackNoise(const CartesianTrack& track, double gap_floor_s) {
  TrackNoiseEstimate estimate = Unfitted(track);
  if (track.samples.size() < static_cast<size_t>(kMinMessagesToFit)) return estimate;
  const double gap_s = TrackGapS(track, gap_floor_s);
  estimate.fitted = true;
  estimate.horizontal = FitCvAxisNoise(track, {0, 1}, gap_s);
  estimate.vertical = FitCvAxisNoise(track, {2}, gap_s);
  SetNoiseFromFits(&estimate);
  return estimate;
}

TrackNoiseEstimate EstimateCheckedTrackNoise(const CartesianTrack& track, double gap_floor_s,
                                             CartesianTrack* checked,
                                             VelocityVerdicts* verdicts_out) {
  TrackNoiseEstimate estimate = EstimateTrackNoise(track, gap_floor_s);
  VelocityVerdicts verdicts = CheckVelocitiesAndRefine(track, gap_floor_s, &estimate, checked);
  if (verdicts_out != nullptr) *verdicts_out = std::move(verdicts);
  return estimate;
}

VelocityVerdicts CheckVelocitiesAndRefine(const CartesianTrack& track, double gap_floor_s,
                                          TrackNoiseEstimate* estimate, CartesianTrack* checked) {
  if (!estimate->fitted) return VelocityVerdicts();
  VelocityVerdicts verdicts =
      FindContradictedVelocities(track, estimate->noise.r_sigma(0), estimate->noise.r_sigma(2),
                                 TrackGapS(track, gap_floor_s));
  if (verdicts.counts.any()) {
    if (checked != &track) *checked = track;
    LeaveOutVelocities(verdicts, checked);
    *estimate = RefineTrackNoise(*checked, *estimate, gap_floor_s);
  }
  estimate->contradicted = verdicts.counts;
  return verdicts;
}

TrackNoiseEstimate RefineTrackNoise(const CartesianTrack& track,
                                    const TrackNoiseEstimate& previous, double gap_floor_s) {
  if (!previous.fitted) return EstimateTrackNoise(track, gap_floor_s);
  TrackNoiseEstimate estimate = Unfitted(track);
  if (track.samples.size() < static_cast<size_t>(kMinMessagesToFit)) return estimate;
  const double gap_s = TrackGapS(track, gap_floor_s);
  estimate.fitted = true;
  estimate.horizontal = RefineCvAxisNoise(track, {0, 1}, gap_s, previous.horizontal.noise);
  estimate.vertical = RefineCvAxisNoise(track, {2}, gap_s, previous.vertical.noise);
  SetNoiseFromFits(&estimate);
  return estimate;
}

double SmootherProcessNoiseFactor(const TrackNoiseEstimate& estimate) {
  return estimate.fitted && estimate.median_interval_s >= kSmootherSparseIntervalS
             ? kSmootherSparseProcessNoiseFactor
             : 1.0;
}

NoiseParameters<double> SmootherNoise(const TrackNoiseEstimate& estimate) {
  NoiseParameters<double> noise = estimate.noise;
  const double factor = SmootherProcessNoiseFactor(estimate);
  for (int axis = 0; axis < 2; ++axis) {
    noise.sigma_vw(axis) *= factor;
    noise.sigma_jw(axis) *= factor;
  }
  return noise;
}

}  // namespace adsbtrack
