#include "core/io/feed_reader.h"

#include <glog/logging.h>

#include "core/util/errors.h"

namespace adsbtrack {

void CheckFeedRead(const std::string& name, const FeedReport& r, bool kept_nothing,
                   const char* nothing_usable) {
  LOG(INFO) << r.Summary();
  if (kept_nothing) {
    throw InputError(name, 0, "", r.NothingUsable(nothing_usable));
  }
}

}  // namespace adsbtrack
