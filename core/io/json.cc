#include "core/io/json.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "core/errors.h"
#include "core/io/input_file.h"

namespace adsbtrack {

std::string JsonNumber(double value) {
  if (!std::isfinite(value)) return "null";
  char buffer[32];
  if (value == std::floor(value) && std::fabs(value) < 9007199254740992.0) {
    std::snprintf(buffer, sizeof(buffer), "%.0f", value);  // integers stay integers
    return buffer;
  }
  // Shortest of 15, 16 or 17 significant digits that round-trips (17 always does).
  for (int precision = 15; precision <= 17; ++precision) {
    std::snprintf(buffer, sizeof(buffer), "%.*g", precision, value);
    if (std::strtod(buffer, nullptr) == value) break;
  }
  return buffer;
}

const Json* Json::Find(const std::string& key) const {
  for (const auto& member : members_) {
    if (member.first == key) return &member.second;
  }
  return nullptr;
}

Json& Json::Set(const std::string& key, Json value) {
  type_ = Type::kObject;
  for (auto& member : members_) {
    if (member.first == key) {
      member.second = std::move(value);
      return member.second;
    }
  }
  members_.emplace_back(key, std::move(value));
  return members_.back().second;
}

Json& Json::operator[](const std::string& key) {
  type_ = Type::kObject;
  for (auto& member : members_) {
    if (member.first == key) return member.second;
  }
  members_.emplace_back(key, Json());
  return members_.back().second;
}

namespace {

void AppendEscaped(const std::string& text, std::string* out) {
  out->push_back('"');
  for (const char c : text) {
    switch (c) {
      case '"': *out += "\\\""; break;
      case '\\': *out += "\\\\"; break;
      case '\n': *out += "\\n"; break;
      case '\r': *out += "\\r"; break;
      case '\t': *out += "\\t"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buffer[8];
          std::snprintf(buffer, sizeof(buffer), "\\u%04x", c);
          *out += buffer;
        } else {
          out->push_back(c);
        }
    }
  }
  out->push_back('"');
}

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
    case Type::kString: AppendEscaped(string_, out); return;
    case Type::kArray:
      if (items_.empty()) {
        *out += "[]";
        return;
      }
      if (IsScalarArray(items_)) {
        out->push_back('[');
        for (size_t i = 0; i < items_.size(); ++i) {
          if (i > 0) *out += ", ";
          items_[i].DumpTo(out, indent, depth + 1);
        }
        out->push_back(']');
        return;
      }
      *out += "[\n";
      for (size_t i = 0; i < items_.size(); ++i) {
        *out += pad;
        items_[i].DumpTo(out, indent, depth + 1);
        *out += i + 1 < items_.size() ? ",\n" : "\n";
      }
      *out += closing_pad + "]";
      return;
    case Type::kObject:
      if (members_.empty()) {
        *out += "{}";
        return;
      }
      *out += "{\n";
      for (size_t i = 0; i < members_.size(); ++i) {
        *out += pad;
        AppendEscaped(members_[i].first, out);
        *out += ": ";
        members_[i].second.DumpTo(out, indent, depth + 1);
        *out += i + 1 < members_.size() ? ",\n" : "\n";
      }
      *out += closing_pad + "}";
      return;
  }
}

std::string Json::Dump(int indent) const {
  std::string out;
  DumpTo(&out, indent, 0);
  out.push_back('\n');
  return out;
}

class JsonParser {
 public:
  JsonParser(const std::string& text, const std::string& source) : text_(text), source_(source) {}

  Json ParseDocument() {
    Json value = ParseValue(0);
    SkipSpace();
    if (pos_ != text_.size()) Fail("unexpected text after the JSON value");
    return value;
  }

 private:
  [[noreturn]] void Fail(const std::string& what) const {
    throw InputError(source_, line_, "", "invalid JSON: " + what);
  }

  void SkipSpace() {
    while (pos_ < text_.size()) {
      const char c = text_[pos_];
      if (c == '\n') {
        ++line_;
      } else if (c != ' ' && c != '\t' && c != '\r') {
        return;
      }
      ++pos_;
    }
  }

  Json ParseValue(int depth) {
    if (depth > 64) Fail("nesting deeper than 64");
    SkipSpace();
    if (pos_ >= text_.size()) Fail("unexpected end of input");
    const int line = line_;
    Json value;
    const char c = text_[pos_];
    if (c == '{') {
      value = ParseObject(depth);
    } else if (c == '[') {
      value = ParseArray(depth);
    } else if (c == '"') {
      value = Json(ParseString());
    } else if (c == 't' || c == 'f' || c == 'n') {
      value = ParseLiteral();
    } else {
      value = Json(ParseNumber());
    }
    value.line_ = line;
    return value;
  }

  Json ParseObject(int depth) {
    Json object = Json::Object();
    ++pos_;
    SkipSpace();
    if (pos_ < text_.size() && text_[pos_] == '}') {
      ++pos_;
      return object;
    }
    while (true) {
      SkipSpace();
      if (pos_ >= text_.size() || text_[pos_] != '"') Fail("expected a quoted key");
      std::string key = ParseString();
      if (object.Find(key) != nullptr) Fail("duplicate key \"" + key + "\"");
      SkipSpace();
      if (pos_ >= text_.size() || text_[pos_] != ':') Fail("expected ':' after a key");
      ++pos_;
      object.members_.emplace_back(std::move(key), ParseValue(depth + 1));
      SkipSpace();
      if (pos_ >= text_.size()) Fail("unexpected end of input in an object");
      if (text_[pos_] == ',') {
        ++pos_;
        continue;
      }
      if (text_[pos_] == '}') {
        ++pos_;
        return object;
      }
      Fail("expected ',' or '}' in an object");
    }
  }

  Json ParseArray(int depth) {
    Json array = Json::Array();
    ++pos_;
    SkipSpace();
    if (pos_ < text_.size() && text_[pos_] == ']') {
      ++pos_;
      return array;
    }
    while (true) {
      array.items_.push_back(ParseValue(depth + 1));
      SkipSpace();
      if (pos_ >= text_.size()) Fail("unexpected end of input in an array");
      if (text_[pos_] == ',') {
        ++pos_;
        continue;
      }
      if (text_[pos_] == ']') {
        ++pos_;
        return array;
      }
      Fail("expected ',' or ']' in an array");
    }
  }

  std::string ParseString() {
    ++pos_;  // opening quote
    std::string out;
    while (pos_ < text_.size()) {
      const char c = text_[pos_++];
      if (c == '"') return out;
      if (c == '\n') Fail("newline inside a string");
      if (c != '\\') {
        out.push_back(c);
        continue;
      }
      if (pos_ >= text_.size()) break;
      const char e = text_[pos_++];
      switch (e) {
        case '"': out.push_back('"'); break;
        case '\\': out.push_back('\\'); break;
        case '/': out.push_back('/'); break;
        case 'b': out.push_back('\b'); break;
        case 'f': out.push_back('\f'); break;
        case 'n': out.push_back('\n'); break;
        case 'r': out.push_back('\r'); break;
        case 't': out.push_back('\t'); break;
        case 'u': {
          if (pos_ + 4 > text_.size()) Fail("truncated \\u escape");
          unsigned code = 0;
          for (int i = 0; i < 4; ++i) {
            const char h = text_[pos_++];
            code <<= 4;
            if (h >= '0' && h <= '9') code |= static_cast<unsigned>(h - '0');
            else if (h >= 'a' && h <= 'f') code |= static_cast<unsigned>(h - 'a' + 10);
            else if (h >= 'A' && h <= 'F') code |= static_cast<unsigned>(h - 'A' + 10);
            else Fail("bad \\u escape");
          }
          // UTF-8 encode (surrogate pairs are kept as two code units).
          if (code < 0x80) {
            out.push_back(static_cast<char>(code));
          } else if (code < 0x800) {
            out.push_back(static_cast<char>(0xC0 | (code >> 6)));
            out.push_back(static_cast<char>(0x80 | (code & 0x3F)));
          } else {
            out.push_back(static_cast<char>(0xE0 | (code >> 12)));
            out.push_back(static_cast<char>(0x80 | ((code >> 6) & 0x3F)));
            out.push_back(static_cast<char>(0x80 | (code & 0x3F)));
          }
          break;
        }
        default: Fail("bad escape in a string");
      }
    }
    Fail("unterminated string");
  }

  Json ParseLiteral() {
    auto starts = [&](const char* word) {
      return text_.compare(pos_, std::char_traits<char>::length(word), word) == 0;
    };
    if (starts("true")) { pos_ += 4; return Json(true); }
    if (starts("false")) { pos_ += 5; return Json(false); }
    if (starts("null")) { pos_ += 4; return Json(); }
    Fail("unknown literal");
  }

  double ParseNumber() {
    const size_t start = pos_;
    if (pos_ < text_.size() && (text_[pos_] == '-' || text_[pos_] == '+')) ++pos_;
    while (pos_ < text_.size()) {
      const char c = text_[pos_];
      if ((c >= '0' && c <= '9') || c == '.' || c == 'e' || c == 'E' || c == '-' || c == '+') {
        ++pos_;
      } else {
        break;
      }
    }
    if (pos_ == start) Fail("unexpected character '" + std::string(1, text_[pos_]) + "'");
    const std::string token = text_.substr(start, pos_ - start);
    char* end = nullptr;
    const double value = std::strtod(token.c_str(), &end);
    if (end != token.c_str() + token.size()) Fail("bad number \"" + token + "\"");
    if (!std::isfinite(value)) Fail("number out of range \"" + token + "\"");
    return value;
  }

  const std::string& text_;
  const std::string& source_;
  size_t pos_ = 0;
  int line_ = 1;
};

Json Json::Parse(const std::string& text, const std::string& source) {
  return JsonParser(text, source).ParseDocument();
}

Json Json::ParseFile(const std::string& path) {
  return Parse(ReadInputText(path), path);
}

}  // namespace adsbtrack
