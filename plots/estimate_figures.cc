#include "plots/estimate_figures.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <string_view>
#include <unordered_map>
#include <unordered_set>

#include "core/util/errors.h"
#include "core/io/atomic_file.h"
#include "core/io/csv_table.h"
#include "core/io/file_names.h"
#include "plots/figures.h"
#include "plots/results_figures.h"

namespace adsbtrack {
namespace plots {
namespace {

constexpr double kGridAgreement_m = 1.0;  // raw grid vs estimate grid, see the header

const char* const kNumericColumns[] = {
    "t_s",       "x_m",       "y_m",       "z_m",          "lon_deg",      "lat_deg",
    "alt_m",     "mu_cv",     "mu_cj",     "sigma_z_m",    "nis",          "innov_x_m",
    "innov_y_m", "innov_z_m", "innov_vx_mps", "innov_vy_mps", "innov_vz_mps", "true_x_m",
    "true_y_m",  "true_z_m", "grid_origin_lat_deg", "grid_origin_lon_deg",
    "grid_central_meridian_deg"};
const char* const kRequired[] = {"t_s", "x_m", "y_m", "z_m"};
const char* const kInnovationColumns[] = {"innov_x_m",    "innov_y_m",    "innov_z_m",
                                          "innov_vx_mps", "innov_vy_mps", "innov_vz_mps"};
const char* const kInnovationLabels[] = {"x east [m]",     "y north [m]",    "z up [m]",
                                         "vx east [m/s]", "vy north [m/s]", "vz up [m/s]"};

// One (icao24, segment) of the estimate CSV.
struct EstimateTrackRows {
  std::string icao24;
  long segment = 0;
  std::map<std::string, std::vector<double>> columns;  // the present kNumericColumns
  std::vector<int> lines;                              // the file line of each row
  size_t counted_rows = 0;                             // by the first pass (ChooseTracks)
  const std::vector<double>& Column(const std::string& name) const {
    static const std::vector<double> kEmpty;
    const auto it = columns.find(name);
    return it == columns.end() ? kEmpty : it->second;
  }
  bool Has(const std::string& name) const { return columns.count(name) > 0; }
  size_t rows() const { return lines.size(); }
};

std::string_view FieldOf(const CsvRecord& record, int column) {
  return column >= 0 && static_cast<size_t>(column) < record.fields.size()
             ? TrimSpaces(record.fields[static_cast<size_t>(column)])
             : std::string_view();
}

// Where a row says which track it belongs to.
struct KeyColumns {
  int icao24 = -1;
  int segment = -1;
};

// The row's (icao24, segment) as one string "icao24\nsegment" (a field holds no line end,
// so distinct pairs give distinct strings); the segment into *segment.
void RowKey(const CsvRecord& record, const KeyColumns& columns, const std::string& path,
            std::string* key, long* segment) {
  const std::string_view icao24 = FieldOf(record, columns.icao24);
  if (columns.icao24 >= 0 && icao24.empty()) throw InputError(path, record.line, "icao24", "empty");
  *segment = 0;
  if (columns.segment >= 0) {
    const std::string_view text = FieldOf(record, columns.segment);
    const char* end = text.data() + text.size();
    const std::from_chars_result parsed = std::from_chars(text.data(), end, *segment);
    if (text.empty() || parsed.ec != std::errc() || parsed.ptr != end || *segment < 0) {
      throw InputError(path, record.line, "segment", "not a non-negative integer");
    }
  }
  key->assign(icao24.data(), icao24.size());
  key->push_back('\n');
  *key += std::to_string(*segment);
}

bool Selected(const std::string& icao24, long segment, const std::string& selection) {
  if (selection.empty()) return true;
  const size_t colon = selection.find(':');
  const std::string name = icao24.empty() ? std::string("track") : icao24;
  if (selection.substr(0, colon) != name) return false;
  return colon == std::string::npos || selection.substr(colon + 1) == std::to_string(segment);
}

std::unique_ptr<CsvTable> OpenEstimates(const std::string& path, KeyColumns* keys) {
  std::unique_ptr<CsvTable> csv = CsvTable::Open(path);
  for (const char* name : kRequired) {
    if (csv->Column(name) < 0) throw InputError(path, csv->header_line(), name, "missing column");
  }
  keys->icao24 = csv->Column("icao24");
  keys->segment = csv->Column("segment");
  return csv;
}

// The tracks drawn: the first `max_tracks` of those `selection` chooses, in the order of
// their first row, each with its row count reserved; *left_out the other chosen ones.
// One pass over the rows that reads only icao24 and segment (validated on every row):
// memory is one key per track beyond max_tracks, never a row.
std::vector<EstimateTrackRows> ChooseTracks(const std::string& path, const std::string& selection,
                                            int max_tracks, size_t* left_out) {
  KeyColumns keys;
  std::unique_ptr<CsvTable> csv = OpenEstimates(path, &keys);
  std::vector<EstimateTrackRows> chosen;
  std::unordered_map<std::string, size_t> chosen_index;
  std::unordered_set<std::string> not_drawn;  // chosen by `selection`, beyond max_tracks
  std::vector<size_t> rows;
  bool any_row = false;
  CsvRecord record;
  std::string key;
  long segment = 0;
  while (csv->Next(&record)) {
    any_row = true;
    RowKey(record, keys, path, &key, &segment);
    if (const auto it = chosen_index.find(key); it != chosen_index.end()) {
      ++rows[it->second];
      continue;
    }
    const std::string icao24(FieldOf(record, keys.icao24));
    if (!Selected(icao24, segment, selection)) continue;
    if (chosen.size() < static_cast<size_t>(max_tracks)) {
      if (TrackFilePrefix(icao24, segment).size() > kMaxNameBytes) {
        throw InputError(path, record.line, "icao24",
                         "too long to name a file (" + std::to_string(icao24.size()) + " bytes)");
      }
      chosen_index.emplace(key, chosen.size());
      chosen.emplace_back();
      chosen.back().icao24 = icao24;
      chosen.back().segment = segment;
      rows.push_back(1);
      continue;
    }
    not_drawn.insert(key);
  }
  if (!any_row) throw InputError(path, 0, "", "no data rows");
  for (size_t i = 0; i < chosen.size(); ++i) chosen[i].counted_rows = rows[i];
  *left_out = not_drawn.size();
  return chosen;
}

// Fills the numeric columns of the chosen tracks: a second pass that parses the fields of
// their rows only.
void ReadChosenRows(const std::string& path, std::vector<EstimateTrackRows>* tracks) {
  KeyColumns keys;
  std::unique_ptr<CsvTable> csv = OpenEstimates(path, &keys);
  std::vector<std::pair<std::string, int>> numeric;
  for (const char* name : kNumericColumns) {
    const int column = csv->Column(name);
    if (column >= 0) numeric.emplace_back(name, column);
  }
  std::unordered_map<std::string, size_t> index;
  for (size_t i = 0; i < tracks->size(); ++i) {
    EstimateTrackRows& track = (*tracks)[i];
    index.emplace(track.icao24 + "\n" + std::to_string(track.segment), i);
    track.lines.reserve(track.counted_rows);
    for (const auto& [name, column] : numeric) track.columns[name].reserve(track.counted_rows);
  }
  CsvRecord record;
  std::string key;
  long segment = 0;
  while (csv->Next(&record)) {
    RowKey(record, keys, path, &key, &segment);
    const auto it = index.find(key);
    if (it == index.end()) continue;
    EstimateTrackRows& track = (*tracks)[it->second];
    for (const auto& [name, column] : numeric) {
      track.columns[name].push_back(
          EstimateCsvValue(FieldOf(record, column), path, record.line, name));
    }
    track.lines.push_back(record.line);
  }
  for (const EstimateTrackRows& track : *tracks) {
    if (track.rows() != track.counted_rows) {
      throw InputError(path, 0, "", "changed while it was read (read twice: first the tracks, "
                                    "then the rows of those drawn)");
    }
  }
}

// The raw fixes of one estimate track, in the raw input's grid.
struct RawPoints {
  std::vector<double> t_s, x_m, y_m, z_m;
};

long long MicrosecondKey(double t_s) { return std::llround(t_s * 1e6); }

// The grid the track's rows record (estimate_csv.h's grid_* columns), or none when the file
// has no such columns (written before them) or the track has no grid (Cartesian input).
// Every row of a track lies in one grid: rows that disagree are refused.
std::optional<GaussKrugerGrid> RecordedGrid(const EstimateTrackRows& track,
                                            const std::string& estimates_path) {
  const char* const names[3] = {"grid_origin_lat_deg", "grid_origin_lon_deg",
                                "grid_central_meridian_deg"};
  for (const char* name : names) {
    if (!track.Has(name)) return std::nullopt;
  }
  const std::vector<double>& lat = track.Column(names[0]);
  const std::vector<double>& lon = track.Column(names[1]);
  const std::vector<double>& meridian = track.Column(names[2]);
  for (size_t i = 0; i < track.rows(); ++i) {
    for (int j = 0; j < 3; ++j) {
      const double value = track.Column(names[j])[i], first = track.Column(names[j])[0];
      if (!(value == first) && !(std::isnan(value) && std::isnan(first))) {
        throw InputError(estimates_path, track.lines[i], names[j],
                         "differs from the track's first row (one grid per track)");
      }
    }
  }
  if (!std::isfinite(lat[0]) || !std::isfinite(lon[0]) || !std::isfinite(meridian[0])) {
    return std::nullopt;
  }
  if (!(std::fabs(lat[0]) <= 90.0 && std::fabs(lon[0]) <= 180.0 &&
        std::fabs(meridian[0]) <= 180.0)) {
    throw InputError(estimates_path, track.lines[0], names[0], "not a grid origin and meridian");
  }
  return GaussKrugerGrid(meridian[0], GeodeticPoint{lat[0], lon[0], 0.0});
}

RawPoints MatchRaw(const LoadedTracks& raw, const EstimateTrackRows& track,
                   const std::string& estimates_path) {
  RawPoints points;
  // With the recorded grid every raw fix is mapped into it through WGS84, whatever grid
  // --input was read in (a subset of the input has another first fix, hence another grid).
  const std::optional<GaussKrugerGrid> recorded = RecordedGrid(track, estimates_path);
  const std::vector<double>& t = track.Column("t_s");
  const double t_first = t.front(), t_last = t.back();
  std::map<long long, size_t> row_at;
  for (size_t i = 0; i < t.size(); ++i) row_at.emplace(MicrosecondKey(t[i]), i);
  bool checked = false;
  for (size_t r = 0; r < raw.tracks.size(); ++r) {
    const CartesianTrack& source = raw.tracks[r];
    if (!track.icao24.empty() && source.icao24 != track.icao24) continue;
    for (const CartesianSample& s : source.samples) {
      if (!(s.t_s >= t_first && s.t_s <= t_last)) continue;
      Eigen::Vector3d p_m = s.obs.head<3>();
      if (recorded && raw.grids[r]) p_m = recorded->ToGrid(raw.grids[r]->ToGeodetic(p_m));
      points.t_s.push_back(s.t_s);
      points.x_m.push_back(p_m(0));
      points.y_m.push_back(p_m(1));
      points.z_m.push_back(p_m(2));
      if (recorded) continue;  // in the estimates' grid by construction
      const auto row = row_at.find(MicrosecondKey(s.t_s));
      if (checked || row == row_at.end() || !raw.grids[r] || !track.Has("lon_deg")) continue;
      const size_t i = row->second;
      const double lon = track.Column("lon_deg")[i], lat = track.Column("lat_deg")[i];
      if (!std::isfinite(lon) || !std::isfinite(lat)) continue;
      checked = true;
      const Eigen::Vector3d p = raw.grids[r]->ToGrid({lat, lon, 0.0});
      const double dx = p(0) - track.Column("x_m")[i], dy = p(1) - track.Column("y_m")[i];
      if (!(std::hypot(dx, dy) <= kGridAgreement_m)) {
        throw InputError(estimates_path, track.lines[i], "x_m",
                         "not in the grid of --input (" + std::to_string(std::hypot(dx, dy)) +
                             " m off): give plot the --origin and --central_meridian_deg "
                             "that filter had");
      }
    }
  }
  return points;
}

std::vector<double> Relative(const std::vector<double>& t_s, double t0) {
  std::vector<double> out(t_s.size());
  for (size_t i = 0; i < t_s.size(); ++i) out[i] = t_s[i] - t0;
  return out;
}

std::string Describe(const EstimateTrackRows& track) {
  const std::string segment = "segment " + std::to_string(track.segment);
  return track.icao24.empty() ? segment : track.icao24 + " " + segment;
}

std::string TimeLabel(double t0) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "time since t_s = %.3f [s]", t0);
  return buffer;
}

Style EstimateStyle() { return MethodStyle("estimate", 0); }

Style RawStyle() {
  Style style = MethodStyle("raw", 0);
  style.line = LineStyle::kNone;
  style.marker = Marker::kCircle;
  style.marker_px *= 0.8;
  return style;
}

Figure TopFigure(const EstimateTrackRows& track, const RawPoints* raw, const std::string& name) {
  std::vector<Series> series;
  if (track.Has("true_x_m")) {
    series.push_back({"truth", SeriesKind::kTruth, track.Column("t_s"), track.Column("true_x_m"),
                      track.Column("true_y_m"), track.Column("true_z_m")});
  }
  // The estimate before raw: without truth, the zoom follows the first series.
  series.push_back({"estimate", SeriesKind::kEstimate, track.Column("t_s"), track.Column("x_m"),
                    track.Column("y_m"), track.Column("z_m")});
  if (raw != nullptr) {
    series.push_back({"raw", SeriesKind::kObservation, raw->t_s, raw->x_m, raw->y_m, raw->z_m});
  }
  return TrajectoryTopFigure(series, name + ": top view");
}

Figure AltitudeFigure(const EstimateTrackRows& track, const RawPoints* raw, double t0,
                      const std::string& name) {
  Figure figure;
  figure.SetTitle(name + ": altitude");
  Axes& axes = figure.axes();
  axes.SetXLabel(TimeLabel(t0));
  axes.SetYLabel("z (altitude) [m]");
  const std::vector<double> t = Relative(track.Column("t_s"), t0);
  if (raw != nullptr) axes.Plot(Relative(raw->t_s, t0), raw->z_m, MethodDisplayName("raw"), RawStyle());
  if (track.Has("true_z_m")) {
    axes.Plot(t, track.Column("true_z_m"), "truth", TruthUnderlayStyle());
  }
  const std::vector<double>& z = track.Column("z_m");
  if (track.Has("sigma_z_m")) {
    const std::vector<double>& sigma = track.Column("sigma_z_m");
    std::vector<double> lo(z.size()), hi(z.size());
    for (size_t i = 0; i < z.size(); ++i) {
      lo[i] = z[i] - 2.0 * sigma[i];
      hi[i] = z[i] + 2.0 * sigma[i];
    }
    Style band = EstimateStyle();
    band.width_px = 1.5;
    band.line = LineStyle::kDotted;
    axes.Plot(t, lo, "estimate +-2 sigma_z", band);
    axes.Plot(t, hi, "", band);
  }
  axes.Plot(t, z, "estimate", EstimateStyle());
  axes.SetLegend(LegendLocation::kOutsideRight);
  return figure;
}

Figure NisFigure(const EstimateTrackRows& track, double t0, const std::string& name) {
  Figure figure;
  const std::vector<double> t = Relative(track.Column("t_s"), t0);
  const std::vector<double>& nis = track.Column("nis");
  size_t finite = 0, inside = 0;
  for (double v : nis) {
    if (!std::isfinite(v)) continue;
    ++finite;
    if (v >= kChiSquare6Lower95 && v <= kChiSquare6Upper95) ++inside;
  }
  char title[256];
  if (finite > 0) {
    std::snprintf(title, sizeof(title),
                  ": NIS, %.1f %% of %zu steps in the chi-square(6) 95 %% band",
                  100.0 * static_cast<double>(inside) / static_cast<double>(finite), finite);
  } else {
    std::snprintf(title, sizeof(title), ": NIS (none in the file)");
  }
  figure.SetTitle(name + title);
  Axes& axes = figure.axes();
  axes.SetLogY(true);
  axes.SetXLabel(TimeLabel(t0));
  axes.SetYLabel("NIS (6 degrees of freedom)");
  Style points = EstimateStyle();
  points.line = LineStyle::kNone;
  points.marker = Marker::kCircle;
  points.marker_px = 3.0;
  axes.Plot(t, nis, "NIS", points);
  Style band;
  band.color = kSpineGrey;
  band.width_px = 2.0;
  band.line = LineStyle::kDashed;
  const double t_lo = t.empty() ? 0.0 : t.front(), t_hi = t.empty() ? 1.0 : t.back();
  axes.Plot({t_lo, t_hi}, {kChiSquare6Lower95, kChiSquare6Lower95},
            "chi-square(6) 95 % band [1.24, 14.45]", band);
  axes.Plot({t_lo, t_hi}, {kChiSquare6Upper95, kChiSquare6Upper95}, "", band);
  axes.SetLegend(LegendLocation::kOutsideRight);
  return figure;
}

Figure ModeFigure(const EstimateTrackRows& track, double t0, const std::string& name) {
  Figure figure;
  figure.SetTitle(name + ": mode probabilities");
  Axes& axes = figure.axes();
  axes.SetXLabel(TimeLabel(t0));
  axes.SetYLabel("mode probability");
  axes.SetYLimits(-0.02, 1.02);
  const std::vector<double> t = Relative(track.Column("t_s"), t0);
  Style cv;
  cv.color = okabe_ito::kBlue;
  cv.width_px = 2.5;
  Style cj;
  cj.color = okabe_ito::kVermillion;
  cj.width_px = 2.5;
  axes.Plot(t, track.Column("mu_cv"), "mu_cv (constant velocity)", cv);
  axes.Plot(t, track.Column("mu_cj"), "mu_cj (constant jerk)", cj);
  axes.SetLegend(LegendLocation::kOutsideRight);
  return figure;
}

// The p-quantile (0..1) of the sorted finite values, by nearest rank.
double SortedQuantile(const std::vector<double>& sorted, double p) {
  const size_t k = std::min(sorted.size() - 1,
                            static_cast<size_t>(p * static_cast<double>(sorted.size())));
  return sorted[k];
}

// Fixes the y limits to the central 99 % of `values` (padded by 10 % of that span) when the
// extremes lie more than two spans beyond it, so that a gated outlier's kilometres do not
// flatten the metres of every other step; returns the number of values off the axis.
size_t RobustYLimits(Axes* axes, const std::vector<double>& values) {
  std::vector<double> sorted;
  for (double v : values) {
    if (std::isfinite(v)) sorted.push_back(v);
  }
  if (sorted.size() < 20) return 0;
  std::sort(sorted.begin(), sorted.end());
  const double lo = SortedQuantile(sorted, 0.005), hi = SortedQuantile(sorted, 0.995);
  const double span = hi - lo;
  if (!(span > 0.0) || (sorted.front() >= lo - 2.0 * span && sorted.back() <= hi + 2.0 * span)) {
    return 0;
  }
  const double y_lo = lo - 0.1 * span, y_hi = hi + 0.1 * span;
  axes->SetYLimits(y_lo, y_hi);
  return static_cast<size_t>(std::count_if(sorted.begin(), sorted.end(), [&](double v) {
    return v < y_lo || v > y_hi;
  }));
}

Figure InnovationFigure(const EstimateTrackRows& track, double t0, const std::string& name) {
  Figure figure(1800, 1100, 3, 2);
  figure.SetTitle(name + ": innovations o - z before each update (grid frame)");
  const std::vector<double> t = Relative(track.Column("t_s"), t0);
  Style style = EstimateStyle();
  style.width_px = 1.5;
  for (int i = 0; i < 6; ++i) {
    Axes& axes = figure.axes(i % 3, i / 3);
    axes.SetYLabel(kInnovationLabels[i]);
    axes.SetLegend(LegendLocation::kNone);
    if (i % 3 == 2) {
      axes.SetXLabel(TimeLabel(t0));
    } else {
      axes.SetXTickLabelsVisible(false);
    }
    const std::vector<double>& innovation = track.Column(kInnovationColumns[i]);
    axes.Plot(t, innovation, "", style);
    const size_t off_axis = RobustYLimits(&axes, innovation);
    if (off_axis > 0) axes.SetTitle(std::to_string(off_axis) + " beyond the axis");
  }
  return figure;
}

}  // namespace

std::string TrackFilePrefix(const std::string& icao24, long segment) {
  return (icao24.empty() ? std::string("track") : EscapeNameBytes(icao24)) + "-" +
         std::to_string(segment);
}

std::vector<std::pair<std::string, std::string>> RenderEstimateFigures(
    const EstimateFigureRequest& request, size_t* skipped) {
  size_t left_out = 0;
  std::vector<EstimateTrackRows> tracks =
      ChooseTracks(request.estimates_path, request.track, request.max_tracks, &left_out);
  if (tracks.empty()) {
    throw InputError(request.estimates_path, 0, "icao24",
                     "no track matches --track=" + request.track);
  }
  if (skipped != nullptr) *skipped = left_out;
  ReadChosenRows(request.estimates_path, &tracks);
  std::vector<const EstimateTrackRows*> chosen;
  for (const EstimateTrackRows& track : tracks) chosen.push_back(&track);
  std::optional<LoadedTracks> raw;
  if (!request.input_path.empty()) {
    raw = LoadTracks(request.input_path, request.input_format, request.load);
  }
  std::vector<std::pair<std::string, std::string>> pngs;
  for (const EstimateTrackRows* track : chosen) {
    std::optional<RawPoints> points;
    if (raw) points = MatchRaw(*raw, *track, request.estimates_path);
    const RawPoints* raw_points = points ? &*points : nullptr;
    const double t0 = track->Column("t_s").front();
    const std::string name = Describe(*track);
    const std::string prefix = TrackFilePrefix(track->icao24, track->segment);
    pngs.emplace_back(prefix + "_top.png", TopFigure(*track, raw_points, name).EncodePng());
    pngs.emplace_back(prefix + "_altitude.png",
                      AltitudeFigure(*track, raw_points, t0, name).EncodePng());
    pngs.emplace_back(prefix + "_nis.png", NisFigure(*track, t0, name).EncodePng());
    pngs.emplace_back(prefix + "_mode_probabilities.png",
                      ModeFigure(*track, t0, name).EncodePng());
    pngs.emplace_back(prefix + "_innovations.png", InnovationFigure(*track, t0, name).EncodePng());
  }
  return pngs;
}

std::vector<std::string> WriteEstimateFigures(const EstimateFigureRequest& request,
                                              size_t* skipped) {
  const std::vector<std::pair<std::string, std::string>> pngs =
      RenderEstimateFigures(request, skipped);
  std::filesystem::create_directories(request.out_dir);
  std::vector<std::unique_ptr<AtomicFile>> files;
  std::vector<AtomicFile*> pointers;
  std::vector<std::string> written;
  for (const auto& [name, bytes] : pngs) {
    const std::string path = (std::filesystem::path(request.out_dir) / name).string();
    files.push_back(std::make_unique<AtomicFile>(path));
    files.back()->stream().write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    pointers.push_back(files.back().get());
    written.push_back(path);
  }
  CommitAll(pointers);  // every figure or none
  return written;
}

}  // namespace plots
}  // namespace adsbtrack
