#include "core/io/estimate_export.h"

#include <charconv>
#include <cmath>
#include <exception>
#include <streambuf>
#include <string_view>
#include <vector>

#include "core/io/csv_table.h"
#include "core/util/errors.h"

namespace adsbtrack {
namespace {

// JSON string (icao24 codes are hex; escaped anyway).
std::string Quoted(std::string_view text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    if (static_cast<unsigned char>(c) < 0x20) continue;
    out += c;
  }
  return out + "\"";
}

std::string Xml(std::string_view text) {
  std::string out;
  for (const char c : text) {
    if (c == '&') out += "&amp;";
    else if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else out += c;
  }
  return out;
}

}  // namespace

ExportFormat ParseExportFormat(const std::string& name) {
  if (name == "csv") return ExportFormat::kCsv;
  if (name == "geojson") return ExportFormat::kGeoJson;
  if (name == "kml") return ExportFormat::kKml;
  throw UsageError("--export must be csv, geojson or kml (got '" + name + "')");
}

// Splits the CSV text into lines and the lines into tracks.
class EstimateExportBuffer : public std::streambuf {
 public:
  EstimateExportBuffer(ExportFormat format, std::ostream* out, std::string name)
      : format_(format), out_(out), name_(std::move(name)) {}

  void Close() {
    if (!pending_.empty()) SafeLine(pending_);
    pending_.clear();
    if (error_) std::rethrow_exception(error_);
    EndTrack();
    if (!header_seen_) throw InputError(name_, 0, "", "no estimate rows to export");
    *out_ << (format_ == ExportFormat::kGeoJson ? "\n]}\n" : "</Document>\n</kml>\n");
  }

 protected:
  int_type overflow(int_type c) override {
    if (traits_type::eq_int_type(c, traits_type::eof())) return traits_type::not_eof(c);
    const char ch = traits_type::to_char_type(c);
    xsputn(&ch, 1);
    return c;
  }
  std::streamsize xsputn(const char* s, std::streamsize n) override {
    std::string_view text(s, static_cast<size_t>(n));
    while (!text.empty()) {
      const size_t end = text.find('\n');
      if (end == std::string_view::npos) {
        pending_.append(text);
        break;
      }
      pending_.append(text.substr(0, end));
      SafeLine(pending_);
      pending_.clear();
      text.remove_prefix(end + 1);
    }
    return n;
  }

 private:
  // The ostream would swallow an exception thrown here: the first one is kept for Close().
  void SafeLine(const std::string& line) {
    if (error_) return;
    try {
      Line(line);
    } catch (...) {
      error_ = std::current_exception();
    }
  }

  struct Vertex {
    double t_s, lon_deg, lat_deg, alt_m;
    std::string time_utc;  // the row's time_utc, "" when it has none
  };

  static int Index(const std::vector<std::string_view>& header, std::string_view column) {
    for (size_t i = 0; i < header.size(); ++i) {
      if (header[i] == column) return static_cast<int>(i);
    }
    return -1;
  }

  double Number(std::string_view field, const char* column) const {
    double value = std::nan("");
    const auto [end, error] = std::from_chars(field.data(), field.data() + field.size(), value);
    if (field.empty() || error != std::errc() || end != field.data() + field.size() ||
        !std::isfinite(value)) {
      throw InputError(name_, line_, column,
                       "cannot export this row (no geodetic position: the input has no grid)");
    }
    return value;
  }

  void Line(const std::string& line) {
    ++line_;
    if (line.empty()) return;
    CsvTable::SplitLine(line, &fields_, &unquoted_);
    const std::vector<std::string_view>& fields = fields_;
    if (!header_seen_) {
      header_seen_ = true;
      icao24_ = Index(fields, "icao24");
      t_ = Index(fields, "t_s");
      lon_ = Index(fields, "lon_deg");
      lat_ = Index(fields, "lat_deg");
      alt_ = Index(fields, "alt_m");
      segment_ = Index(fields, "segment");
      callsign_ = Index(fields, "callsign");
      time_utc_ = Index(fields, "time_utc");
      if (t_ < 0 || lon_ < 0 || lat_ < 0 || alt_ < 0 || segment_ < 0) {
        throw std::logic_error("estimate export: the estimate CSV header lacks a column");
      }
      *out_ << (format_ == ExportFormat::kGeoJson
                    ? "{\"type\": \"FeatureCollection\", \"features\": [\n"
                    : "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
                      "<kml xmlns=\"http://www.opengis.net/kml/2.2\">\n<Document>\n");
      return;
    }
    const std::string icao24 = icao24_ >= 0 ? std::string(fields.at(icao24_)) : std::string();
    const std::string segment(fields.at(segment_));
    if (!vertices_.empty() && (icao24 != track_icao24_ || segment != track_segment_)) EndTrack();
    track_icao24_ = icao24;
    track_segment_ = segment;
    vertices_.push_back({Number(fields.at(t_), "t_s"), Number(fields.at(lon_), "lon_deg"),
                         Number(fields.at(lat_), "lat_deg"), Number(fields.at(alt_), "alt_m"),
                         time_utc_ >= 0 ? std::string(fields.at(time_utc_)) : std::string()});
    // The track's callsign: the latest known at its last row.
    if (callsign_ >= 0 && !fields.at(callsign_).empty()) track_callsign_ = fields.at(callsign_);
  }

  void EndTrack() {
    if (vertices_.empty()) return;
    if (format_ == ExportFormat::kGeoJson) {
      WriteGeoJson();
    } else {
      WriteKml();
    }
    vertices_.clear();
    track_callsign_.clear();
    ++features_;
  }

  static void Coordinate(std::string* out, double value, int decimals) {
    char buffer[48];
    std::snprintf(buffer, sizeof(buffer), "%.*f", decimals, value);
    *out += buffer;
  }

  // A vertex's position as both formats write it: lon and lat to 7 decimals (about 1 cm), alt_m
  // to 2, joined by `separator`.
  static void LonLatAlt(std::string* out, const Vertex& vertex, const char* separator) {
    Coordinate(out, vertex.lon_deg, 7);
    *out += separator;
    Coordinate(out, vertex.lat_deg, 7);
    *out += separator;
    Coordinate(out, vertex.alt_m, 2);
  }

  // A vertex's UTC time as a JSON value: its text, or null.
  static std::string UtcJson(const Vertex& vertex) {
    return vertex.time_utc.empty() ? std::string("null") : Quoted(vertex.time_utc);
  }

  void WriteGeoJson() {
    std::string f = features_ > 0 ? ",\n" : "";
    const bool point = vertices_.size() == 1;
    f += "{\"type\": \"Feature\", \"geometry\": {\"type\": \"";
    f += point ? "Point\", \"coordinates\": " : "LineString\", \"coordinates\": [";
    for (size_t i = 0; i < vertices_.size(); ++i) {
      if (i > 0) f += ", ";
      f += "[";
      LonLatAlt(&f, vertices_[i], ", ");
      f += "]";
    }
    f += point ? "}" : "]}";
    f += ", \"properties\": {\"icao24\": " + Quoted(track_icao24_) + ", \"callsign\": " +
         (track_callsign_.empty() ? std::string("null") : Quoted(track_callsign_)) +
         ", \"segment\": " + (track_segment_.empty() ? "0" : track_segment_) +
         ", \"points\": " + std::to_string(vertices_.size()) + ", \"start_t_s\": ";
    Coordinate(&f, vertices_.front().t_s, 3);
    f += ", \"end_t_s\": ";
    Coordinate(&f, vertices_.back().t_s, 3);
    f += ", \"start_utc\": " + UtcJson(vertices_.front()) +
         ", \"end_utc\": " + UtcJson(vertices_.back()) + ", \"times_s\": [";
    for (size_t i = 0; i < vertices_.size(); ++i) {
      if (i > 0) f += ", ";
      Coordinate(&f, vertices_[i].t_s, 3);
    }
    f += "], \"times_utc\": [";
    for (size_t i = 0; i < vertices_.size(); ++i) {
      if (i > 0) f += ", ";
      f += UtcJson(vertices_[i]);
    }
    f += "]}}";
    *out_ << f;
  }

  void WriteKml() {
    // "AFR123 3c6444 #0": callsign (when known), icao24 ("track" for a single flight), segment.
    std::string name = track_callsign_.empty() ? std::string() : track_callsign_ + " ";
    name += (track_icao24_.empty() ? std::string("track") : track_icao24_) + " #" + track_segment_;
    std::string k = "<Placemark><name>" + Xml(name) + "</name>";
    if (!track_callsign_.empty()) {
      k += "<ExtendedData><Data name=\"callsign\"><value>" + Xml(track_callsign_) +
           "</value></Data></ExtendedData>";
    }
    // A time span only where the estimates say when in UTC (time_utc).
    if (!vertices_.front().time_utc.empty() && !vertices_.back().time_utc.empty()) {
      k += "<TimeSpan><begin>" + Xml(vertices_.front().time_utc) + "</begin><end>" +
           Xml(vertices_.back().time_utc) + "</end></TimeSpan>";
    }
    const bool point = vertices_.size() == 1;
    k += point ? "<Point>" : "<LineString>";
    k += "<altitudeMode>absolute</altitudeMode><coordinates>";
    for (size_t i = 0; i < vertices_.size(); ++i) {
      if (i > 0) k += " ";
      LonLatAlt(&k, vertices_[i], ",");
    }
    k += "</coordinates>";
    k += point ? "</Point>" : "</LineString>";
    k += "</Placemark>\n";
    *out_ << k;
  }

  ExportFormat format_;
  std::ostream* out_;
  std::string name_;
  std::string pending_;
  std::vector<std::string_view> fields_;  // of the current line, into pending_ or unquoted_
  std::string unquoted_;
  int line_ = 0;
  bool header_seen_ = false;
  int icao24_ = -1, t_ = -1, lon_ = -1, lat_ = -1, alt_ = -1, segment_ = -1;
  int callsign_ = -1, time_utc_ = -1;  // -1: absent
  std::string track_icao24_, track_segment_, track_callsign_;
  std::vector<Vertex> vertices_;
  size_t features_ = 0;
  std::exception_ptr error_;
};

EstimateExport::EstimateExport(ExportFormat format, std::ostream* destination, std::string name)
    : std::ostream(nullptr),
      buffer_(std::make_unique<EstimateExportBuffer>(format, destination, std::move(name))) {
  rdbuf(buffer_.get());
}

EstimateExport::~EstimateExport() = default;

void EstimateExport::Close() { buffer_->Close(); }

}  // namespace adsbtrack
