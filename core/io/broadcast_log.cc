#include "core/io/broadcast_log.h"

#include <algorithm>
#include <utility>

namespace adsbtrack {
namespace {

// Index of the change in force at t_s: the last with time <= t_s, else the first.
template <class Changes>
size_t InForce(const Changes& changes, double t_s) {
  const auto after = std::upper_bound(changes.begin(), changes.end(), t_s,
                                      [](double t, const auto& c) { return t < c.t_s; });
  return after == changes.begin() ? 0 : static_cast<size_t>(after - changes.begin()) - 1;
}

// The most frequent of `tally`; a tie goes to the larger sigma (unknown: the largest).
BroadcastSigma Mode(const std::vector<std::pair<BroadcastSigma, size_t>>& tally) {
  BroadcastSigma best;
  size_t best_count = 0;
  const auto larger = [](const BroadcastSigma& a, const BroadcastSigma& b) {
    if (!a.known()) return b.known();
    return b.known() && a.sigma > b.sigma;
  };
  for (const auto& [sigma, count] : tally) {
    if (count > best_count || (count == best_count && larger(sigma, best))) {
      best = sigma;
      best_count = count;
    }
  }
  return best;
}

void Count(const BroadcastSigma& sigma, std::vector<std::pair<BroadcastSigma, size_t>>* tally) {
  for (auto& entry : *tally) {
    if (entry.first == sigma) {
      ++entry.second;
      return;
    }
  }
  tally->emplace_back(sigma, 1);
}

}  // namespace

void BroadcastLog::Add(const std::string& icao24, double t_s, const BroadcastSigmas& sigmas) {
  std::vector<Change>& changes = aircraft_[icao24];
  if (changes.empty() || t_s >= changes.back().t_s) {
    if (!changes.empty() && changes.back().sigmas == sigmas) return;
    changes.push_back({t_s, sigmas});
    ++change_points_;
    return;
  }
  // Earlier than the last change (a receiver counter slightly out of order): in place.
  const size_t at = InForce(changes, t_s);
  if (changes[at].t_s <= t_s && changes[at].sigmas == sigmas) return;
  const auto where = std::upper_bound(changes.begin(), changes.end(), t_s,
                                      [](double t, const Change& c) { return t < c.t_s; });
  changes.insert(where, {t_s, sigmas});
  ++change_points_;
}

BroadcastSigmas BroadcastLog::ForTrack(const std::string& icao24,
                                       const std::vector<double>& times_s) const {
  const auto found = aircraft_.find(icao24);
  if (found == aircraft_.end() || found->second.empty()) return BroadcastSigmas();
  const std::vector<Change>& changes = found->second;
  std::vector<std::pair<BroadcastSigma, size_t>> position, velocity;
  for (const double t_s : times_s) {
    const BroadcastSigmas& sigmas = changes[InForce(changes, t_s)].sigmas;
    Count(sigmas.position, &position);
    Count(sigmas.velocity, &velocity);
  }
  return {Mode(position), Mode(velocity)};
}

}  // namespace adsbtrack
