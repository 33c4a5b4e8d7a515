#include "core/noise/online_track_noise.h"

#include "core/noise/track_noise_estimate.h"

namespace adsbtrack {

OnlineTrackNoise::OnlineTrackNoise(const NoiseParameters<double>& defaults) : noise_(defaults) {
  window_.reserve(kOnlineNoiseWindow);
}

void OnlineTrackNoise::Observe(size_t, const CartesianSample& sample, const ImmFilter<double>&) {
  if (window_.size() < static_cast<size_t>(kOnlineNoiseWindow)) {
    window_.push_back({sample.t_s, sample.obs});
  } else {
    window_[next_] = {sample.t_s, sample.obs};
    next_ = (next_ + 1) % window_.size();
  }
  ++since_estimate_;
  // The window and since_estimate_ grow together from a restart: the first estimate after
  // kOnlineFirstEstimate messages, then every kOnlineReestimateEvery.
  const int due = estimated_since_restart_ ? kOnlineReestimateEvery : kOnlineFirstEstimate;
  if (since_estimate_ < due) return;
  // The window in time order (oldest at next_ once it is full), in one scratch track per
  // thread: no allocation per estimate, and no copy of the track per aircraft.
  thread_local CartesianTrack recent;
  recent.samples.resize(window_.size());
  for (size_t i = 0; i < window_.size(); ++i) {
    const Message& m = window_[(next_ + i) % window_.size()];
    recent.samples[i].t_s = m.t_s;
    recent.samples[i].obs = m.obs;
  }
  // The first estimate is a full fit; later ones refine the last (a tenth of the passes).
  estimate_ = RefineTrackNoise(recent, estimate_);
  noise_ = estimate_.noise;
  since_estimate_ = 0;
  estimated_since_restart_ = true;
  ++estimates_;
}

void OnlineTrackNoise::Reset() {
  window_.clear();
  next_ = 0;
  since_estimate_ = 0;
  estimated_since_restart_ = false;
}

}  // namespace adsbtrack
