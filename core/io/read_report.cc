#include "core/io/read_report.h"

#include <glog/logging.h>

#include "core/util/errors.h"

namespace adsbtrack {

void ReadReport::Skip(const std::string& file, int line, const std::string& field,
                      const std::string& reason) {
  ++rows_skipped;
  ++skipped_by_reason[reason];
  if (static_cast<int>(skipped_lines.size()) < kMaxListedLines) skipped_lines.push_back(line);
  if (rows_skipped <= kMaxLogged) {
    LOG(WARNING) << InputError::Format(file, line, field, reason) << " (row skipped)";
  } else if (rows_skipped == kMaxLogged + 1) {
    LOG(WARNING) << file << ": more rows skipped; only the first " << kMaxLogged
                 << " are logged";
  }
}

void ReadReport::LogSummary(const std::string& file) const {
  if (rows_skipped == 0 && duplicates == 0 && out_of_order == 0 && clock_outliers == 0 &&
      clock_restarts == 0) {
    return;
  }
  LOG(WARNING) << file << ": " << rows_read << " rows, " << rows_used << " used, "
               << rows_skipped << " skipped, " << duplicates << " duplicate, "
               << out_of_order << " out-of-order and " << clock_outliers
               << " off-clock messages dropped; " << clock_restarts
               << " restarts on a clock stepped back";
}

}  // namespace adsbtrack
