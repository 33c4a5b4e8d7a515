#include "core/io/atomic_file.h"

#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <iostream>
#include <stdexcept>

#include "core/io/temporary_files.h"

namespace adsbtrack {
namespace {

// A file name is at most 255 bytes on the usual file systems (NAME_MAX).
constexpr size_t kMaxFileNameBytes = 255;

// TARGET.tmp.<pid>.<n> in the target's directory, its file name cut (before a UTF-8
// continuation byte) so that the whole stays within kMaxFileNameBytes: any target whose
// own name is legal gets a legal temporary.
std::string NewTemporaryPath(const std::string& target) {
  static std::atomic<unsigned> counter{0};
  const std::string suffix = ".tmp." + std::to_string(::getpid()) + "." +
                             std::to_string(counter.fetch_add(1, std::memory_order_relaxed));
  const size_t slash = target.rfind('/');
  const size_t name_begin = slash == std::string::npos ? 0 : slash + 1;
  size_t name_bytes = target.size() - name_begin;
  if (name_bytes + suffix.size() > kMaxFileNameBytes) {
    name_bytes = kMaxFileNameBytes - suffix.size();
    while (name_bytes > 0 &&
           (static_cast<unsigned char>(target[name_begin + name_bytes]) & 0xC0) == 0x80) {
      --name_bytes;
    }
  }
  return target.substr(0, name_begin + name_bytes) + suffix;
}

}  // namespace

AtomicFile::AtomicFile(std::string path)
    : path_(std::move(path)), claim_(ClaimOutputPath(path_)) {
  temporary_path_ = NewTemporaryPath(claim_.target);
  temporary_slot_ = RegisterTemporaryFile(temporary_path_);
  stream_.open(temporary_path_, std::ios::binary | std::ios::trunc);
  if (!stream_) {
    UnregisterTemporaryFile(temporary_slot_);
    ReleaseOutputPath(claim_);
    throw std::runtime_error(path_ + ": cannot create output file");
  }
  stream_.precision(17);
}

AtomicFile::~AtomicFile() {
  if (!committed_) {
    stream_.close();
    std::remove(temporary_path_.c_str());
  }
  UnregisterTemporaryFile(temporary_slot_);
  ReleaseOutputPath(claim_);
}

void AtomicFile::Finish() {
  if (finished_) return;
  stream_.flush();
  const bool written = static_cast<bool>(stream_);
  stream_.close();
  if (!written || !stream_) throw std::runtime_error(path_ + ": write failed (disk full?)");
  finished_ = true;
}

void AtomicFile::Commit() {
  if (committed_) return;
  Finish();
  if (std::rename(temporary_path_.c_str(), claim_.target.c_str()) != 0) {
    throw std::runtime_error(path_ + ": cannot rename temporary output into place");
  }
  committed_ = true;
}

void CommitAll(const std::vector<AtomicFile*>& files) {
  for (AtomicFile* file : files) {
    if (file != nullptr) file->Finish();
  }
  for (AtomicFile* file : files) {
    if (file != nullptr) file->Commit();
  }
}

void WriteFileAtomically(const std::string& path, const std::string& contents) {
  AtomicFile file(path);
  file.stream() << contents;
  file.Commit();
}

void WriteCommandOutput(const std::string& path, const std::string& contents) {
  if (path != "-") {
    WriteFileAtomically(path, contents);
    return;
  }
  std::cout << contents;
  std::cout.flush();
  if (!std::cout) throw std::runtime_error("cannot write to standard output");
}

}  // namespace adsbtrack
