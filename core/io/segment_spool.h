// The streaming `filter`'s store for feed segments (core/pipeline/feed_stream.h): the messages a
// FeedSegmenter spills (core/io/feed_segmenter.h) go to one temporary binary file in the
// order they come; an index in memory keeps each segment's runs (offset, count); a
// segment is read back whole, in time order.
//
// Record: t_s, lon_deg, lat_deg, alt_m, speed_mps, heading_deg, vrate_mps (doubles, as
// read), source_line and the callsign (8 bytes), 72 bytes: the fields a feed message
// (OpenSky, SBS-1: ADS-B form, no truth, no noise columns) carries, so a message reads back
// bit for bit.
//
// The file lives in $TMPDIR (else /tmp) and is registered as a temporary
// (core/io/temporary_files.h) only between its creation and its unlink, right after the
// open: from then on it has no name, so no exit, not even SIGKILL, leaves it behind, and
// its blocks are freed when the process ends.
//
// Memory: a write buffer of kWriteBufferBytes and, per segment, its runs (16 bytes each;
// a run is at most FeedSegmenter::kSpillMessages messages).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/io/feed_segmenter.h"

namespace adsbtrack {

class SegmentSpool : public SegmentSpill {
 public:
  static constexpr size_t kWriteBufferBytes = size_t{1} << 20;

  // Creates the file; throws std::runtime_error naming it when that fails.
  SegmentSpool();
  ~SegmentSpool() override;
  SegmentSpool(const SegmentSpool&) = delete;
  SegmentSpool& operator=(const SegmentSpool&) = delete;

  // Throws std::logic_error for a message with truth, noise columns or a pitch (not a
  // feed's), std::runtime_error when the disk refuses the bytes.
  void Append(size_t segment, const AdsbMessage* messages, size_t count) override;

  // Replaces *messages with those of `segment`. Call once every Append is done; calls
  // from one thread at a time.
  void Read(size_t segment, FeedMessages* messages);

  uint64_t bytes() const { return file_bytes_ + buffer_.size(); }

 private:
  struct Run {
    uint64_t offset = 0;  // bytes
    uint64_t count = 0;   // records
  };
  void FlushBuffer();

  int fd_ = -1;
  std::vector<std::vector<Run>> runs_;  // per segment id
  std::vector<char> buffer_;            // records not yet written
  uint64_t file_bytes_ = 0;
};

}  // namespace adsbtrack
