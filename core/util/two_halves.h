// Data parallelism over independent items on two cores (the machine the project targets).
//
// ForTwoHalves(n, parallel_from, range) calls range(begin, end, half) for the contiguous
// halves [0, n/2) (half 0, this thread) and [n/2, n) (half 1, a second thread) when
// n >= parallel_from, otherwise range(0, n, 0) once on this thread. The second thread is
// always joined before returning or throwing. If both halves throw, the first half's
// exception is the one rethrown: an error about an earlier item wins, as in a sequential
// loop that stops at the first error.
#pragma once

#include <cstddef>
#include <exception>
#include <thread>

namespace adsbtrack {

// Below this many items of about a microsecond each (a CSV row, a projected message), one
// thread: starting and joining the second one costs ~0.1 ms.
constexpr size_t kTwoHalvesFrom = 8192;

template <class Range>
void ForTwoHalves(size_t n, size_t parallel_from, const Range& range) {
  if (n < parallel_from) {
    range(size_t{0}, n, 0);
    return;
  }
  const size_t half = n / 2;
  std::exception_ptr second_error;
  std::thread second([&] {
    try {
      range(half, n, 1);
    } catch (...) {
      second_error = std::current_exception();
    }
  });
  try {
    range(size_t{0}, half, 0);
  } catch (...) {
    second.join();
    throw;
  }
  second.join();
  if (second_error) std::rethrow_exception(second_error);
}

}  // namespace adsbtrack
