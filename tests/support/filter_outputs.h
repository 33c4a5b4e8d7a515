// What the tests comparing two `filter` paths share: an input file's bytes, a request for
// a method, and the two documents a run writes (estimate CSV and metrics JSON).
#pragma once

#include <string>

#include "core/pipeline/filter_job.h"
#include "tests/support/text_file.h"

namespace adsbtrack::testing {

struct FilterOutput {
  std::string csv;
  std::string metrics;
};

// `method` with the documented default parameters (with_params) or without parameters.
inline FilterRequest Request(const std::string& method, bool with_params, bool smooth = false) {
  FilterRequest request;
  request.method = method;
  if (with_params) {
    request.params = ImmParameters();
    request.params_source = "given";
  }
  request.smooth = smooth;
  return request;
}

}  // namespace adsbtrack::testing
