// The estimate CSV (core/io/estimate_csv.h) as a map: GeoJSON or KML, one feature per track.
//
// EstimateExport is an std::ostream that takes the estimate CSV's text as WriteEstimateCsv
// writes it (header, then the rows track after track) and writes, as each track ends:
//   - GeoJSON (RFC 7946): a FeatureCollection; per track (icao24, segment) a Feature whose
//     geometry is a LineString of [lon_deg, lat_deg, alt_m] (WGS84; a Point for a track of one
//     row) and whose properties are icao24 (empty for a single flight), callsign (the
//     track's last row's, null when unknown), segment, points, start_t_s, end_t_s,
//     start_utc, end_utc (the first and last row's time_utc, ISO 8601 UTC with
//     milliseconds; null where the estimates have none: a clock that is not UNIX time),
//     times_s (t_s of each vertex, in order) and times_utc (each vertex's time_utc or null);
//   - KML 2.2: a Document with a Placemark per track named "CALLSIGN ICAO24 #SEGMENT"
//     ("AFR123 3c6444 #0"; without a known callsign "3c6444 #0"; a single flight without
//     icao24 "track #0"), its callsign also as ExtendedData (when known), a TimeSpan from its first to its last row's time_utc
//     (only when both have one), and a LineString (a Point for one row) with altitudeMode
//     absolute (alt_m above the ellipsoid as the estimate CSV gives it).
// Memory: one track's vertices at a time. Rows without lon/lat (Cartesian input without a
// grid) are refused: InputError from Close().
//
// WARNING 1: the altitude is the estimate's alt_m, height above the WGS84 ellipsoid; KML's
//   absolute mode means above mean sea level, up to ~100 m away (the geoid undulation).
#pragma once

#include <memory>
#include <ostream>
#include <string>

namespace adsbtrack {

enum class ExportFormat { kCsv, kGeoJson, kKml };

// "csv" | "geojson" | "kml"; throws UsageError naming --export.
ExportFormat ParseExportFormat(const std::string& name);

class EstimateExportBuffer;

class EstimateExport : public std::ostream {
 public:
  // Writes to `destination` (not owned); `name` names the output in errors.
  EstimateExport(ExportFormat format, std::ostream* destination, std::string name);
  ~EstimateExport() override;
  EstimateExport(const EstimateExport&) = delete;
  EstimateExport& operator=(const EstimateExport&) = delete;
  // Ends the last track and the document. Call once, after the last row; throws InputError
  // for rows the export cannot place.
  void Close();

 private:
  std::unique_ptr<EstimateExportBuffer> buffer_;
};

}  // namespace adsbtrack
