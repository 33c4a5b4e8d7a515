// The KML export parsed as XML: well-formed (every element closed in order), one Placemark per
// track, named with the callsign when the track has one ("AFR123 3c6444 #0"), with the
// icao24 and segment otherwise; the callsign also as ExtendedData.
#include "core/io/estimate_export.h"

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

namespace adsbtrack {
namespace {

struct Element {
  std::string path;  // "kml/Document/Placemark/name"
  std::string text;  // its character data
};

// A minimal XML reader for the export's own output: the declaration, start and end tags
// (attributes skipped), character data with the five predefined entities. Fails the test on
// a tag closed out of order or left open.
std::vector<Element> ParseXml(const std::string& xml) {
  std::vector<Element> elements;
  std::vector<std::string> open;
  std::vector<size_t> open_index;
  size_t at = 0;
  const auto path = [&] {
    std::string p;
    for (const std::string& name : open) p += (p.empty() ? "" : "/") + name;
    return p;
  };
  while (at < xml.size()) {
    if (xml[at] != '<') {
      const size_t end = xml.find('<', at);
      std::string text = xml.substr(at, end - at);
      for (const auto& [entity, c] : std::vector<std::pair<std::string, std::string>>{
               {"&lt;", "<"}, {"&gt;", ">"}, {"&quot;", "\""}, {"&apos;", "'"}, {"&amp;", "&"}}) {
        for (size_t e = text.find(entity); e != std::string::npos; e = text.find(entity, e + 1)) {
          text.replace(e, entity.size(), c);
        }
      }
      if (!open_index.empty()) elements[open_index.back()].text += text;
      at = end;
      continue;
    }
    const size_t close = xml.find('>', at);
    EXPECT_NE(close, std::string::npos) << "unterminated tag at " << at;
    if (close == std::string::npos) break;
    const std::string tag = xml.substr(at + 1, close - at - 1);
    at = close + 1;
    if (tag.front() == '?') continue;  // the declaration
    if (tag.front() == '/') {
      EXPECT_FALSE(open.empty()) << "</" << tag << "> closes nothing";
      if (open.empty()) break;
      EXPECT_EQ(tag.substr(1), open.back()) << "closed out of order";
      open.pop_back();
      open_index.pop_back();
      continue;
    }
    const bool empty_element = tag.back() == '/';
    const std::string name = tag.substr(0, tag.find_first_of(" /"));
    open.push_back(name);
    elements.push_back({path(), ""});
    open_index.push_back(elements.size() - 1);
    if (empty_element) {
      open.pop_back();
      open_index.pop_back();
    }
  }
  EXPECT_TRUE(open.empty()) << "left open: " << path();
  return elements;
}

std::string Kml(const std::string& csv) {
  std::ostringstream out;
  EstimateExport kml(ExportFormat::kKml, &out, "test.kml");
  kml << csv;
  kml.Close();
  return out.str();
}

std::vector<std::string> Texts(const std::vector<Element>& elements, const std::string& path) {
  std::vector<std::string> texts;
  for (const Element& e : elements) {
    if (e.path == path) texts.push_back(e.text);
  }
  return texts;
}

TEST(EstimateExport, KmlPlacemarksAreNamedWithTheCallsignWhenKnown) {
  const std::string csv =
      "icao24,t_s,lon_deg,lat_deg,alt_m,segment,callsign,time_utc\n"
      "3c6444,0,2.0,48.0,10000,0,,2024-01-01T00:00:00.000Z\n"
      "3c6444,1,2.1,48.0,10000,0,AFR123,2024-01-01T00:00:01.000Z\n"  // known from here on
      "3c6444,90,2.2,48.0,10000,1,AFR123,2024-01-01T00:01:30.000Z\n"
      "3c6444,91,2.3,48.0,10000,1,AFR123,2024-01-01T00:01:31.000Z\n"
      "4b1a2c,5,8.0,47.0,9000,0,,2024-01-01T00:00:05.000Z\n"
      "4b1a2c,6,8.1,47.0,9000,0,,2024-01-01T00:00:06.000Z\n"
      "4b1a2d,7,8.0,46.0,9000,0,EZY&1,2024-01-01T00:00:07.000Z\n";
  const std::vector<Element> elements = ParseXml(Kml(csv));
  EXPECT_EQ(Texts(elements, "kml/Document/Placemark/name"),
            (std::vector<std::string>{"AFR123 3c6444 #0", "AFR123 3c6444 #1", "4b1a2c #0",
                                      "EZY&1 4b1a2d #0"}));
  EXPECT_EQ(Texts(elements, "kml/Document/Placemark/ExtendedData/Data/value"),
            (std::vector<std::string>{"AFR123", "AFR123", "EZY&1"}));
  EXPECT_EQ(Texts(elements, "kml/Document/Placemark/TimeSpan/begin").size(), 4u);
}

TEST(EstimateExport, KmlNamesASingleFlightWithoutIcao24AsATrack) {
  const std::string csv = "t_s,lon_deg,lat_deg,alt_m,segment\n0,2.0,48.0,100,0\n1,2.1,48.0,100,0\n";
  const std::vector<Element> elements = ParseXml(Kml(csv));
  EXPECT_EQ(Texts(elements, "kml/Document/Placemark/name"),
            std::vector<std::string>{"track #0"});
}

}  // namespace
}  // namespace adsbtrack
