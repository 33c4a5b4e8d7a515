#include "core/io/bounded_line.h"

#include <streambuf>

namespace adsbtrack {

std::string LineTooLongReason() {
  return "line longer than " + std::to_string(kMaxInputLineBytes) + " bytes";
}

LineRead ReadBoundedLine(std::istream& in, std::string* line) {
  using Traits = std::char_traits<char>;
  line->clear();
  std::streambuf* buffer = in.rdbuf();
  if (buffer == nullptr) {
    in.setstate(std::ios::failbit | std::ios::eofbit);
    return LineRead::kEnd;
  }
  bool any = false;
  while (true) {
    const Traits::int_type c = buffer->sbumpc();
    if (Traits::eq_int_type(c, Traits::eof())) {
      in.setstate(any ? std::ios::eofbit : std::ios::eofbit | std::ios::failbit);
      if (!any) return LineRead::kEnd;
      break;
    }
    any = true;
    if (c == '\n') break;
    if (line->size() <= kMaxInputLineBytes) line->push_back(Traits::to_char_type(c));
  }
  return line->size() > kMaxInputLineBytes ? LineRead::kTooLong : LineRead::kLine;
}

}  // namespace adsbtrack
