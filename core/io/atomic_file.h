// Output files that appear complete or not at all (docs/interfaces.md: write to a temporary
// name, then rename).
//
// An AtomicFile claims its path (core/io/file_guard.h: never an input, never a FIFO or
// device, never another output of the same command), writes `TARGET.tmp.<pid>.<n>` (a
// distinct temporary per output, in the target's directory so that the rename is atomic;
// TARGET's file name cut so that the temporary's stays within 255 bytes)
// and renames it onto the target on Commit. The temporary is removed by the destructor of
// an AtomicFile that was not committed (every error path) and by a fatal signal
// (core/io/temporary_files.h).
//
// Several outputs of one command are committed together with CommitAll: every file is
// flushed, closed and checked first (a full disk fails here, before any rename), and only
// then renamed, so a failure leaves none of the new files rather than some.
#pragma once

#include <fstream>
#include <initializer_list>
#include <string>
#include <vector>

#include "core/io/file_guard.h"

namespace adsbtrack {

class AtomicFile {
 public:
  // Claims `path` and opens its temporary; throws UsageError for a refused path and
  // std::runtime_error when the temporary cannot be created.
  explicit AtomicFile(std::string path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  const std::string& path() const { return path_; }
  std::ofstream& stream() { return stream_; }
  // Flushes and closes the temporary and checks that every byte was written; throws
  // std::runtime_error naming the path otherwise. Idempotent.
  void Finish();
  // Finish, then rename onto the target; throws on failure.
  void Commit();

 private:
  std::string path_;
  OutputClaim claim_;
  std::string temporary_path_;
  int temporary_slot_ = -1;
  std::ofstream stream_;
  bool finished_ = false;
  bool committed_ = false;
};

// Finishes every file, then commits every file (see above).
void CommitAll(const std::vector<AtomicFile*>& files);

// Writes `contents` to `path` atomically.
void WriteFileAtomically(const std::string& path, const std::string& contents);

// The one file a command writes, named by the user: "-" is standard output (written whole,
// flushed, a write error thrown as std::runtime_error), anything else WriteFileAtomically.
void WriteCommandOutput(const std::string& path, const std::string& contents);
// `path` as CheckCommandFiles (core/io/file_guard.h) takes an output: "" for "-".
inline std::string OutputFileOf(const std::string& path) { return path == "-" ? "" : path; }

}  // namespace adsbtrack
