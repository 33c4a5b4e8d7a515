// A first-in first-out hand-over of items between two threads, holding at most `capacity`
// of them, so that a fast producer waits for a slow consumer instead of filling memory
// (the stages of the streaming `filter`, core/pipeline/filter_stream.h).
//
// Protocol: one producer Pushes and then Closes (with the exception that stopped it, if
// any); one consumer Pops until Pop returns false (closed and drained), and Pop rethrows
// the producer's exception once the items before it are drained. A consumer that gives up
// Cancels: from then on Push returns false at once and drops the item, so the producer
// never blocks on a consumer that is gone.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <exception>
#include <mutex>
#include <utility>

namespace adsbtrack {

template <class T>
class BoundedQueue {
 public:
  explicit BoundedQueue(size_t capacity) : capacity_(capacity > 0 ? capacity : 1) {}

  // Blocks while `capacity` items wait; false when the consumer cancelled.
  bool Push(T item) {
    std::unique_lock<std::mutex> lock(mutex_);
    not_full_.wait(lock, [&] { return items_.size() < capacity_ || cancelled_; });
    if (cancelled_) return false;
    items_.push_back(std::move(item));
    not_empty_.notify_one();
    return true;
  }

  // Blocks while empty and open; false at the end; the producer's exception once drained.
  bool Pop(T* item) {
    std::unique_lock<std::mutex> lock(mutex_);
    not_empty_.wait(lock, [&] { return !items_.empty() || closed_; });
    if (items_.empty()) {
      if (error_) std::rethrow_exception(error_);
      return false;
    }
    *item = std::move(items_.front());
    items_.pop_front();
    not_full_.notify_one();
    return true;
  }

  // Pop without waiting: kItem (moved to *item), kEmpty (open, nothing waiting) or kEnd
  // (closed and drained; the producer's exception is rethrown as Pop does).
  enum class TryResult { kItem, kEmpty, kEnd };
  TryResult TryPop(T* item) {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (items_.empty()) {
      if (!closed_) return TryResult::kEmpty;
      if (error_) std::rethrow_exception(error_);
      return TryResult::kEnd;
    }
    *item = std::move(items_.front());
    items_.pop_front();
    not_full_.notify_one();
    return TryResult::kItem;
  }

  void Close(std::exception_ptr error = nullptr) {
    const std::lock_guard<std::mutex> lock(mutex_);
    closed_ = true;
    error_ = error;
    not_empty_.notify_all();
  }

  void Cancel() {
    const std::lock_guard<std::mutex> lock(mutex_);
    cancelled_ = true;
    items_.clear();
    not_full_.notify_all();
  }

 private:
  const size_t capacity_;
  std::mutex mutex_;
  std::condition_variable not_full_, not_empty_;
  std::deque<T> items_;
  bool closed_ = false;
  bool cancelled_ = false;
  std::exception_ptr error_;
};

}  // namespace adsbtrack
