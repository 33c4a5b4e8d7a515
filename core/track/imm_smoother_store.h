// What the IMM smoother's backward pass (core/estimation/imm_smoother.h) reads of each
// forward step, packed: per step k the filtered x_cv, x_cj, the upper triangles of P_cv and
// P_cj, log mu and dt_k; the noise parameters once per run of equal values. Get(k) gives
// back exactly (bit for bit) what Append was given, so the smoother's output does not
// depend on whether its inputs came through the store.
//
// Layout per step (PackedStep): 6 + 12 + 21 + 78 + 2 + 1 = 120 doubles = 960 bytes, against
// 1,704 bytes for ImmSmootherInput<double> (full 12 x 12 covariances and the 12 sigmas).
// A covariance whose lower triangle is not the bitwise mirror of its upper one also keeps
// its strict lower triangles in a side table (15 + 66 doubles and the step index), so that
// the store is exact for any input; the filter mirrors every covariance it outputs
// (kalman.h's update, the models' PredictCovariance), so for its steps the table stays
// empty. The noise is stored once per run of steps with the same 12 sigmas (ConstantNoise:
// one run per track; an adaptive provider: up to one per step).
// Invariant: after ShrinkToFit, BytesUsed() (the vectors' capacity) is at most
// kMaxBytesPerStep = 960 + 656 + 112 = 1,728 bytes per appended step, and 960 bytes per step
// plus 112 per noise run when every covariance is symmetric. The steps are reserved up
// front; the side tables grow by doubling until ShrinkToFit.
#pragma once

#include <cstddef>
#include <cstring>
#include <vector>

#include "core/estimation/imm_filter.h"
#include "core/estimation/noise_parameters.h"
#include "core/util/huge_page_allocator.h"

namespace adsbtrack {

class ImmSmootherStore {
 public:
  static constexpr int kCvDim = ConstantVelocity::kDim;
  static constexpr int kCjDim = ConstantJerk::kDim;
  static constexpr int kCvUpper = kCvDim * (kCvDim + 1) / 2;    // 21
  static constexpr int kCjUpper = kCjDim * (kCjDim + 1) / 2;    // 78
  static constexpr int kCvStrictLower = kCvUpper - kCvDim;      // 15
  static constexpr int kCjStrictLower = kCjUpper - kCjDim;      // 66

  struct PackedStep {
    double x_cv[kCvDim];
    double x_cj[kCjDim];
    double p_cv_upper[kCvUpper];  // column by column, rows 0..j of column j
    double p_cj_upper[kCjUpper];
    double log_mu[kNumModels];
    double dt_s;  // t_k - t_{k-1}, seconds (0 for k = 0)
  };
  struct StrictLower {  // a step whose covariances are not bitwise symmetric
    size_t k;
    double p_cv[kCvStrictLower];  // column by column, rows j+1..n-1 of column j
    double p_cj[kCjStrictLower];
  };
  struct NoiseRun {  // steps first_k, first_k + 1, ... up to the next run's first_k
    size_t first_k;
    NoiseParameters<double> noise;
  };

  // Worst case per step: a packed step, a strict-lower entry and a noise run.
  static constexpr size_t kMaxBytesPerStep =
      sizeof(PackedStep) + sizeof(StrictLower) + sizeof(NoiseRun);
  static_assert(sizeof(PackedStep) == 960 && kMaxBytesPerStep == 1728,
                "the header's byte counts");

  ImmSmootherStore() = default;
  explicit ImmSmootherStore(size_t steps) { steps_.reserve(steps); }

  size_t size() const { return steps_.size(); }

  // Step k = size(): the filter's state after step k, dt_k and the noise in force for it.
  void Append(const ImmFilterState<double>& filtered, double dt_s,
              const NoiseParameters<double>& noise) {
    const size_t k = steps_.size();
    PackedStep step;  // every field is written below
    std::memcpy(step.x_cv, filtered.x_cv.data(), sizeof(step.x_cv));
    std::memcpy(step.x_cj, filtered.x_cj.data(), sizeof(step.x_cj));
    std::memcpy(step.log_mu, filtered.log_mu.data(), sizeof(step.log_mu));
    step.dt_s = dt_s;
    PackUpper(filtered.p_cv, step.p_cv_upper);
    PackUpper(filtered.p_cj, step.p_cj_upper);
    steps_.push_back(step);
    if (!IsBitwiseSymmetric(filtered.p_cv) || !IsBitwiseSymmetric(filtered.p_cj)) {
      StrictLower& lower = lower_.emplace_back();
      lower.k = k;
      PackStrictLower(filtered.p_cv, lower.p_cv);
      PackStrictLower(filtered.p_cj, lower.p_cj);
    }
    if (noise_.empty() || !SameBits(noise_.back().noise, noise)) noise_.push_back({k, noise});
  }

  // Step k as it was appended (k < size()).
  void Get(size_t k, ImmFilterState<double>* filtered, double* dt_s,
           NoiseParameters<double>* noise) const {
    const PackedStep& step = steps_[k];
    std::memcpy(filtered->x_cv.data(), step.x_cv, sizeof(step.x_cv));
    std::memcpy(filtered->x_cj.data(), step.x_cj, sizeof(step.x_cj));
    std::memcpy(filtered->log_mu.data(), step.log_mu, sizeof(step.log_mu));
    *dt_s = step.dt_s;
    UnpackUpper(step.p_cv_upper, &filtered->p_cv);
    UnpackUpper(step.p_cj_upper, &filtered->p_cj);
    const StrictLower* lower = FindLower(k);
    if (lower != nullptr) {
      UnpackStrictLower(lower->p_cv, &filtered->p_cv);
      UnpackStrictLower(lower->p_cj, &filtered->p_cj);
    }
    *noise = FindNoise(k);
  }

  // Bytes held (capacity, not size).
  size_t BytesUsed() const {
    return steps_.capacity() * sizeof(PackedStep) + lower_.capacity() * sizeof(StrictLower) +
           noise_.capacity() * sizeof(NoiseRun);
  }
  size_t asymmetric_steps() const { return lower_.size(); }
  size_t noise_runs() const { return noise_.size(); }

  // Drops what the vectors hold beyond their size (after the last Append).
  void ShrinkToFit() {
    steps_.shrink_to_fit();
    lower_.shrink_to_fit();
    noise_.shrink_to_fit();
  }

 private:
  template <int n>
  using Matrix = Eigen::Matrix<double, n, n>;

  static bool SameBits(const double& a, const double& b) {
    return std::memcmp(&a, &b, sizeof(double)) == 0;
  }
  static bool SameBits(const NoiseParameters<double>& a, const NoiseParameters<double>& b) {
    return std::memcmp(a.sigma_vw.data(), b.sigma_vw.data(), sizeof(double) * 3) == 0 &&
           std::memcmp(a.sigma_jw.data(), b.sigma_jw.data(), sizeof(double) * 3) == 0 &&
           std::memcmp(a.r_sigma.data(), b.r_sigma.data(), sizeof(double) * 6) == 0;
  }
  template <int n>
  static bool IsBitwiseSymmetric(const Matrix<n>& p) {
    for (int j = 0; j < n; ++j) {
      for (int i = j + 1; i < n; ++i) {
        if (!SameBits(p(i, j), p(j, i))) return false;
      }
    }
    return true;
  }
  template <int n>
  static void PackUpper(const Matrix<n>& p, double* out) {
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i <= j; ++i) *out++ = p(i, j);
    }
  }
  // Sets the upper triangle and mirrors it into the lower.
  template <int n>
  static void UnpackUpper(const double* in, Matrix<n>* p) {
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i <= j; ++i) {
        (*p)(i, j) = *in;
        (*p)(j, i) = *in;
        ++in;
      }
    }
  }
  template <int n>
  static void PackStrictLower(const Matrix<n>& p, double* out) {
    for (int j = 0; j < n; ++j) {
      for (int i = j + 1; i < n; ++i) *out++ = p(i, j);
    }
  }
  template <int n>
  static void UnpackStrictLower(const double* in, Matrix<n>* p) {
    for (int j = 0; j < n; ++j) {
      for (int i = j + 1; i < n; ++i) (*p)(i, j) = *in++;
    }
  }
  const StrictLower* FindLower(size_t k) const {
    size_t lo = 0, hi = lower_.size();  // first entry with entry.k >= k
    while (lo < hi) {
      const size_t mid = lo + (hi - lo) / 2;
      if (lower_[mid].k < k) {
        lo = mid + 1;
      } else {
        hi = mid;
      }
    }
    return lo < lower_.size() && lower_[lo].k == k ? &lower_[lo] : nullptr;
  }
  const NoiseParameters<double>& FindNoise(size_t k) const {
    size_t lo = 0, hi = noise_.size();  // first run with first_k > k; the one before holds k
    while (lo < hi) {
      const size_t mid = lo + (hi - lo) / 2;
      if (noise_[mid].first_k <= k) {
        lo = mid + 1;
      } else {
        hi = mid;
      }
    }
    return noise_[lo - 1].noise;
  }

  // Transparent huge pages for the per-step arrays (core/util/huge_page_allocator.h): filling
  // 10^6 steps' 960 MB with 4 KB pages is 234,000 page faults.
  std::vector<PackedStep, HugePageAllocator<PackedStep>> steps_;
  std::vector<StrictLower, HugePageAllocator<StrictLower>> lower_;  // by ascending k
  std::vector<NoiseRun, HugePageAllocator<NoiseRun>> noise_;  // ascending first_k; [0] is 0
};

}  // namespace adsbtrack
