// Any supported input file -> the Cartesian tracks the filters run on.
//
// Formats (`--format`): flight (the project's flight CSV), cartesian (t,x,y,z,vx,vy,vz),
// opensky (state-vector export), sbs (BaseStation / dump1090 port 30003), or auto (sniffed
// from the first non-comment line). Feeds with several aircraft give one track per
// aircraft and continuous segment (multi_aircraft = true: estimates carry icao24).
// Geodetic input is projected through one Gauss-Krueger grid per file (track_builder.h),
// or with LoadOptions::grid_per_track through one per track, whose central meridian and
// origin are the track's own first fix (unless `grid` fixes them); grids[i] is empty for
// Cartesian input.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/track/flight.h"
#include "core/track/geodesy.h"
#include "core/io/broadcast_log.h"
#include "core/io/feed_format.h"
#include "core/io/feed_report.h"
#include "core/io/flight_csv.h"
#include "core/io/input_file.h"
#include "core/io/read_report.h"
#include "core/track/track_builder.h"

namespace adsbtrack {

struct LoadOptions {
  CsvReadOptions csv;
  GridChoice grid;
  double gap_s = 30.0;  // feeds: a longer gap starts a new segment
  bool grid_per_track = false;  // `filter --origin=track`
  // Feeds (OpenSky, SBS-1, Mode S): `--altitude` (core/io/altitude_source.h). A flight or
  // Cartesian CSV has one altitude column: anything but auto is a UsageError for them.
  AltitudeSource altitude = AltitudeSource::kGeometricElseBarometric;
};

struct LoadedTracks {
  std::vector<CartesianTrack> tracks;
  std::vector<std::optional<GaussKrugerGrid>> grids;  // parallel to tracks
  bool multi_aircraft = false;
  ReadReport report;
  // Raw Mode S formats: every aircraft's broadcast accuracy categories over time, for
  // `--noise=broadcast` (core/noise/broadcast_noise.h); empty for the other formats, which
  // carry none.
  BroadcastLog broadcast;
};

LoadedTracks LoadTracks(const std::string& path, const std::string& format,
                        const LoadOptions& options);

// The two steps of LoadTracks on an input opened once: its format (`format` "auto":
// detected from its first lines, which the reader then gets again), then the tracks.
FeedFormat ResolveInputFormat(PeekableInput* input, const std::string& format);
LoadedTracks LoadTracks(PeekableInput* input, FeedFormat resolved, const LoadOptions& options);

// What LoadTracks hands a feed reader (OpenSky, SBS-1): gap_s and strict.
FeedReadOptions FeedReadOptionsFor(const LoadOptions& options);

// A feed reader's own options (OpenSkyReadOptions; SbsReadOptions, which the Mode S readers
// take too): FeedReadOptionsFor and the altitude source.
template <typename ReaderOptions>
ReaderOptions FeedReaderOptionsFor(const LoadOptions& options) {
  ReaderOptions reader;
  reader.feed = FeedReadOptionsFor(options);
  reader.altitude = options.altitude;
  return reader;
}

// Logs a warning that `tracks` aircraft were too far in longitude from the file's grid and
// got grids of their own (GridForTrack, core/track/track_builder.h); nothing when 0.
void LogOwnGrids(int tracks);

// The grid of each flight of a multi-track input: one at the first flight's first fix for
// every flight (an aircraft that grid cannot hold gets its own, GridForTrack), or one per
// flight at its own first fix (options.grid_per_track). Logs LogOwnGrids.
std::vector<GaussKrugerGrid> FlightGrids(const std::vector<Flight>& flights,
                                         const LoadOptions& options);
// A feed reader's counts as LoadTracks reports them (rows, messages used, skipped,
// duplicates, out of order, the altitude asked for and its counts).
ReadReport FeedReadReport(const FeedReport& feed, AltitudeSource altitude);
// Throws UsageError when `altitude` is not auto for a format without a choice of altitude
// (flight, Cartesian).
void CheckAltitudeForFormat(FeedFormat format, AltitudeSource altitude);

// The same from a file's contents held in memory (the Python module); `name` stands for
// the file in messages.
LoadedTracks LoadTracksFromText(const std::string& text, const std::string& name,
                                const std::string& format, const LoadOptions& options);

}  // namespace adsbtrack
