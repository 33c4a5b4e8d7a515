// Lines out of a byte stream that arrives in arbitrary chunks (the live tracker's reads of
// a socket or standard input, core/live/feed_loop.h).
//
// Bytes(chunk) hands every line completed by the chunk to the sink, without its '\n':
// straight from the chunk when the line lies inside it, through `carry_` when it started in
// an earlier chunk. Cut() ends the stream (end of input, lost connection). Per line, the
// sink gets exactly one of:
//   Line(text)           at most kMaxLineBytes bytes, no '\n' in it (a '\r' is the sink's);
//   RejectLongLine()     a line longer than kMaxLineBytes, counted once and discarded up to
//                        its '\n' (the carry never holds more than kMaxLineBytes);
//   RejectPartialLine()  the cut-off tail at Cut(), when it is not blank (spaces, tabs, CR).
// Invariant (tests/fuzz: fuzz_line_splitter): the calls do not depend on where the chunks
// are cut; any split of the same bytes gives the same sequence.
//
// Sink: void Line(std::string_view); void RejectLongLine(); void RejectPartialLine().
#pragma once

#include <cstddef>
#include <cstring>
#include <string>
#include <string_view>

namespace adsbtrack {

template <class Sink>
class LineSplitter {
 public:
  LineSplitter(Sink* sink, std::size_t max_line_bytes)
      : sink_(sink), max_line_bytes_(max_line_bytes) {}

  void Bytes(const char* data, std::size_t size) {
    const char* end = data + size;
    while (data < end) {
      const char* newline =
          static_cast<const char*>(std::memchr(data, '\n', static_cast<std::size_t>(end - data)));
      if (newline == nullptr) {
        Tail(data, end);
        return;
      }
      const auto length = static_cast<std::size_t>(newline - data);
      if (discarding_) {
        discarding_ = false;
      } else if (!carry_.empty()) {
        if (carry_.size() + length > max_line_bytes_) {
          sink_->RejectLongLine();
        } else {
          carry_.append(data, newline);
          sink_->Line(carry_);
        }
        carry_.clear();
      } else if (length > max_line_bytes_) {
        sink_->RejectLongLine();
      } else {
        sink_->Line(std::string_view(data, length));
      }
      data = newline + 1;
    }
  }

  // The input ended or the connection was lost: a cut-off line is a reject.
  void Cut() {
    if (!carry_.empty() && carry_.find_first_not_of(" \t\r") != std::string::npos) {
      sink_->RejectPartialLine();
    }
    carry_.clear();
    discarding_ = false;
  }

  std::size_t carried_bytes() const { return carry_.size(); }

 private:
  void Tail(const char* data, const char* end) {
    if (discarding_) return;
    if (carry_.size() + static_cast<std::size_t>(end - data) > max_line_bytes_) {
      sink_->RejectLongLine();
      carry_.clear();
      discarding_ = true;
      return;
    }
    carry_.append(data, end);
  }

  Sink* sink_;
  std::size_t max_line_bytes_;
  std::string carry_;
  bool discarding_ = false;  // inside an over-long line, already counted
};

}  // namespace adsbtrack
