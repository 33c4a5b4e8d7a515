// An aircraft's callsign (flight identification): what ADS-B identification messages
// (TC 1-4, 8 characters of A-Z, 0-9, space; ICAO Annex 10 vol. IV), SBS-1 MSG,1 field 11
// and OpenSky's `callsign` column carry, without the padding.
//
// Held inline (8 bytes, '\0'-padded) so that the messages that carry it stay trivially
// copyable (the streaming filter's spool writes them as bytes, core/io/segment_spool.h).
// Text rule (ParseCallsign): surrounding spaces removed; then at most kMaxLength characters,
// each a letter, a digit or '-' (traffic writes glider registrations as D-KVLT). Anything
// else is not a callsign: no comma, quote or control byte ever reaches a CSV, JSON or KML
// output. Empty: unknown.
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <string_view>

namespace adsbtrack {

struct Callsign {
  static constexpr std::size_t kMaxLength = 8;
  std::array<char, kMaxLength> chars{};  // '\0' after the last character

  bool empty() const { return chars[0] == '\0'; }
  std::string_view view() const {
    std::size_t n = 0;
    while (n < kMaxLength && chars[n] != '\0') ++n;
    return std::string_view(chars.data(), n);
  }
  bool operator==(const Callsign& other) const { return chars == other.chars; }
  bool operator!=(const Callsign& other) const { return chars != other.chars; }
};

// `text` as a callsign by the rule above (an empty or all-space text: the empty callsign).
// False, *out untouched, when it is not one.
inline bool ParseCallsign(std::string_view text, Callsign* out) {
  while (!text.empty() && text.front() == ' ') text.remove_prefix(1);
  while (!text.empty() && text.back() == ' ') text.remove_suffix(1);
  if (text.size() > Callsign::kMaxLength) return false;
  Callsign callsign;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    const bool ok = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ||
                    c == '-';
    if (!ok) return false;
    callsign.chars[i] = c;
  }
  *out = callsign;
  return true;
}

// What a reader says of a text that is not a callsign.
inline constexpr const char* kNotACallsign = "not a callsign (up to 8 letters, digits or '-')";

}  // namespace adsbtrack
