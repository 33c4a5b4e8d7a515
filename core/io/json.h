// The project's JSON document model: parsed by nlohmann-json with the line of every value
// kept (schema errors name it), written deterministically (core/io/json.cc).
//
// Numbers are doubles, written as the shortest text that reads back to the same double
// (integers below 2^53 without a fraction); objects keep their insertion order and reject
// duplicate keys, so written files are stable and diffable. Parse errors are InputError
// naming the file, the line and the key path (`r.json:7: summary.raw: invalid JSON: ...`).
#pragma once

#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace adsbtrack {

class Json {
 public:
  enum class Type { kNull, kBool, kNumber, kString, kArray, kObject };

  Json() = default;
  Json(std::nullptr_t) {}  // NOLINT(google-explicit-constructor)
  Json(bool value) : type_(Type::kBool), bool_(value) {}            // NOLINT
  Json(double value) : type_(Type::kNumber), number_(value) {}      // NOLINT
  Json(int value) : type_(Type::kNumber), number_(value) {}         // NOLINT
  Json(long value) : type_(Type::kNumber), number_(static_cast<double>(value)) {}  // NOLINT
  Json(unsigned long value)                                          // NOLINT
      : type_(Type::kNumber), number_(static_cast<double>(value)) {}
  Json(const char* value) : type_(Type::kString), string_(value) {}  // NOLINT
  Json(std::string value) : type_(Type::kString), string_(std::move(value)) {}  // NOLINT
  static Json Array() { Json j; j.type_ = Type::kArray; return j; }
  static Json Object() { Json j; j.type_ = Type::kObject; return j; }
  template <typename Container>
  static Json ArrayOf(const Container& values) {
    Json j = Array();
    for (const auto& v : values) j.Append(Json(v));
    return j;
  }

  Type type() const { return type_; }
  bool is_null() const { return type_ == Type::kNull; }
  bool is_number() const { return type_ == Type::kNumber; }
  bool is_string() const { return type_ == Type::kString; }
  bool is_array() const { return type_ == Type::kArray; }
  bool is_object() const { return type_ == Type::kObject; }
  bool is_bool() const { return type_ == Type::kBool; }

  double number() const { return number_; }
  bool boolean() const { return bool_; }
  const std::string& string() const { return string_; }
  const std::vector<Json>& items() const { return items_; }
  const std::vector<std::pair<std::string, Json>>& members() const { return members_; }
  // Line of the value in the parsed text (0 when built in code).
  int line() const { return line_; }

  // Object access. Find returns nullptr when absent; Set replaces or appends.
  const Json* Find(const std::string& key) const;
  Json& Set(const std::string& key, Json value);
  Json& operator[](const std::string& key);
  void Append(Json value) { type_ = Type::kArray; items_.push_back(std::move(value)); }
  size_t size() const { return type_ == Type::kArray ? items_.size() : members_.size(); }

  // Serialises with two-space indentation; arrays of numbers stay on one line.
  std::string Dump(int indent = 2) const;
  // Appends the value as Dump writes it at nesting `depth` (0: the document; its members'
  // values are at 1), without the final line end: a large document can be written a piece
  // at a time.
  void DumpTo(std::string* out, int indent, int depth) const;

  // Parses `text`; `source` names the file in error messages. Throws InputError.
  static Json Parse(const std::string& text, const std::string& source);
  static Json ParseFile(const std::string& path);

 private:
  friend class JsonParser;

  Type type_ = Type::kNull;
  bool bool_ = false;
  double number_ = 0.0;
  std::string string_;
  std::vector<Json> items_;
  std::vector<std::pair<std::string, Json>> members_;
  int line_ = 0;
};

// Formats a double as JSON: the shortest text that round-trips; non-finite -> null.
std::string JsonNumber(double value);

}  // namespace adsbtrack
