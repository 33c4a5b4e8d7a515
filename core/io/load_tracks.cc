#include "core/io/load_tracks.h"

#include <glog/logging.h>

#include <sstream>

#include "core/util/errors.h"
#include "core/io/feed_format.h"
#include "core/io/feed_report.h"
#include "core/io/input_file.h"
#include "core/io/modes_reader.h"
#include "core/io/opensky_reader.h"
#include "core/io/sbs_reader.h"

namespace adsbtrack {
namespace {

// One grid per file, so every aircraft of a feed shares the frame of its first fix (an
// aircraft the file's grid cannot hold gets its own, GridForTrack); or one per track
// (grid_per_track), each in the frame of its own first fix.
void AddFlights(const std::vector<Flight>& flights, const LoadOptions& options,
                LoadedTracks* loaded) {
  if (flights.empty()) return;
  const std::vector<GaussKrugerGrid> grids = FlightGrids(flights, options);
  for (size_t i = 0; i < flights.size(); ++i) {
    loaded->tracks.push_back(ToCartesianTrack(flights[i], grids[i]));
    loaded->grids.emplace_back(grids[i]);
  }
}

// A feed's flights (every aircraft's segments) and its reader's counts.
void AddFeed(const std::vector<Flight>& flights, const FeedReport& feed,
             const LoadOptions& options, LoadedTracks* loaded) {
  AddFlights(flights, options, loaded);
  loaded->report = FeedReadReport(feed, options.altitude);
  loaded->multi_aircraft = true;
}

LoadedTracks LoadFromStream(std::istream& in, const std::string& path, FeedFormat resolved,
                           const LoadOptions& options) {
  CheckAltitudeForFormat(resolved, options.altitude);
  LoadedTracks loaded;
  switch (resolved) {
    case FeedFormat::kCartesian:
      loaded.tracks.push_back(ReadCartesianCsv(in, path, options.csv, &loaded.report));
      loaded.grids.emplace_back();
      break;
    case FeedFormat::kFlight: {
      std::vector<Flight> flight;  // one, read in place (a copy of 10^5 messages is 17 MB)
      flight.push_back(ReadFlightCsv(in, path, options.csv, &loaded.report));
      AddFlights(flight, options, &loaded);
      break;
    }
    case FeedFormat::kOpenSky: {
      FeedReport feed;
      AddFeed(ReadOpenSky(in, path, FeedReaderOptionsFor<OpenSkyReadOptions>(options), &feed),
              feed, options, &loaded);
      break;
    }
    case FeedFormat::kSbs: {
      FeedReport feed;
      AddFeed(ReadSbs(in, path, FeedReaderOptionsFor<SbsReadOptions>(options), &feed), feed,
              options, &loaded);
      break;
    }
    case FeedFormat::kAvr:
    case FeedFormat::kBeast:
    case FeedFormat::kModesCsv: {
      FeedReport feed;
      AddFeed(ReadModes(in, path, resolved, FeedReaderOptionsFor<SbsReadOptions>(options), &feed,
                        &loaded.broadcast),
              feed, options, &loaded);
      break;
    }
    case FeedFormat::kAuto:
      throw UsageError("format could not be resolved");
  }
  return loaded;
}

}  // namespace

std::vector<GaussKrugerGrid> FlightGrids(const std::vector<Flight>& flights,
                                         const LoadOptions& options) {
  std::vector<GaussKrugerGrid> grids;
  if (flights.empty()) return grids;
  grids.reserve(flights.size());
  const GaussKrugerGrid file_grid = MakeGrid(flights.front(), options.grid);
  int own_grids = 0;
  for (const Flight& flight : flights) {
    bool own = false;
    grids.push_back(options.grid_per_track && !flight.messages.empty()
                        ? MakeGrid(flight, options.grid)
                        : GridForTrack(file_grid, flight, &own));
    own_grids += own;
  }
  LogOwnGrids(own_grids);
  return grids;
}

void LogOwnGrids(int tracks) {
  if (tracks <= 0) return;
  LOG(WARNING) << tracks << " track(s) lie more than " << kMaxGridLongitudeOffsetDeg
               << " deg of longitude from the file's grid and were projected in grids of "
                  "their own (x_m, y_m then differ in frame; lon_deg, lat_deg do not)";
}

FeedReadOptions FeedReadOptionsFor(const LoadOptions& options) {
  FeedReadOptions feed;
  feed.max_gap_s = options.gap_s;
  feed.strict = options.csv.strict;  // every reader honours --strict
  return feed;
}

void CheckAltitudeForFormat(FeedFormat format, AltitudeSource altitude) {
  if (altitude == AltitudeSource::kGeometricElseBarometric) return;
  if (format == FeedFormat::kFlight || format == FeedFormat::kCartesian) {
    throw UsageError(std::string("--altitude=") + AltitudeSourceName(altitude) + ": a " +
                     FeedFormatName(format) +
                     " CSV has one altitude (alt_m, z) and no choice of source");
  }
}

ReadReport FeedReadReport(const FeedReport& feed, AltitudeSource altitude) {
  ReadReport report;
  report.altitude = altitude;
  report.altitude_fallbacks = feed.altitude_fallbacks;
  report.altitude_unavailable = feed.altitude_unavailable;
  report.velocity_unavailable = feed.velocity_unavailable;
  report.rows_read = feed.rows_read;
  report.rows_used = feed.messages_used;
  report.rows_skipped = feed.skipped_total();
  report.duplicates = feed.duplicates;
  report.out_of_order = feed.out_of_order;
  report.clock_outliers = feed.clock_outliers;
  report.clock_restarts = feed.clock_restarts;
  report.clock_steps = feed.clock_steps;
  report.address_twins = feed.address_twins;
  report.on_ground = feed.on_ground;
  report.ignored_records = feed.ignored_records;
  report.undecoded_messages = feed.undecoded_messages;
  report.positions_without_velocity = feed.positions_without_velocity;
  report.velocity_records = feed.velocity_records;
  report.messages_in_short_segments = feed.messages_in_short_segments;
  return report;
}

FeedFormat ResolveInputFormat(PeekableInput* input, const std::string& format) {
  // One open of the input, whatever it is: detection peeks at its first lines and the
  // reader gets them again (a pipe is never opened twice, core/io/input_file.h).
  FeedFormat resolved = ParseFeedFormat(format);
  if (resolved == FeedFormat::kAuto) {
    std::string peeked;
    resolved = DetectFeedFormat(input->stream(), input->name(), &peeked);
    input->Rewind(std::move(peeked));
  }
  return resolved;
}

LoadedTracks LoadTracks(PeekableInput* input, FeedFormat resolved, const LoadOptions& options) {
  return LoadFromStream(input->stream(), input->name(), resolved, options);
}

LoadedTracks LoadTracks(const std::string& path, const std::string& format,
                        const LoadOptions& options) {
  PeekableInput input(path);
  const FeedFormat resolved = ResolveInputFormat(&input, format);
  return LoadTracks(&input, resolved, options);
}

LoadedTracks LoadTracksFromText(const std::string& text, const std::string& name,
                                const std::string& format, const LoadOptions& options) {
  FeedFormat resolved = ParseFeedFormat(format);
  if (resolved == FeedFormat::kAuto) {
    std::istringstream peek(text);
    std::string peeked;
    resolved = DetectFeedFormat(peek, name, &peeked);
  }
  std::istringstream in(text);
  return LoadFromStream(in, name, resolved, options);
}

}  // namespace adsbtrack
