#include "plots/estimate_index.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "plots/tick_formats.h"

namespace adsbtrack {
namespace plots {
namespace {

std::string Duration(double seconds) {
  char buffer[64];
  const double s = std::max(0.0, std::round(seconds));
  if (s >= 3600.0) {
    std::snprintf(buffer, sizeof(buffer), "%.0f h %02.0f min", std::floor(s / 3600.0),
                  std::floor(std::fmod(s, 3600.0) / 60.0));
  } else {
    std::snprintf(buffer, sizeof(buffer), "%.0f min %.0f s", std::floor(s / 60.0),
                  std::fmod(s, 60.0));
  }
  return buffer;
}

}  // namespace

std::string HtmlEscape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string TimeSpanText(double t_first_s, double t_last_s) {
  const std::string duration = " (" + Duration(t_last_s - t_first_s) + ")";
  if (!IsUnixClockTime(t_first_s) || !IsUnixClockTime(t_last_s)) {
    char buffer[96];
    std::snprintf(buffer, sizeof(buffer), "t_s %.6g to %.6g s", t_first_s, t_last_s);
    return buffer + duration;
  }
  const std::string first_date = UtcDate(t_first_s), last_date = UtcDate(t_last_s);
  std::string text = first_date + " " + FormatClockTick(t_first_s, 1.0) + " to ";
  if (last_date != first_date) text += last_date + " ";
  return text + FormatClockTick(t_last_s, 1.0) + " UTC" + duration;
}

std::string IndexHtml(const IndexPage& page) {
  std::ostringstream html;
  const std::string title = "adsbtrack plot: " + HtmlEscape(page.estimates_name);
  html << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>"
       << title << "</title>\n<style>\n"
       << "body{font-family:sans-serif;margin:1.5em}table{border-collapse:collapse}"
       << "td,th{border:1px solid #ccc;padding:4px 8px;vertical-align:top;text-align:left}"
       << "td.n{text-align:right}img.thumb{width:360px}img.overview{max-width:100%}\n"
       << "</style>\n</head>\n<body>\n<h1>" << title << "</h1>\n<p>"
       << page.aircraft.size() << " aircraft drawn";
  if (page.left_out.count > 0) html << ", " << page.left_out.count << " left out";
  html << ". " << HtmlEscape(page.selection_note) << "</p>\n";
  if (!page.overview.empty()) {
    html << "<p><a href=\"" << HtmlEscape(page.overview) << "\"><img class=\"overview\" src=\""
         << HtmlEscape(page.overview) << "\" alt=\"every drawn aircraft on one map\"></a></p>\n";
  }
  html << "<table id=\"aircraft\">\n<tr><th>icao24</th><th>callsign</th><th>time span</th>"
       << "<th>rows (messages)</th><th>segments</th><th>map</th><th>figures</th></tr>\n";
  for (const IndexAircraft& aircraft : page.aircraft) {
    std::string callsigns;
    for (const std::string& callsign : aircraft.callsigns) {
      callsigns += (callsigns.empty() ? "" : ", ") + HtmlEscape(callsign);
    }
    html << "<tr class=\"aircraft\"><td>" << HtmlEscape(aircraft.name) << "</td><td>"
         << callsigns << "</td><td>" << TimeSpanText(aircraft.t_first_s, aircraft.t_last_s)
         << "</td><td class=\"n\">" << aircraft.rows << "</td><td class=\"n\">"
         << aircraft.segments << "</td><td>";
    if (!aircraft.figures.empty()) {
      const std::string map = HtmlEscape(aircraft.figures.front());
      html << "<a href=\"" << map << "\"><img class=\"thumb\" src=\"" << map << "\" alt=\"map of "
           << HtmlEscape(aircraft.name) << "\"></a>";
    }
    html << "</td><td>";
    for (const std::string& figure : aircraft.figures) {
      html << "<a href=\"" << HtmlEscape(figure) << "\">" << HtmlEscape(figure) << "</a><br>";
    }
    html << "</td></tr>\n";
  }
  html << "</table>\n";
  if (page.left_out.count > 0) {
    html << "<h2>Left out</h2>\n<table id=\"left_out\">\n<tr><th>icao24</th>"
         << "<th>rows (messages)</th></tr>\n";
    for (const LeftOutAircraft& aircraft : page.left_out.named) {
      html << "<tr class=\"left_out\"><td>"
           << HtmlEscape(aircraft.icao24.empty() ? "track" : aircraft.icao24)
           << "</td><td class=\"n\">" << aircraft.rows << "</td></tr>\n";
    }
    html << "</table>\n";
    if (page.left_out.count > page.left_out.named.size()) {
      html << "<p>and " << page.left_out.count - page.left_out.named.size()
           << " more with fewer rows.</p>\n";
    }
  }
  html << "</body>\n</html>\n";
  return html.str();
}

}  // namespace plots
}  // namespace adsbtrack
