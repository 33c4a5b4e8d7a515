#include "tuning/last_point_cache.h"

#include <algorithm>
#include <cstring>

namespace adsbtrack {

LastPointCache::LastPointCache(ceres::CostFunction* wrapped) : wrapped_(wrapped) {
  set_num_residuals(wrapped_->num_residuals());
  *mutable_parameter_block_sizes() = wrapped_->parameter_block_sizes();
  point_.resize(static_cast<size_t>(wrapped_->parameter_block_sizes().at(0)));
  residuals_.resize(static_cast<size_t>(num_residuals()));
  jacobian_.resize(residuals_.size() * point_.size());
}

bool LastPointCache::Evaluate(double const* const* parameters, double* residuals,
                              double** jacobians) const {
  const bool wants_jacobian = jacobians != nullptr && jacobians[0] != nullptr;
  // Residuals alone come from the wrapped function's double pass, never from a stored Jet
  // pass: its values can differ in the last bits, and the solve is meant to be identical.
  if (!wants_jacobian) return wrapped_->Evaluate(parameters, residuals, jacobians);
  const size_t point_bytes = point_.size() * sizeof(double);
  if (has_point_ && std::memcmp(parameters[0], point_.data(), point_bytes) == 0) {
    ++hits_;
  } else {
    has_point_ = false;
    double* cache_jacobians[] = {jacobian_.data()};
    if (!wrapped_->Evaluate(parameters, residuals_.data(), cache_jacobians)) return false;
    std::memcpy(point_.data(), parameters[0], point_bytes);
    has_point_ = true;
  }
  std::copy(residuals_.begin(), residuals_.end(), residuals);
  std::copy(jacobian_.begin(), jacobian_.end(), jacobians[0]);
  return true;
}

}  // namespace adsbtrack
