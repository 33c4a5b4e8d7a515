#include "core/live/live_counts.h"

#include <sstream>

namespace adsbtrack {

bool IsUnusedModesOutcome(modes::Outcome outcome) {
  switch (outcome) {
    case modes::Outcome::kUnsupportedDf:
    case modes::Outcome::kUnsupportedTypeCode:
    case modes::Outcome::kUnsupportedSubtype:
    case modes::Outcome::kUnsupportedVersion:
    case modes::Outcome::kVelocityUnavailable:
      return true;
    default:
      return false;
  }
}

namespace {

// The Mode S outcomes counted as ignored (unused) or as rejected.
int64_t ModesOutcomes(const std::array<int64_t, modes::kOutcomeCount>& counts, bool unused) {
  int64_t total = 0;
  for (std::size_t i = 0; i < modes::kOutcomeCount; ++i) {
    if (IsUnusedModesOutcome(static_cast<modes::Outcome>(i)) == unused) total += counts[i];
  }
  return total;
}

}  // namespace

int64_t LiveCounts::ignored() const {
  return ignored_records + on_ground + mode_ac + ModesOutcomes(modes_outcomes, true);
}

int64_t LiveCounts::rejected() const {
  int64_t total = positions_without_velocity + duplicates + out_of_order + unprojectable +
                  filter_failures + clock_outliers + partial_lines + long_lines + malformed_frames +
                  ModesOutcomes(modes_outcomes, false);
  for (const int64_t count : skipped) total += count;
  return total;
}

std::string LiveCounts::Summary() const {
  std::ostringstream out;
  out << "in " << lines_in << " out " << estimates_out << " velocity " << velocity_records
      << " ignored " << ignored() << " rejected " << rejected();
  bool first = true;
  const auto reason = [&](const char* name, int64_t count) {
    if (count == 0) return;
    out << (first ? " (" : ", ") << name << " " << count;
    first = false;
  };
  for (std::size_t i = 0; i < kSkipReasonCount; ++i) {
    reason(SkipReasonName(static_cast<SkipReason>(i)), skipped[i]);
  }
  reason("position without velocity", positions_without_velocity);
  reason("duplicate", duplicates);
  reason("out of order", out_of_order);
  reason("off the aircraft's clock", clock_outliers);
  reason("unprojectable", unprojectable);
  reason("filter failure", filter_failures);
  reason("partial line", partial_lines);
  reason("line too long", long_lines);
  reason("malformed frame", malformed_frames);
  for (std::size_t i = 0; i < modes::kOutcomeCount; ++i) {
    const auto outcome = static_cast<modes::Outcome>(i);
    if (!IsUnusedModesOutcome(outcome)) reason(modes::OutcomeName(outcome), modes_outcomes[i]);
  }
  if (!first) out << ")";
  out << " pending " << pending_positions;
  return out.str();
}

std::string FilterHealth(const LiveCounts& c) {
  std::ostringstream out;
  bool first = true;
  const auto count = [&](const char* name, int64_t value) {
    if (value == 0) return;
    out << (first ? "; filter: " : ", ") << name << " " << value;
    first = false;
  };
  count("gap restarts", c.reinitialisations);
  count("divergence resets", c.divergence_resets);
  count("non-finite resets", c.non_finite_resets);
  count("physical-limit resets", c.physical_limit_resets);
  count("initiation restarts", c.initiation_restarts);
  count("gated", c.gated_messages);
  count("components left out", c.rejected_components);
  return out.str();
}

}  // namespace adsbtrack
