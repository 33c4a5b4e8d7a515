#include "core/live/feed_recorder.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <utility>

#include "core/io/temporary_files.h"
#include "core/live/live_tracker.h"

namespace adsbtrack {
namespace {

std::runtime_error RecordingError(const std::string& what) {
  return std::runtime_error("feed recording: " + what + ": " + std::strerror(errno));
}

}  // namespace

RecordingFile::RecordingFile() {
  fd_ = OpenAnonymousTemporary("recording", "feed recording");
  buffer_.reserve(kRecordingBufferBytes);
}

RecordingFile::~RecordingFile() {
  if (fd_ >= 0) ::close(fd_);
}

void RecordingFile::Append(std::string_view bytes) {
  if (stream_ != nullptr) throw std::logic_error("RecordingFile::Append after Read");
  if (buffer_.size() + bytes.size() > kRecordingBufferBytes) Flush();
  if (bytes.size() >= kRecordingBufferBytes) {
    buffer_.assign(bytes);
    Flush();
    return;
  }
  buffer_.append(bytes);
}

void RecordingFile::Flush() {
  std::size_t done = 0;
  while (done < buffer_.size()) {
    const ssize_t n = ::write(fd_, buffer_.data() + done, buffer_.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      if (n == 0) errno = ENOSPC;
      throw RecordingError("cannot write");
    }
    done += static_cast<std::size_t>(n);
  }
  file_bytes_ += buffer_.size();
  buffer_.clear();
}

std::istream& RecordingFile::Read() {
  if (stream_ == nullptr) {
    Flush();
    if (::lseek(fd_, 0, SEEK_SET) != 0) throw RecordingError("cannot rewind");
    streambuf_ = std::make_unique<DescriptorStreambuf>(fd_);
    stream_ = std::make_unique<std::istream>(streambuf_.get());
  }
  return *stream_;
}

FeedRecorder::FeedRecorder(LiveFormat format, std::string name, RecordingFile* file,
                           AltitudeSource altitude)
    : format_(format), name_(std::move(name)), file_(file), altitude_(altitude) {
  RequireAltitudeForLiveFormat(format_, altitude_);
}

FeedFormat FeedRecorder::file_format() const {
  switch (format_) {
    case LiveFormat::kSbs: return FeedFormat::kSbs;
    case LiveFormat::kAvr:
    case LiveFormat::kBeast: return FeedFormat::kModesCsv;
    case LiveFormat::kAuto: break;
  }
  return FeedFormat::kAuto;
}

RecordingCounts FeedRecorder::counts() const {
  RecordingCounts c = counts_;
  if (format_ == LiveFormat::kAvr) {
    c.mode_ac = avr_.counts().mode_ac;
    c.malformed = avr_.counts().malformed;
  } else if (format_ == LiveFormat::kBeast) {
    c.mode_ac = beast_.counts().mode_ac;
    c.malformed = beast_.counts().malformed;
    c.garbage_bytes = beast_.counts().garbage_bytes;
  }
  c.clock_reanchors = clock_.reanchors();
  return c;
}

void FeedRecorder::Bytes(const char* data, std::size_t size, double arrival_t_s) {
  counts_.bytes_received += static_cast<std::int64_t>(size);
  if (format_ != LiveFormat::kAuto) {
    Deliver(data, size, arrival_t_s);
    return;
  }
  held_.append(data, size);
  if (!DetectLiveFormat(held_, false, name_, &format_, "--format")) return;
  RequireAltitudeForLiveFormat(format_, altitude_);
  const std::string held = std::move(held_);
  held_.clear();
  Deliver(held.data(), held.size(), arrival_t_s);
}

void FeedRecorder::EndCut(double arrival_t_s) {
  if (format_ == LiveFormat::kAuto) {
    if (held_.empty() || !DetectLiveFormat(held_, true, name_, &format_, "--format")) {
      held_.clear();  // blank and # lines only: nothing to record
      return;
    }
    RequireAltitudeForLiveFormat(format_, altitude_);
    const std::string held = std::move(held_);
    held_.clear();
    Deliver(held.data(), held.size(), arrival_t_s);
  }
  switch (format_) {
    case LiveFormat::kSbs:
      if (sbs_line_open_) file_->Append("\n");
      sbs_line_open_ = false;
      break;
    case LiveFormat::kAvr:
      frames_.clear();
      avr_.Finish(&frames_);
      WriteFrames(arrival_t_s);
      break;
    case LiveFormat::kBeast: beast_.Finish(); break;
    case LiveFormat::kAuto: break;
  }
}

void FeedRecorder::Cut(double arrival_t_s) {
  EndCut(arrival_t_s);
  clock_.Resume(kModesResumeReanchorS);
}

void FeedRecorder::Finish(double arrival_t_s) { EndCut(arrival_t_s); }

void FeedRecorder::Deliver(const char* data, std::size_t size, double arrival_t_s) {
  if (size == 0) return;
  switch (format_) {
    case LiveFormat::kSbs:
      file_->Append(std::string_view(data, size));
      sbs_line_open_ = data[size - 1] != '\n';
      break;
    case LiveFormat::kAvr:
      frames_.clear();
      avr_.Feed(data, size, &frames_);
      WriteFrames(arrival_t_s);
      break;
    case LiveFormat::kBeast:
      frames_.clear();
      beast_.Feed(reinterpret_cast<const std::uint8_t*>(data), size, &frames_);
      WriteFrames(arrival_t_s);
      break;
    case LiveFormat::kAuto: break;
  }
}

void FeedRecorder::WriteFrames(double arrival_t_s) {
  if (frames_.empty()) return;
  rows_.clear();
  if (!header_written_) {
    rows_ = "t_s,message\n";
    header_written_ = true;
  }
  char t_text[32];
  for (const modes::Frame& frame : frames_) {
    double t_s = arrival_t_s;
    if (frame.ticks_12mhz) {
      t_s = clock_.Time(*frame.ticks_12mhz, arrival_t_s);
    } else {
      ++counts_.arrival_stamped;
    }
    std::snprintf(t_text, sizeof(t_text), "%.7f,", t_s);
    rows_ += t_text;
    rows_ += modes::FrameHex(frame);
    rows_ += '\n';
    ++counts_.messages;
  }
  file_->Append(rows_);
}

}  // namespace adsbtrack
