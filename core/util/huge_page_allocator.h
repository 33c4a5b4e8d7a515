// std::allocator replacement for the per-message arrays of a flight (messages, samples,
// estimate rows, a CSV file's text and line index), asking the kernel for transparent huge
// pages on large blocks.
//
// A 10^5-message flight holds ~50 MB in these arrays: with 4 KB pages, filling them costs one page
// fault per 4 KB, a large share of `adsbtrack filter`'s run time (docs/design.md, "Evidence: tuning
// and speed"). Blocks of at least kHugeThresholdBytes are aligned to 2 MB and advised with
// madvise(MADV_HUGEPAGE) (THP in "madvise" mode, Debian's default); where THP is off the advice
// fails harmlessly and the block is an ordinary one. Smaller blocks use operator new.
// The threshold is 1 MB: a block rounds up to whole 2 MB pages (a 1 MB block occupies 2 MB
// of memory), against 256 page faults saved per MB.
// Stateless: all instances compare equal.
#pragma once

#include <sys/mman.h>

#include <cstddef>
#include <cstdlib>
#include <limits>
#include <new>

namespace adsbtrack {

template <typename T>
class HugePageAllocator {
 public:
  using value_type = T;
  static constexpr size_t kHugePageBytes = size_t{2} << 20;
  static constexpr size_t kHugeThresholdBytes = size_t{1} << 20;

  HugePageAllocator() noexcept = default;
  template <typename U>
  HugePageAllocator(const HugePageAllocator<U>&) noexcept {}  // NOLINT: rebinding

  T* allocate(size_t n) {
    if (n > std::numeric_limits<size_t>::max() / sizeof(T)) throw std::bad_array_new_length();
    const size_t bytes = n * sizeof(T);
    if (bytes < kHugeThresholdBytes) {
      return static_cast<T*>(::operator new(bytes, std::align_val_t(alignof(T))));
    }
    const size_t rounded = (bytes + kHugePageBytes - 1) / kHugePageBytes * kHugePageBytes;
    void* block = std::aligned_alloc(kHugePageBytes, rounded);
    if (block == nullptr) throw std::bad_alloc();
    madvise(block, rounded, MADV_HUGEPAGE);  // advisory: failure leaves 4 KB pages
    return static_cast<T*>(block);
  }

  void deallocate(T* block, size_t n) noexcept {
    if (n * sizeof(T) < kHugeThresholdBytes) {
      ::operator delete(block, std::align_val_t(alignof(T)));
    } else {
      std::free(block);
    }
  }
};

template <typename T, typename U>
bool operator==(const HugePageAllocator<T>&, const HugePageAllocator<U>&) noexcept {
  return true;
}
template <typename T, typename U>
bool operator!=(const HugePageAllocator<T>&, const HugePageAllocator<U>&) noexcept {
  return false;
}

}  // namespace adsbtrack
