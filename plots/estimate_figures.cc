#include "plots/estimate_figures.h"

#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>

#include "core/io/atomic_file.h"
#include "core/util/errors.h"
#include "plots/estimate_index.h"
#include "plots/estimate_maps.h"

namespace adsbtrack {
namespace plots {
namespace {

constexpr double kGridAgreement_m = 1.0;  // raw grid vs estimate grid, see the header

long long MicrosecondKey(double t_s) { return std::llround(t_s * 1e6); }

// The grid the aircraft's rows record (core/io/estimate_csv.h's grid_* columns), or none when
// the file has no such columns (written before them) or the rows no grid (Cartesian input).
// Every row of an aircraft must record the same grid: a row that differs is refused.
std::optional<GaussKrugerGrid> RecordedGrid(const AircraftRows& aircraft,
                                            const std::string& estimates_path) {
  const char* const names[3] = {"grid_origin_lat_deg", "grid_origin_lon_deg",
                                "grid_central_meridian_deg"};
  for (const char* name : names) {
    if (!aircraft.Has(name) || aircraft.Column(name).empty()) return std::nullopt;
  }
  for (size_t i = 0; i < aircraft.rows(); ++i) {
    for (const char* name : names) {
      const double value = aircraft.Column(name)[i], first = aircraft.Column(name)[0];
      if (!(value == first) && !(std::isnan(value) && std::isnan(first))) {
        throw InputError(estimates_path, aircraft.lines[i], name,
                         "differs from the aircraft's first row (one grid per aircraft)");
      }
    }
  }
  const double lat = aircraft.Column(names[0])[0], lon = aircraft.Column(names[1])[0];
  const double meridian = aircraft.Column(names[2])[0];
  if (!std::isfinite(lat) || !std::isfinite(lon) || !std::isfinite(meridian)) return std::nullopt;
  if (!(std::fabs(lat) <= 90.0 && std::fabs(lon) <= 180.0 && std::fabs(meridian) <= 180.0)) {
    throw InputError(estimates_path, aircraft.lines[0], names[0], "not a grid origin and meridian");
  }
  return GaussKrugerGrid(meridian, GeodeticPoint{lat, lon, 0.0});
}

// With a recorded grid, every raw fix is mapped into it through WGS84, whatever grid --input
// was read in (a subset of the input has another first fix, hence another grid); without one,
// the raw grid must be the estimates' (checked on one row).
RawFixes MatchRaw(const LoadedTracks& raw, const AircraftRows& aircraft,
                  const std::string& estimates_path) {
  RawFixes fixes;
  const std::optional<GaussKrugerGrid> recorded = RecordedGrid(aircraft, estimates_path);
  const std::vector<double>& t = aircraft.Column("t_s");
  double t_first = t.front(), t_last = t.front();
  for (double value : t) {
    t_first = std::min(t_first, value);
    t_last = std::max(t_last, value);
  }
  std::map<long long, size_t> row_at;
  for (size_t i = 0; i < t.size(); ++i) row_at.emplace(MicrosecondKey(t[i]), i);
  const bool geodetic = aircraft.Has("lon_deg") && aircraft.Has("lat_deg");
  bool checked = false;
  for (size_t r = 0; r < raw.tracks.size(); ++r) {
    const CartesianTrack& source = raw.tracks[r];
    if (!aircraft.icao24.empty() && source.icao24 != aircraft.icao24) continue;
    const std::optional<GaussKrugerGrid>& grid = raw.grids[r];
    for (const CartesianSample& s : source.samples) {
      if (!(s.t_s >= t_first && s.t_s <= t_last)) continue;
      Eigen::Vector3d p_m = s.obs.head<3>();
      if (recorded && grid) p_m = recorded->ToGrid(grid->ToGeodetic(p_m));
      fixes.t_s.push_back(s.t_s);
      fixes.x_m.push_back(p_m(0));
      fixes.y_m.push_back(p_m(1));
      fixes.z_m.push_back(p_m(2));
      double lon = std::nan(""), lat = std::nan("");
      if (grid) {
        const GeodeticPoint point = grid->ToGeodetic(s.obs.head<3>());
        lon = point.lon_deg;
        lat = point.lat_deg;
      }
      fixes.lon_deg.push_back(lon);
      fixes.lat_deg.push_back(lat);
      const auto row = row_at.find(MicrosecondKey(s.t_s));
      if (recorded || checked || row == row_at.end() || !grid || !geodetic) continue;
      const size_t i = row->second;
      const double row_lon = aircraft.Column("lon_deg")[i], row_lat = aircraft.Column("lat_deg")[i];
      if (!std::isfinite(row_lon) || !std::isfinite(row_lat)) continue;
      checked = true;
      const Eigen::Vector3d p = grid->ToGrid({row_lat, row_lon, 0.0});
      const double dx = p(0) - aircraft.Column("x_m")[i], dy = p(1) - aircraft.Column("y_m")[i];
      if (!(std::hypot(dx, dy) <= kGridAgreement_m)) {
        throw InputError(estimates_path, aircraft.lines[i], "x_m",
                         "not in the grid of --input (" + std::to_string(std::hypot(dx, dy)) +
                             " m off): give plot the --origin and --central_meridian_deg "
                             "that filter had");
      }
    }
  }
  return fixes;
}

std::string AircraftName(const AircraftRows& aircraft) {
  return aircraft.icao24.empty() ? std::string("track") : aircraft.icao24;
}

// "3c6586 DLH4AB": the name and the first callsign.
std::string ShortLabel(const AircraftRows& aircraft) {
  std::string label = AircraftName(aircraft);
  if (!aircraft.callsigns.empty()) label += " " + aircraft.callsigns.front();
  return label;
}

// "3c6586 DLH4AB, 3 segments": the figures' title.
std::string Title(const AircraftRows& aircraft) {
  const size_t segments = aircraft.SegmentRanges().size();
  return ShortLabel(aircraft) + ", " + std::to_string(segments) +
         (segments == 1 ? " segment" : " segments");
}

std::string SelectionNote(const EstimateFigureRequest& request, size_t drawn, size_t left_out) {
  std::string note;
  if (!request.track.empty()) note = "--track=" + request.track + ". ";
  if (left_out == 0) return note + "Every aircraft is drawn.";
  return note + "--max_tracks=" + std::to_string(request.max_tracks) + ": the " +
         std::to_string(drawn) + " aircraft with the most rows (messages filtered).";
}

}  // namespace

EstimateFigureFiles RenderEstimateFigures(const EstimateFigureRequest& request) {
  AircraftChoice choice = ChooseAircraft(request.estimates_path, request.track, request.max_tracks);
  ReadAircraftRows(request.estimates_path, request.track, &choice.drawn);
  std::optional<LoadedTracks> raw;
  if (!request.input_path.empty()) {
    raw = LoadTracks(request.input_path, request.input_format, request.load);
  }
  std::vector<std::optional<RawFixes>> fixes;
  MapBounds bounds;
  for (const AircraftRows& aircraft : choice.drawn) {
    fixes.emplace_back();
    if (raw) fixes.back() = MatchRaw(*raw, aircraft, request.estimates_path);
    AddToBounds(aircraft, fixes.back() ? &*fixes.back() : nullptr, &bounds);
  }
  const MapFrame frame(request.map, bounds, request.units);

  EstimateFigureFiles out;
  IndexPage page;
  page.estimates_name = std::filesystem::path(request.estimates_path).filename().string();
  page.overview = kOverviewFile;
  page.selection_note = SelectionNote(request, choice.drawn.size(), choice.left_out.count);
  std::vector<const AircraftRows*> drawn;
  std::vector<std::string> labels;
  for (size_t a = 0; a < choice.drawn.size(); ++a) {
    const AircraftRows& aircraft = choice.drawn[a];
    const RawFixes* raw_fixes = fixes[a] ? &*fixes[a] : nullptr;
    const std::string title = Title(aircraft);
    const std::string prefix = AircraftFilePrefix(aircraft.icao24, request.track);
    IndexAircraft entry;
    const auto add = [&](const std::string& suffix, Figure figure) {
      out.files.emplace_back(prefix + suffix, figure.EncodePng());
      entry.figures.push_back(prefix + suffix);
    };
    add("_top.png", AircraftMapFigure(aircraft, raw_fixes, frame, title + ": map"));
    add("_altitude.png", AltitudeFigure(aircraft, raw_fixes, request.units, title));
    if (aircraft.Has("vx_mps") && aircraft.Has("vy_mps") && aircraft.Has("vz_mps")) {
      add("_speed.png", SpeedFigure(aircraft, request.units, title));
    }
    add("_nis.png", NisFigure(aircraft, title));
    add("_mode_probabilities.png", ModeFigure(aircraft, title));
    add("_innovations.png", InnovationFigure(aircraft, request.units, title));
    const std::vector<double>& t = aircraft.Column("t_s");
    entry.name = AircraftName(aircraft);
    entry.callsigns = aircraft.callsigns;
    entry.t_first_s = *std::min_element(t.begin(), t.end());
    entry.t_last_s = *std::max_element(t.begin(), t.end());
    entry.rows = aircraft.rows();
    entry.segments = aircraft.SegmentRanges().size();
    page.aircraft.push_back(std::move(entry));
    drawn.push_back(&aircraft);
    labels.push_back(ShortLabel(aircraft));
  }
  std::string overview_title = page.estimates_name + ": " + std::to_string(drawn.size()) +
                               " aircraft";
  if (choice.left_out.count > 0) {
    overview_title += " (" + std::to_string(choice.left_out.count) +
                      " more with fewer rows not drawn)";
  }
  out.files.emplace_back(kOverviewFile,
                         OverviewMapFigure(drawn, labels, frame, overview_title).EncodePng());
  page.left_out = choice.left_out;
  out.files.emplace_back(kIndexFile, IndexHtml(page));
  out.left_out = std::move(choice.left_out);
  return out;
}

std::vector<std::string> WriteEstimateFigures(const EstimateFigureRequest& request,
                                              LeftOutReport* left_out) {
  EstimateFigureFiles rendered = RenderEstimateFigures(request);
  std::filesystem::create_directories(request.out_dir);
  std::vector<std::unique_ptr<AtomicFile>> files;
  std::vector<AtomicFile*> pointers;
  std::vector<std::string> written;
  for (const auto& [name, bytes] : rendered.files) {
    const std::string path = (std::filesystem::path(request.out_dir) / name).string();
    files.push_back(std::make_unique<AtomicFile>(path));
    files.back()->stream().write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    pointers.push_back(files.back().get());
    written.push_back(path);
  }
  CommitAll(pointers);  // every file or none
  if (left_out != nullptr) *left_out = std::move(rendered.left_out);
  return written;
}

}  // namespace plots
}  // namespace adsbtrack
