#include "core/io/csv_table.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <string>
#include <fstream>

#include "core/io/bounded_line.h"
#include "core/util/errors.h"
#include "core/io/input_file.h"

namespace adsbtrack {

std::string_view TrimSpaces(std::string_view text) {
  while (!text.empty() && (text.front() == ' ' || text.front() == '\t')) text.remove_prefix(1);
  while (!text.empty() && (text.back() == ' ' || text.back() == '\t')) text.remove_suffix(1);
  return text;
}

std::optional<double> ParseFiniteDouble(std::string_view field, std::string* why) {
  field = TrimSpaces(field);
  if (!field.empty() && field.front() == '+') field.remove_prefix(1);
  if (field.empty()) {
    *why = "empty";
    return std::nullopt;
  }
  double value = 0.0;
  const std::from_chars_result result =
      std::from_chars(field.data(), field.data() + field.size(), value);
  if (result.ptr != field.data() + field.size()) {
    *why = "not a number";
    return std::nullopt;
  }
  if (result.ec == std::errc::result_out_of_range) {
    // from_chars leaves `value` unset out of range, and the text alone does not tell
    // overflow from underflow (a 310-digit integer overflows without an exponent, 1e-400
    // underflows). strtod on the same (already validated) text returns +-HUGE_VAL on
    // overflow, which is not finite, and 0 or a denormal on underflow, which is harmless.
    const std::string text(field);
    const double rounded = std::strtod(text.c_str(), nullptr);
    if (!(std::fabs(rounded) < std::numeric_limits<double>::infinity()) ||
        std::fabs(rounded) >= std::numeric_limits<double>::max()) {
      *why = "not finite";
      return std::nullopt;
    }
    return rounded;
  }
  if (result.ec != std::errc() ) {
    *why = "not a number";
    return std::nullopt;
  }
  if (!std::isfinite(value)) {
    *why = "not finite";
    return std::nullopt;
  }
  return value;
}

CsvTable::CsvTable(std::istream& in, std::string name) : in_(in), name_(std::move(name)) {
  while (ReadLine()) {
    const std::string_view trimmed = TrimSpaces(line_);
    if (trimmed.empty() || trimmed.front() == '#') continue;
    if (line_.size() > kMaxInputLineBytes) {
      throw InputError(name_, line_number_, "", "header: " + LineTooLongReason());
    }
    SplitLine(line_, &fields_, &unquoted_);
    header_line_ = line_number_;
    for (std::string_view field : fields_) {
      const std::string_view column = TrimSpaces(field);
      // Column() would take the first of two and the second's values would go unread.
      if (!column.empty() && Column(column) >= 0) {
        throw InputError(name_, header_line_, std::string(column), "appears twice in the header");
      }
      header_.emplace_back(column);
    }
    return;
  }
  throw InputError(name_, 0, "", "no header line");
}

std::unique_ptr<CsvTable> CsvTable::Open(const std::string& path) {
  InputFile input = OpenInputFile(path);
  std::istream& stream = *input.stream;
  auto table = std::make_unique<CsvTable>(stream, path);
  table->owned_ = std::move(input.stream);
  return table;
}

std::optional<std::string> CsvTable::ShapeError(const CsvRecord& record) const {
  if (record.too_long) return LineTooLongReason();
  const size_t expected = header_.size();
  if (record.fields.size() == expected) return std::nullopt;
  return (record.fields.size() < expected ? "too few fields (" : "too many fields (") +
         std::to_string(record.fields.size()) + " of " + std::to_string(expected) + ")";
}

int CsvTable::Column(std::string_view column) const {
  for (size_t i = 0; i < header_.size(); ++i) {
    if (header_[i] == column) return static_cast<int>(i);
  }
  return -1;
}

bool CsvTable::ReadLine() {
  if (ReadBoundedLine(in_, &line_) == LineRead::kEnd) return false;
  ++line_number_;
  if (!line_.empty() && line_.back() == '\r') line_.pop_back();
  // A UTF-8 byte-order mark on the first line is not part of the header.
  if (line_number_ == 1 && line_.size() >= 3 && line_.compare(0, 3, "\xEF\xBB\xBF") == 0) {
    line_.erase(0, 3);
  }
  return true;
}

void CsvTable::SplitLine(std::string_view line, std::vector<std::string_view>* fields,
                         std::string* unquoted) {
  fields->clear();
  unquoted->clear();
  // Reserve so that views into *unquoted stay valid while it grows.
  unquoted->reserve(line.size() + 1);
  size_t pos = 0;
  while (true) {
    size_t start = pos;
    while (start < line.size() && (line[start] == ' ' || line[start] == '\t')) ++start;
    if (start < line.size() && line[start] == '"') {
      const size_t begin = unquoted->size();
      size_t i = start + 1;
      while (i < line.size()) {
        if (line[i] == '"') {
          if (i + 1 < line.size() && line[i + 1] == '"') {
            unquoted->push_back('"');
            i += 2;
            continue;
          }
          break;
        }
        unquoted->push_back(line[i++]);
      }
      fields->emplace_back(unquoted->data() + begin, unquoted->size() - begin);
      const size_t comma = line.find(',', i);
      if (comma == std::string_view::npos) return;
      pos = comma + 1;
      continue;
    }
    const size_t comma = line.find(',', pos);
    if (comma == std::string_view::npos) {
      fields->emplace_back(line.substr(pos));
      return;
    }
    fields->emplace_back(line.substr(pos, comma - pos));
    pos = comma + 1;
  }
}

void CsvLines::Record(size_t i, CsvRecord* record, std::string* scratch) const {
  const Line& line = lines_[i];
  record->line = line.number;
  record->too_long = line.size > kMaxInputLineBytes;
  if (record->too_long) {
    record->fields.clear();
    return;
  }
  CsvTable::SplitLine(std::string_view(text_.data() + line.begin, line.size), &record->fields,
                      scratch);
}

CsvLines CsvTable::ReadRemainingLines() {
  CsvLines lines;
  std::vector<char, HugePageAllocator<char>>& text = lines.text_;
  // One allocation when the stream can say how much is left (a file); chunks otherwise.
  std::streambuf& buffer = *in_.rdbuf();
  const std::streamoff here = buffer.pubseekoff(0, std::ios::cur, std::ios::in);
  const std::streamoff end_of_input = buffer.pubseekoff(0, std::ios::end, std::ios::in);
  size_t chunk_bytes = size_t{1} << 20;
  if (here >= 0 && end_of_input >= here && buffer.pubseekpos(here, std::ios::in) == here) {
    // + 1: the read that comes back short, so the loop ends after one allocation.
    chunk_bytes = static_cast<size_t>(end_of_input - here) + 1;
  }
  size_t used = 0;
  while (true) {
    if (text.size() < used + chunk_bytes) {
      text.resize(std::max(2 * text.size(), used + chunk_bytes));
    }
    const std::streamsize got =
        buffer.sgetn(text.data() + used, static_cast<std::streamsize>(chunk_bytes));
    used += static_cast<size_t>(std::max<std::streamsize>(got, 0));
    if (got < static_cast<std::streamsize>(chunk_bytes)) break;
  }
  text.resize(used);
  in_.setstate(std::ios::eofbit);
  lines.lines_.reserve(static_cast<size_t>(std::count(text.begin(), text.end(), '\n')) + 1);
  IndexLines(used, &lines);
  return lines;
}

void CsvTable::IndexLines(size_t used, CsvLines* lines) {
  const std::vector<char, HugePageAllocator<char>>& text = lines->text_;
  size_t begin = 0;
  while (begin < used) {
    const void* newline = std::memchr(text.data() + begin, '\n', used - begin);
    const size_t end =
        newline != nullptr ? static_cast<size_t>(static_cast<const char*>(newline) - text.data())
                           : used;
    ++line_number_;
    size_t size = end - begin;
    if (size > 0 && text[begin + size - 1] == '\r') --size;
    const std::string_view trimmed = TrimSpaces(std::string_view(text.data() + begin, size));
    if (!trimmed.empty() && trimmed.front() != '#') {
      lines->lines_.push_back({line_number_, begin, size});
    }
    begin = end + 1;
  }
}

bool CsvTable::ReadLines(size_t max_bytes, CsvLines* lines) {
  std::vector<char, HugePageAllocator<char>>& text = lines->text_;
  lines->lines_.clear();
  text.assign(carry_.begin(), carry_.end());
  carry_.clear();
  std::streambuf& buffer = *in_.rdbuf();
  bool at_end = false;
  size_t cut = 0;  // text[0, cut) are whole lines
  while (true) {
    const size_t used = text.size();
    const size_t want = std::max<size_t>(max_bytes, 1);
    text.resize(used + want);
    const std::streamsize got =
        buffer.sgetn(text.data() + used, static_cast<std::streamsize>(want));
    text.resize(used + static_cast<size_t>(std::max<std::streamsize>(got, 0)));
    if (got < static_cast<std::streamsize>(want)) at_end = true;
    if (at_end) {
      cut = text.size();
      break;
    }
    // Only the bytes just read can hold the first line end: linear in a long line.
    const auto fresh = text.rbegin() + static_cast<std::ptrdiff_t>(text.size() - used);
    const auto last_newline = std::find(text.rbegin(), fresh, '\n');
    if (last_newline != fresh) {
      cut = static_cast<size_t>(text.rend() - last_newline);
      break;
    }
    // No line end yet: text is one line longer than max_bytes, which reads on; past
    // kMaxInputLineBytes its bytes are dropped but kMaxInputLineBytes + 1 (its size says
    // it is too long).
    if (text.size() > kMaxInputLineBytes + 1) text.resize(kMaxInputLineBytes + 1);
  }
  if (at_end) in_.setstate(std::ios::eofbit);
  carry_.assign(text.data() + cut, text.size() - cut);
  text.resize(cut);
  IndexLines(cut, lines);
  return !(at_end && cut == 0);
}

bool CsvTable::Next(CsvRecord* record) {
  while (ReadLine()) {
    const std::string_view trimmed = TrimSpaces(line_);
    if (trimmed.empty() || trimmed.front() == '#') continue;
    record->line = line_number_;
    record->too_long = line_.size() > kMaxInputLineBytes;
    if (record->too_long) {
      record->fields.clear();
      return true;
    }
    SplitLine(line_, &fields_, &unquoted_);
    record->fields = fields_;
    return true;
  }
  return false;
}

}  // namespace adsbtrack
