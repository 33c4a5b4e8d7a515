// The project's JSON document model on nlohmann-json (Debian nlohmann-json3-dev):
//   - parsing is nlohmann's SAX parser (RFC 8259 grammar, UTF-8 validation, escapes and
//     surrogate pairs, number overflow) feeding a builder that records each value's line;
//   - writing is nlohmann's serialiser for strings (escaping, UTF-8) inside this file's
//     layout: two-space indentation, arrays of scalars on one line; doubles as the shortest
//     correctly rounded text that reads back to the same double (JsonNumber).
// nlohmann's own document type cannot carry source lines (3.11), which every schema error
// names, so the tree stays adsbtrack::Json: 16 bytes a value (a tag, the line and a union
// of the scalar or a pointer to the string, items or members).
#include "core/io/json.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <istream>
#include <iterator>
#include <streambuf>
#include <system_error>
#include <string>
#include <string_view>
#include <unordered_set>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/util/errors.h"
#include "core/io/input_file.h"

namespace adsbtrack {

namespace {

// Scalars are written by nlohmann's serialiser; invalid UTF-8 in a string (a file name from
// the user) is written as U+FFFD so that the document stays valid JSON.
std::string DumpScalar(const nlohmann::json& scalar) {
  return scalar.dump(-1, ' ', /*ensure_ascii=*/false, nlohmann::json::error_handler_t::replace);
}

}  // namespace

// Not nlohmann's serialiser for doubles: its Grisu2 is round-trip but not always shortest
// (7.668520346974391 comes out as 7.6685203469743914), and the committed results are
// written with the shortest correctly rounded of 15, 16 or 17 significant digits.
std::string JsonNumber(double value) {
  if (!std::isfinite(value)) return "null";
  char buffer[32];
  // Integers below 2^53 are exact in a double and stay integers ("3", never "3.0").
  if (value == std::floor(value) && std::fabs(value) < 9007199254740992.0) {
    std::snprintf(buffer, sizeof(buffer), "%.0f", value);
    return buffer;
  }
  for (int precision = 15; precision <= 17; ++precision) {  // 17 always round-trips
    std::snprintf(buffer, sizeof(buffer), "%.*g", precision, value);
    if (std::strtod(buffer, nullptr) == value) break;
  }
  return buffer;
}

static_assert(sizeof(Json) == 16, "a value is a tag, its line and one word");

// --- JsonKeep

JsonKeep JsonKeep::All() { return JsonKeep(Kind::kAll); }

JsonKeep JsonKeep::Members(std::vector<std::pair<std::string, JsonKeep>> kept) {
  JsonKeep keep(Kind::kSome);
  keep.named_ = std::move(kept);
  keep.others_ = std::make_shared<const JsonKeep>(JsonKeep(Kind::kNothing));
  return keep;
}

JsonKeep JsonKeep::AllBut(const std::vector<std::string>& dropped) {
  JsonKeep keep(Kind::kSome);
  for (const std::string& key : dropped) keep.named_.emplace_back(key, JsonKeep(Kind::kNothing));
  keep.others_ = std::make_shared<const JsonKeep>(JsonKeep(Kind::kAll));
  return keep;
}

JsonKeep JsonKeep::Each(JsonKeep each) {
  JsonKeep keep(Kind::kSome);
  keep.others_ = std::make_shared<const JsonKeep>(std::move(each));
  return keep;
}

const JsonKeep& JsonKeep::AllRule() {
  static const JsonKeep rule(Kind::kAll);
  return rule;
}

const JsonKeep& JsonKeep::NothingRule() {
  static const JsonKeep rule(Kind::kNothing);
  return rule;
}

const JsonKeep& JsonKeep::Member(const std::string& key) const {
  if (kind_ == Kind::kAll) return AllRule();
  if (kind_ == Kind::kNothing) return NothingRule();
  for (const auto& [name, rule] : named_) {
    if (name == key) return rule;
  }
  return *others_;
}

const JsonKeep& JsonKeep::Item() const {
  if (kind_ == Kind::kAll) return AllRule();
  if (kind_ == Kind::kNothing) return NothingRule();
  return *others_;
}

// --- Json: the value and its payload

Json::Json(std::string value) : type_(Type::kString) {
  string_ = new std::string(std::move(value));
}

Json::Json(const Json& other) : type_(other.type_), line_(other.line_) {
  switch (type_) {
    case Type::kString: string_ = new std::string(*other.string_); break;
    case Type::kArray: items_ = new std::vector<Json>(*other.items_); break;
    case Type::kObject: members_ = new MemberList(*other.members_); break;
    case Type::kBool: bool_ = other.bool_; break;
    case Type::kNumber: number_ = other.number_; break;
    case Type::kNull: break;
  }
}

Json::Json(Json&& other) noexcept : type_(other.type_), line_(other.line_) {
  // The whole word, whichever member is active: the scalar or the pointer.
  std::memcpy(static_cast<void*>(&number_), static_cast<const void*>(&other.number_),
              sizeof(number_));
  other.type_ = Type::kNull;
  other.number_ = 0.0;
}

Json& Json::operator=(const Json& other) {
  if (this != &other) *this = Json(other);
  return *this;
}

Json& Json::operator=(Json&& other) noexcept {
  if (this == &other) return *this;
  Release();
  type_ = other.type_;
  line_ = other.line_;
  std::memcpy(static_cast<void*>(&number_), static_cast<const void*>(&other.number_),
              sizeof(number_));
  other.type_ = Type::kNull;
  other.number_ = 0.0;
  return *this;
}

Json::~Json() { Release(); }

void Json::Release() noexcept {
  switch (type_) {
    case Type::kString: delete string_; break;
    case Type::kArray: delete items_; break;
    case Type::kObject: delete members_; break;
    default: break;
  }
  type_ = Type::kNull;
  number_ = 0.0;
}

Json Json::Array() {
  Json j;
  j.type_ = Type::kArray;
  j.items_ = new std::vector<Json>();
  return j;
}

Json Json::Object() {
  Json j;
  j.type_ = Type::kObject;
  j.members_ = new MemberList();
  return j;
}

const std::string& Json::string() const {
  static const std::string kEmpty;
  return type_ == Type::kString ? *string_ : kEmpty;
}

const std::vector<Json>& Json::items() const {
  static const std::vector<Json> kEmpty;
  return type_ == Type::kArray ? *items_ : kEmpty;
}

const Json::MemberList& Json::members() const {
  static const MemberList kEmpty;
  return type_ == Type::kObject ? *members_ : kEmpty;
}

size_t Json::size() const {
  if (type_ == Type::kArray) return items_->size();
  if (type_ == Type::kObject) return members_->size();
  return 0;
}

std::vector<Json>& Json::MutableItems() {
  if (type_ != Type::kArray) {
    const int line = line_;
    *this = Array();
    line_ = line;
  }
  return *items_;
}

Json::MemberList& Json::MutableMembers() {
  if (type_ != Type::kObject) {
    const int line = line_;
    *this = Object();
    line_ = line;
  }
  return *members_;
}

void Json::Append(Json value) { MutableItems().push_back(std::move(value)); }

const Json* Json::Find(const std::string& key) const {
  for (const auto& member : members()) {
    if (member.first == key) return &member.second;
  }
  return nullptr;
}

Json& Json::Set(const std::string& key, Json value) {
  MemberList& members = MutableMembers();
  for (auto& member : members) {
    if (member.first == key) {
      member.second = std::move(value);
      return member.second;
    }
  }
  members.emplace_back(key, std::move(value));
  return members.back().second;
}

Json& Json::operator[](const std::string& key) {
  MemberList& members = MutableMembers();
  for (auto& member : members) {
    if (member.first == key) return member.second;
  }
  members.emplace_back(key, Json());
  return members.back().second;
}

std::string JsonKeyForMessage(const std::string& key) {
  bool plain = !key.empty();
  for (const char c : key) {
    const unsigned char byte = static_cast<unsigned char>(c);
    plain = plain && (byte >= 0x80 || (byte >= 0x20 && byte < 0x7f && c != '.' && c != '[' &&
                                       c != ']' && c != '"' && c != '\\'));
  }
  return plain ? key : DumpScalar(nlohmann::json(key));
}

namespace {

bool IsScalarArray(const std::vector<Json>& items) {
  for (const Json& item : items) {
    if (item.is_array() || item.is_object()) return false;
  }
  return true;
}

}  // namespace

void Json::DumpTo(std::string* out, int indent, int depth) const {
  const std::string pad(static_cast<size_t>(indent * (depth + 1)), ' ');
  const std::string closing_pad(static_cast<size_t>(indent * depth), ' ');
  switch (type_) {
    case Type::kNull: *out += "null"; return;
    case Type::kBool: *out += bool_ ? "true" : "false"; return;
    case Type::kNumber: *out += JsonNumber(number_); return;
    case Type::kString: *out += DumpScalar(nlohmann::json(*string_)); return;
    case Type::kArray: {
      const std::vector<Json>& items = *items_;
      if (items.empty()) {
        *out += "[]";
        return;
      }
      if (IsScalarArray(items)) {
        out->push_back('[');
        for (size_t i = 0; i < items.size(); ++i) {
          if (i > 0) *out += ", ";
          items[i].DumpTo(out, indent, depth + 1);
        }
        out->push_back(']');
        return;
      }
      *out += "[\n";
      for (size_t i = 0; i < items.size(); ++i) {
        *out += pad;
        items[i].DumpTo(out, indent, depth + 1);
        *out += i + 1 < items.size() ? ",\n" : "\n";
      }
      *out += closing_pad + "]";
      return;
    }
    case Type::kObject: {
      const MemberList& members = *members_;
      if (members.empty()) {
        *out += "{}";
        return;
      }
      *out += "{\n";
      for (size_t i = 0; i < members.size(); ++i) {
        *out += pad;
        *out += DumpScalar(nlohmann::json(members[i].first));
        *out += ": ";
        members[i].second.DumpTo(out, indent, depth + 1);
        *out += i + 1 < members.size() ? ",\n" : "\n";
      }
      *out += closing_pad + "}";
      return;
    }
  }
}

std::string Json::Dump(int indent) const {
  std::string out;
  DumpTo(&out, indent, 0);
  out.push_back('\n');
  return out;
}

namespace {

// Where the lexer is: `line` counts the newlines consumed so far (1-based); `token_line` is
// the line of the last non-whitespace character read (a parse error is on it: nlohmann
// reads at most one character past a token, a number's terminator, always adjacent, so
// when a SAX event fires token_line is the line of the token that caused it). `bytes`
// counts what has been read, against kMaxJsonBytes.
struct LinePosition {
  int line = 1;
  int token_line = 1;
  std::size_t bytes = 0;
  const std::string* source = nullptr;
};

std::string TooLarge() {
  return "larger than " + std::to_string(kMaxJsonBytes >> 20) +
         " MiB, the largest JSON input read (core/io/json.h)";
}

std::string TooManyValues() {
  return "more than " + std::to_string(kMaxJsonValues) +
         " values to keep, the most a JSON input may hold (core/io/json.h)";
}

// An input iterator over a streambuf that keeps LinePosition up to date as nlohmann's
// input adapter reads it (each character is dereferenced once, then the iterator is
// advanced); the default-constructed iterator is the end. The text is read as a stream,
// never held whole.
class LineCountingIterator {
 public:
  using iterator_category = std::input_iterator_tag;
  using value_type = char;
  using difference_type = std::ptrdiff_t;
  using pointer = const char*;
  using reference = char;

  LineCountingIterator() = default;
  LineCountingIterator(std::streambuf* in, LinePosition* position)
      : in_(in), position_(position) {}
  char operator*() const {
    const char c = std::streambuf::traits_type::to_char_type(in_->sgetc());
    // nlohmann's lexer takes a NUL for the end of the input and would accept whatever
    // follows it; JSON text (RFC 8259) holds none, raw, in or out of a string.
    if (c == '\0') throw InputError(*position_->source, position_->line, "", "a NUL byte");
    if (c != ' ' && c != '\t' && c != '\r' && c != '\n') position_->token_line = position_->line;
    return c;
  }
  LineCountingIterator& operator++() {
    if (in_->sbumpc() == '\n') ++position_->line;
    if (++position_->bytes > kMaxJsonBytes) {
      throw InputError(*position_->source, 0, "", TooLarge());
    }
    return *this;
  }
  LineCountingIterator operator++(int) {
    LineCountingIterator before = *this;
    ++*this;
    return before;
  }
  bool operator==(const LineCountingIterator& other) const { return AtEnd() == other.AtEnd(); }
  bool operator!=(const LineCountingIterator& other) const { return !(*this == other); }

 private:
  bool AtEnd() const {
    using Traits = std::streambuf::traits_type;
    return in_ == nullptr || Traits::eq_int_type(in_->sgetc(), Traits::eof());
  }

  std::streambuf* in_ = nullptr;
  LinePosition* position_ = nullptr;
};

// A read-only streambuf over text held elsewhere (Parse: no copy of the text).
class TextStreambuf : public std::streambuf {
 public:
  explicit TextStreambuf(std::string_view text) {
    char* begin = const_cast<char*>(text.data());  // never written: get area only
    setg(begin, begin, begin + text.size());
  }
};

}  // namespace

// nlohmann SAX handler that builds the kept part of the Json tree. Open containers are kept
// on a stack and attached to their parent when they close (no pointers into growing
// vectors). A value its rule drops is still read through (nlohmann checks its grammar, its
// strings and its nesting) but only counted, never built. Errors are InputError naming the
// file, the line and the key path of the value being read ("summary.raw.rmse_total_m",
// "flights[3]").
class JsonParser {
 public:
  static constexpr int kMaxDepth = 64;

  JsonParser(const std::string& source, const LinePosition* position, const JsonKeep& keep)
      : source_(source), position_(position), root_rule_(keep) {
    open_.reserve(kMaxDepth);
  }

  Json TakeDocument() { return std::move(root_); }

  // SAX interface (nlohmann::json_sax<nlohmann::json>).
  bool null() { return Add([] { return Json(); }); }
  bool boolean(bool value) { return Add([value] { return Json(value); }); }
  bool number_integer(std::int64_t value) {
    return Add([value] { return Json(static_cast<double>(value)); });
  }
  bool number_unsigned(std::uint64_t value) {
    return Add([value] { return Json(static_cast<double>(value)); });
  }
  bool number_float(double value, const std::string& /*text*/) {
    return Add([value] { return Json(value); });
  }
  bool string(std::string& value) { return Add([&value] { return Json(std::move(value)); }); }
  bool binary(nlohmann::json::binary_t& /*value*/) { Fail("binary values are not JSON text"); }
  bool start_object(std::size_t /*size*/) { return Open(Json::Type::kObject); }
  bool start_array(std::size_t /*size*/) { return Open(Json::Type::kArray); }
  bool end_object() { return Close(); }
  bool end_array() { return Close(); }
  bool key(std::string& key) {
    Frame& frame = open_.back();
    frame.key = key;
    if (frame.dropped) return true;  // a dropped object's keys are not remembered
    if (!frame.keys.insert(std::move(key)).second) {
      Fail("duplicate key " + DumpScalar(nlohmann::json(frame.key)));
    }
    return true;
  }
  bool parse_error(std::size_t /*byte*/, const std::string& /*last_token*/,
                   const nlohmann::detail::exception& error) {
    throw InputError(source_, position_->token_line, Path(), "invalid JSON: " + Explanation(error));
  }

 private:
  struct Frame {
    Json value;                           // kept containers; null when dropped
    const JsonKeep* rule = nullptr;       // what is kept of the container's members / items
    bool dropped = false;
    bool is_array = false;
    std::size_t items = 0;                // values read so far (arrays: the next index)
    std::string key;                      // the member being read (objects)
    std::unordered_set<std::string> keys; // members seen so far (kept objects): duplicates
  };

  [[noreturn]] void Fail(const std::string& what) const {
    throw InputError(source_, position_->token_line, Path(), "invalid JSON: " + what);
  }

  void CountKept() {
    if (++kept_ > kMaxJsonValues) Fail(TooManyValues());
  }

  // The rule of the value about to be read: the document's, or its parent's rule for it.
  const JsonKeep& NextRule() const {
    if (open_.empty()) return root_rule_;
    const Frame& parent = open_.back();
    return parent.is_array ? parent.rule->Item() : parent.rule->Member(parent.key);
  }
  bool NextDropped() const {
    return !open_.empty() && (open_.back().dropped || NextRule().keeps_nothing());
  }

  bool Open(Json::Type type) {
    if (static_cast<int>(open_.size()) >= kMaxDepth) {
      Fail("nesting deeper than " + std::to_string(kMaxDepth));
    }
    Frame frame;
    frame.dropped = NextDropped();
    frame.is_array = type == Json::Type::kArray;
    frame.rule = frame.dropped ? nullptr : &NextRule();
    if (!frame.dropped) {
      CountKept();
      frame.value = frame.is_array ? Json::Array() : Json::Object();
      frame.value.line_ = position_->token_line;
    }
    open_.push_back(std::move(frame));
    return true;
  }

  bool Close() {
    Frame& frame = open_.back();
    if (frame.dropped) {
      open_.pop_back();
      ++open_.back().items;  // a dropped container always has a parent
      return true;
    }
    Json value = std::move(frame.value);
    if (value.is_array()) value.items_->shrink_to_fit();
    if (value.is_object()) value.members_->shrink_to_fit();
    open_.pop_back();
    return Attach(std::move(value));
  }

  template <class Make>
  bool Add(Make make) {
    if (NextDropped()) {
      ++open_.back().items;
      return true;
    }
    CountKept();
    Json scalar = make();
    scalar.line_ = position_->token_line;
    return Attach(std::move(scalar));
  }

  bool Attach(Json value) {
    if (open_.empty()) {
      root_ = std::move(value);
      return true;
    }
    Frame& parent = open_.back();
    ++parent.items;
    if (parent.is_array) {
      parent.value.items_->push_back(std::move(value));
    } else {
      parent.value.members_->emplace_back(std::move(parent.key), std::move(value));
    }
    return true;
  }

  // The key path of the value being read: members by name, array items by index.
  std::string Path() const {
    std::string path;
    for (const Frame& frame : open_) {
      if (frame.is_array) {
        path += "[" + std::to_string(frame.items) + "]";
      } else if (!frame.key.empty()) {
        if (!path.empty()) path += ".";
        path += JsonKeyForMessage(frame.key);
      }
    }
    return path;
  }

  // nlohmann's message without its "[json.exception.parse_error.101] " tag and its "parse
  // error at line 3, column 5: " (the line is ours; the rest says what was expected).
  static std::string Explanation(const nlohmann::detail::exception& error) {
    std::string what = error.what();
    const std::size_t tag_end = what.find("] ");
    if (what.rfind("[json.exception.", 0) == 0 && tag_end != std::string::npos) {
      what = what.substr(tag_end + 2);
    }
    const std::size_t where_end = what.find(": ");
    if (what.rfind("parse error", 0) == 0 && where_end != std::string::npos) {
      what = what.substr(where_end + 2);
    }
    return what;
  }

  const std::string& source_;
  const LinePosition* position_;
  const JsonKeep& root_rule_;
  std::vector<Frame> open_;
  std::size_t kept_ = 0;
  Json root_;
};

namespace {

Json ParseStream(std::streambuf* in, const std::string& source, const JsonKeep& keep) {
  LinePosition position;
  position.source = &source;
  JsonParser builder(source, &position, keep);
  nlohmann::json::sax_parse(LineCountingIterator(in, &position), LineCountingIterator(), &builder,
                            nlohmann::json::input_format_t::json, /*strict=*/true,
                            /*ignore_comments=*/false);
  return builder.TakeDocument();
}

}  // namespace

Json Json::Parse(std::string_view text, const std::string& source, const JsonKeep& keep) {
  if (text.size() > kMaxJsonBytes) throw InputError(source, 0, "", TooLarge());
  TextStreambuf in(text);
  return ParseStream(&in, source, keep);
}

namespace {

// Opens a JSON input, refusing a regular file larger than kMaxJsonBytes before reading it.
InputFile OpenJsonInput(const std::string& path) {
  InputFile input = OpenInputFile(path);
  std::error_code error;
  if (input.seekable && std::filesystem::file_size(path, error) > kMaxJsonBytes && !error) {
    throw InputError(path, 0, "", TooLarge());
  }
  return input;
}

}  // namespace

Json Json::ParseFile(const std::string& path, const JsonKeep& keep) {
  InputFile input = OpenJsonInput(path);
  Json document = ParseStream(input.stream->rdbuf(), path, keep);
  if (input.stream->bad()) throw InputError(path, 0, "", "read error");
  return document;
}

std::string ReadJsonText(const std::string& path) {
  InputFile input = OpenJsonInput(path);
  std::string text;
  char buffer[1 << 16];
  while (*input.stream) {
    input.stream->read(buffer, sizeof(buffer));
    const std::size_t got = static_cast<std::size_t>(input.stream->gcount());
    if (text.size() + got > kMaxJsonBytes) throw InputError(path, 0, "", TooLarge());
    text.append(buffer, got);
  }
  if (input.stream->bad()) throw InputError(path, 0, "", "read error");
  return text;
}

}  // namespace adsbtrack
