// Line-oriented CSV reading with exact line numbers, shared by every reader.
//
// Accepted: a header row (the first line that is neither blank nor a `#` comment),
// LF or CRLF line ends, `#` comment lines, blank lines, double-quoted fields with "" as
// an escaped quote (no newlines inside quotes), surrounding spaces around fields.
// Fields are handed out as std::string_view into the reader's buffer: valid until the
// next call to Next().
#pragma once

#include <istream>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/util/huge_page_allocator.h"

namespace adsbtrack {

struct CsvRecord {
  int line = 0;                         // 1-based line number in the file
  std::vector<std::string_view> fields;
  // Longer than kMaxInputLineBytes (core/io/bounded_line.h): fields empty, not parsed; the
  // reader skips it as SkipReason::kLineTooLong.
  bool too_long = false;
};

// The data lines of a file after its header, read in one go so that they can be parsed
// on several threads: Record(i) splits line i like CsvTable::Next and only reads this
// object, so concurrent calls are safe when each thread passes its own scratch string.
class CsvLines {
 public:
  size_t size() const { return lines_.size(); }
  int line_number(size_t i) const { return lines_[i].number; }
  // Line i split into fields: views into this object or, for quoted fields, into
  // *scratch (valid until the next call with the same scratch).
  void Record(size_t i, CsvRecord* record, std::string* scratch) const;

 private:
  friend class CsvTable;
  struct Line {
    int number = 0;    // 1-based line in the file
    size_t begin = 0;  // offset into text_
    size_t size = 0;   // without the line end
  };
  std::vector<char, HugePageAllocator<char>> text_;
  std::vector<Line, HugePageAllocator<Line>> lines_;
};

class CsvTable {
 public:
  // Reads the header from `in`; `name` is the file name used in messages. Throws
  // InputError when there is no header line.
  CsvTable(std::istream& in, std::string name);
  // Opens `path`; throws InputError when it cannot be opened or has no header.
  static std::unique_ptr<CsvTable> Open(const std::string& path);

  const std::string& name() const { return name_; }
  const std::vector<std::string>& header() const { return header_; }
  int header_line() const { return header_line_; }
  // Index of a header column, or -1 when absent.
  int Column(std::string_view column) const;
  // Why `record` cannot be read against the header: a line over kMaxInputLineBytes, or
  // "too few fields (N of M)" / "too many fields (N of M)"; nullopt when its shape is right.
  std::optional<std::string> ShapeError(const CsvRecord& record) const;

  // Next data record; false at end of input. Blank and comment lines are skipped.
  bool Next(CsvRecord* record);
  // Every remaining data record at once (blank and comment lines dropped, CRLF handled as
  // Next does); Next() returns false afterwards.
  CsvLines ReadRemainingLines();
  // The next data lines, read as a stream: about `max_bytes` of input (at least one whole
  // line), cut after the last complete line; the cut line's start is kept for the next
  // call. Line numbers continue across calls. Returns false, with `*lines` empty, once
  // the input is exhausted. Holds at most max_bytes plus one line of the input, and of a
  // line longer than kMaxInputLineBytes (core/io/bounded_line.h) its first
  // kMaxInputLineBytes + 1 bytes: its record is too_long. Time linear in the bytes read.
  bool ReadLines(size_t max_bytes, CsvLines* lines);

  // Splits one line into fields (the rules above); quoted fields are unquoted into
  // *unquoted, which is cleared first.
  static void SplitLine(std::string_view line, std::vector<std::string_view>* fields,
                        std::string* unquoted);

 private:
  bool ReadLine();
  // Splits text_[0, used) of `lines` into its data lines (blank and comment lines dropped).
  void IndexLines(size_t used, CsvLines* lines);

  std::istream& in_;
  std::unique_ptr<std::istream> owned_;
  std::string name_;
  std::vector<std::string> header_;
  int header_line_ = 0;
  int line_number_ = 0;
  std::string line_;
  std::string unquoted_;  // storage for fields that needed unquoting
  std::vector<std::string_view> fields_;
  std::string carry_;  // ReadLines: the start of a line cut at the end of the last read
};

// Strict number parsing for a field: the whole field must be a finite number.
// Returns std::nullopt and sets *why ("empty", "not a number", "not finite").
std::optional<double> ParseFiniteDouble(std::string_view field, std::string* why);

// Trims ASCII spaces and tabs.
std::string_view TrimSpaces(std::string_view text);

}  // namespace adsbtrack
