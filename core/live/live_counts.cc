#include "core/live/live_counts.h"

#include <sstream>

namespace adsbtrack {

int64_t LiveCounts::rejected() const {
  int64_t total = positions_without_velocity + duplicates + out_of_order + unprojectable +
                  filter_failures + partial_lines + long_lines;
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
  reason("unprojectable", unprojectable);
  reason("filter failure", filter_failures);
  reason("partial line", partial_lines);
  reason("line too long", long_lines);
  if (!first) out << ")";
  out << " pending " << pending_positions;
  return out.str();
}

}  // namespace adsbtrack
