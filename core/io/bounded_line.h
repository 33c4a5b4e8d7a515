// Reading text lines in time linear and memory bounded whatever a line's length: every
// text reader (SBS-1, OpenSky and the other CSVs, the Mode S CSV) reads through this or keeps
// to the same limit.
//
// A line is the bytes before a '\n' (or before the end of the input). One longer than
// kMaxInputLineBytes is "too long": at most kMaxInputLineBytes + 1 of its bytes are kept
// (so its size tells), the rest is read and discarded; the readers count it and skip it as
// SkipReason::kLineTooLong (under --strict it is the error, named by file and line).
// Cost: O(bytes read) time, O(kMaxInputLineBytes) memory.
#pragma once

#include <cstddef>
#include <istream>
#include <string>

namespace adsbtrack {

// 1 MiB: a data line of any format read here is under 1 KB.
inline constexpr std::size_t kMaxInputLineBytes = std::size_t{1} << 20;

// "line longer than 1048576 bytes".
std::string LineTooLongReason();

enum class LineRead { kLine, kTooLong, kEnd };

// The next line of `in` into *line (without its '\n'; a '\r' is kept). kEnd, and failbit on
// `in`, when nothing is left.
LineRead ReadBoundedLine(std::istream& in, std::string* line);

}  // namespace adsbtrack
