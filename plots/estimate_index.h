// index.html of `plot --estimates`: one page per estimate file that shows every drawn
// aircraft. The overview map first, then a table with, per aircraft (longest first), its
// icao24, callsign(s) when the CSV has a callsign column, its UTC time span and duration,
// its rows (one per message filtered) and segments, its map embedded as a thumbnail
// linking to the PNG, and a link to each of its figures; then the aircraft --max_tracks
// left out, with their rows (the longest kMaxNamedLeftOut by name, then how many more).
// Every text from the data is HTML-escaped; the page references only files next to it.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "plots/estimate_rows.h"

namespace adsbtrack {
namespace plots {

struct IndexAircraft {
  std::string name;                    // icao24, or "track" without one
  std::vector<std::string> callsigns;
  double t_first_s = 0.0, t_last_s = 0.0;
  size_t rows = 0, segments = 0;
  std::vector<std::string> figures;    // file names; the first is the thumbnail
};

struct IndexPage {
  std::string estimates_name;          // the estimate file, as the title names it
  std::string overview;                // file name of the overview map ("" for none)
  std::string selection_note;          // how the aircraft were chosen
  std::vector<IndexAircraft> aircraft;
  LeftOutReport left_out;
};

// & < > " ' as character references.
std::string HtmlEscape(std::string_view text);

// "2018-08-01 06:31:10 to 07:02:15 UTC (31 min 5 s)" (the second date too when it
// differs); for t_s that are not UNIX clock times (tick_formats.h IsUnixClockTime)
// "t_s 0 to 600 s (10 min 0 s)".
std::string TimeSpanText(double t_first_s, double t_last_s);

std::string IndexHtml(const IndexPage& page);

}  // namespace plots
}  // namespace adsbtrack
