#include "core/noise/online_track_noise.h"

#include "core/noise/track_noise_estimate.h"
#include "core/noise/velocity_consistency.h"
#include "core/track/track_gap.h"

namespace adsbtrack {

OnlineTrackNoise::OnlineTrackNoise(const NoiseParameters<double>& defaults) : noise_(defaults) {
  window_.reserve(kOnlineNoiseWindow);
  evidence_.reserve(kOnlineTrustEvidence);
}

namespace {

// `ring` (oldest at `next` once full) in time order, in `track`.
template <class Ring>
void Unroll(const Ring& ring, size_t next, CartesianTrack* track) {
  track->samples.resize(ring.size());
  for (size_t i = 0; i < ring.size(); ++i) {
    const auto& m = ring[(next + i) % ring.size()];
    track->samples[i].t_s = m.t_s;
    track->samples[i].obs = m.obs;
  }
}

template <class Ring, class Message>
void Push(const Message& m, size_t capacity, Ring* ring, size_t* next) {
  if (ring->size() < capacity) {
    ring->push_back(m);
  } else {
    (*ring)[*next] = m;
    *next = (*next + 1) % ring->size();
  }
}

constexpr double kGapFloorS = 30.0;  // RefineTrackNoise's default floor

}  // namespace

void OnlineTrackNoise::CheckTrust() {
  thread_local CartesianTrack evidence;
  Unroll(evidence_, evidence_next_, &evidence);
  const VelocityVerdicts verdicts =
      FindContradictedVelocities(evidence, noise_.r_sigma(0), noise_.r_sigma(2),
                                 TrackGapS(evidence, kGapFloorS));
  untrusted_ = UntrustedBits(verdicts.counts);
}

bool OnlineTrackNoise::Screen(CartesianSample* sample) {
  screened_t_s_ = sample->t_s;
  screened_obs_ = sample->obs;
  return LeaveOutComponents(untrusted_, &sample->obs) != 0;
}

void OnlineTrackNoise::Observe(size_t, const CartesianSample& sample, const ImmFilter<double>&) {
  // The message as received when Screen saw it (its time is the screened one's).
  const Vector6d& obs = sample.t_s == screened_t_s_ ? screened_obs_ : sample.obs;
  Push(Message{sample.t_s, obs}, kOnlineNoiseWindow, &window_, &next_);
  Push(Message{sample.t_s, obs}, kOnlineTrustEvidence, &evidence_, &evidence_next_);
  if (++since_trust_check_ >= kOnlineTrustCheckEvery) {
    since_trust_check_ = 0;
    CheckTrust();
  }
  ++since_estimate_;
  // The window and since_estimate_ grow together from a restart: the first estimate after
  // kOnlineFirstEstimate messages, then every kOnlineReestimateEvery.
  const int due = estimated_since_restart_ ? kOnlineReestimateEvery : kOnlineFirstEstimate;
  if (since_estimate_ < due) return;
  // The window in time order (oldest at next_ once it is full), in one scratch track per
  // thread: no allocation per estimate, and no copy of the track per aircraft.
  thread_local CartesianTrack recent;
  Unroll(window_, next_, &recent);
  // The first estimate is a full fit; later ones refine the last (a tenth of the passes).
  estimate_ = RefineTrackNoise(recent, estimate_);
  // The velocity check, as EstimateCheckedTrackNoise makes it over a whole track (`recent` is
  // scratch: it may lose the contradicted velocities in place).
  CheckVelocitiesAndRefine(recent, kGapFloorS, &estimate_, &recent);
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
