#include "core/io/segment_spool.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "core/io/temporary_files.h"

namespace adsbtrack {
namespace {

struct SpoolRecord {
  double t_s, lon_deg, lat_deg, alt_m, speed_mps, heading_deg, vrate_mps;
  int64_t source_line;
  Callsign callsign;
};
static_assert(sizeof(SpoolRecord) == 72 && std::is_trivially_copyable_v<SpoolRecord>);

std::runtime_error SpoolError(const std::string& what) {
  return std::runtime_error("segment spool: " + what + ": " + std::strerror(errno));
}

}  // namespace

SegmentSpool::SegmentSpool() {
  fd_ = OpenAnonymousTemporary("spool", "segment spool");
  buffer_.reserve(kWriteBufferBytes);
}

SegmentSpool::~SegmentSpool() {
  if (fd_ >= 0) ::close(fd_);
}

void SegmentSpool::Append(size_t segment, const AdsbMessage* messages, size_t count) {
  if (count == 0) return;
  if (runs_.size() <= segment) runs_.resize(segment + 1);
  runs_[segment].push_back({bytes(), count});
  for (size_t i = 0; i < count; ++i) {
    const AdsbMessage& m = messages[i];
    if (m.has_truth || m.has_noise_sigma || !std::isnan(m.pitch_deg)) {
      throw std::logic_error("segment spool: a message with truth, noise or pitch");
    }
    const SpoolRecord record{m.t_s,         m.lon_deg,   m.lat_deg,
                             m.alt_m,       m.speed_mps, m.heading_deg,
                             m.vrate_mps,   m.source_line, m.callsign};
    if (buffer_.size() + sizeof(record) > kWriteBufferBytes) FlushBuffer();
    const char* bytes = reinterpret_cast<const char*>(&record);
    buffer_.insert(buffer_.end(), bytes, bytes + sizeof(record));
  }
}

void SegmentSpool::FlushBuffer() {
  size_t done = 0;
  while (done < buffer_.size()) {
    const ssize_t n = ::pwrite(fd_, buffer_.data() + done, buffer_.size() - done,
                               static_cast<off_t>(file_bytes_ + done));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw SpoolError("cannot write the temporary file");
    done += static_cast<size_t>(n);
  }
  file_bytes_ += buffer_.size();
  buffer_.clear();
}

void SegmentSpool::Read(size_t segment, FeedMessages* messages) {
  if (!buffer_.empty()) FlushBuffer();
  messages->clear();
  if (segment >= runs_.size()) return;
  uint64_t total = 0;
  for (const Run& run : runs_[segment]) total += run.count;
  messages->reserve(total);
  std::vector<SpoolRecord> records;
  for (const Run& run : runs_[segment]) {
    records.resize(run.count);
    char* out = reinterpret_cast<char*>(records.data());
    const size_t size = run.count * sizeof(SpoolRecord);
    size_t done = 0;
    while (done < size) {
      const ssize_t n =
          ::pread(fd_, out + done, size - done, static_cast<off_t>(run.offset + done));
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) throw SpoolError("cannot read the temporary file back");
      done += static_cast<size_t>(n);
    }
    for (const SpoolRecord& r : records) {
      AdsbMessage m;
      m.t_s = r.t_s;
      m.lon_deg = r.lon_deg;
      m.lat_deg = r.lat_deg;
      m.alt_m = r.alt_m;
      m.speed_mps = r.speed_mps;
      m.heading_deg = r.heading_deg;
      m.vrate_mps = r.vrate_mps;
      m.source_line = static_cast<int>(r.source_line);
      m.callsign = r.callsign;
      messages->push_back(m);
    }
  }
}

}  // namespace adsbtrack
