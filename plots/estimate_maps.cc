#include "plots/estimate_maps.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "plots/figures.h"

namespace adsbtrack {
namespace plots {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Map points of the aircraft's rows, in row order (segments consecutive).
struct MapLine {
  std::vector<double> x, y;
};

MapLine EstimatePoints(const AircraftRows& aircraft, const MapFrame& frame) {
  const std::vector<double>& lon = aircraft.Column("lon_deg");
  const std::vector<double>& lat = aircraft.Column("lat_deg");
  const std::vector<double>& x_m = aircraft.Column("x_m");
  const std::vector<double>& y_m = aircraft.Column("y_m");
  MapLine line;
  for (size_t i = 0; i < aircraft.rows(); ++i) {
    const cv::Point2d p = frame.Point(i < lon.size() ? lon[i] : kNaN,
                                      i < lat.size() ? lat[i] : kNaN, x_m[i], y_m[i]);
    line.x.push_back(p.x);
    line.y.push_back(p.y);
  }
  return line;
}

// `points` with a NaN between segments, so that the line breaks there.
MapLine Broken(const AircraftRows& aircraft, const MapLine& points) {
  MapLine line;
  for (const auto& [begin, end] : aircraft.SegmentRanges()) {
    if (!line.x.empty()) {
      line.x.push_back(kNaN);
      line.y.push_back(kNaN);
    }
    line.x.insert(line.x.end(), points.x.begin() + static_cast<std::ptrdiff_t>(begin),
                  points.x.begin() + static_cast<std::ptrdiff_t>(end));
    line.y.insert(line.y.end(), points.y.begin() + static_cast<std::ptrdiff_t>(begin),
                  points.y.begin() + static_cast<std::ptrdiff_t>(end));
  }
  return line;
}

// The truth on the map: the estimate's point plus the truth's offset from it.
MapLine TruthPoints(const AircraftRows& aircraft, const MapLine& estimate, const MapFrame& frame) {
  const std::vector<double>& x_m = aircraft.Column("x_m");
  const std::vector<double>& y_m = aircraft.Column("y_m");
  const std::vector<double>& true_x = aircraft.Column("true_x_m");
  const std::vector<double>& true_y = aircraft.Column("true_y_m");
  MapLine line;
  for (size_t i = 0; i < aircraft.rows(); ++i) {
    line.x.push_back(estimate.x[i] + (true_x[i] - x_m[i]) / frame.metres_per_x());
    line.y.push_back(estimate.y[i] + (true_y[i] - y_m[i]) / frame.metres_per_y());
  }
  return line;
}

// Index of the sharpest turn: the largest heading change over +-8 points, in metres.
size_t SharpestTurn(const MapLine& line, const MapFrame& frame) {
  const size_t n = line.x.size(), k = 8;
  size_t best = n / 2;
  double best_turn = -1.0;
  const double mx = frame.metres_per_x(), my = frame.metres_per_y();
  for (size_t i = k; i + k < n; ++i) {
    const double ax = (line.x[i] - line.x[i - k]) * mx, ay = (line.y[i] - line.y[i - k]) * my;
    const double bx = (line.x[i + k] - line.x[i]) * mx, by = (line.y[i + k] - line.y[i]) * my;
    const double turn = std::fabs(std::atan2(ax * by - ay * bx, ax * bx + ay * by));
    if (std::isfinite(turn) && turn > best_turn) {
      best_turn = turn;
      best = i;
    }
  }
  return best;
}

// Largest extent of the finite points, in metres.
double SpanMetres(const MapLine& line, const MapFrame& frame) {
  double x_lo = std::numeric_limits<double>::infinity(), x_hi = -x_lo, y_lo = x_lo, y_hi = -x_lo;
  for (size_t i = 0; i < line.x.size(); ++i) {
    if (!std::isfinite(line.x[i]) || !std::isfinite(line.y[i])) continue;
    x_lo = std::min(x_lo, line.x[i]);
    x_hi = std::max(x_hi, line.x[i]);
    y_lo = std::min(y_lo, line.y[i]);
    y_hi = std::max(y_hi, line.y[i]);
  }
  if (!(x_hi >= x_lo)) return 0.0;
  return std::max((x_hi - x_lo) * frame.metres_per_x(), (y_hi - y_lo) * frame.metres_per_y());
}

Style EstimateLineStyle() {
  Style style = MethodStyle("estimate", 0);
  style.width_px = 2.1;
  return style;
}

void DrawAircraft(Axes* axes, const AircraftRows& aircraft, const MapLine& estimate,
                  const MapLine* raw, const MapLine* truth, bool labelled, double marker_scale) {
  if (raw != nullptr) {
    Style dots = MethodStyle("raw", 0);
    dots.line = LineStyle::kNone;
    dots.marker = Marker::kCircle;
    dots.marker_px *= marker_scale;
    axes->Plot(raw->x, raw->y, labelled ? MethodDisplayName("raw") : "", dots);
  }
  if (truth != nullptr) axes->Plot(truth->x, truth->y, labelled ? "truth" : "", TruthUnderlayStyle());
  const std::vector<std::pair<size_t, size_t>> ranges = aircraft.SegmentRanges();
  Style bridge;
  bridge.color = kMidGrey;
  bridge.width_px = 1.5;
  bridge.line = LineStyle::kDotted;
  std::vector<double> start_x, start_y;
  for (size_t s = 0; s < ranges.size(); ++s) {
    start_x.push_back(estimate.x[ranges[s].first]);
    start_y.push_back(estimate.y[ranges[s].first]);
    if (s == 0) continue;
    const size_t a = ranges[s - 1].second - 1, b = ranges[s].first;
    axes->Plot({estimate.x[a], estimate.x[b]}, {estimate.y[a], estimate.y[b]},
               labelled && s == 1 ? "gap between segments" : "", bridge);
  }
  const MapLine line = Broken(aircraft, estimate);
  axes->Plot(line.x, line.y, labelled ? "estimate" : "", EstimateLineStyle());
  Style starts = EstimateLineStyle();
  starts.line = LineStyle::kNone;
  starts.marker = Marker::kSquare;
  starts.marker_px = 5.0 * marker_scale;
  axes->Plot(start_x, start_y,
             labelled ? "segment start (" + std::to_string(ranges.size()) + ")" : "", starts);
}

}  // namespace

void AddToBounds(const AircraftRows& aircraft, const RawFixes* raw, MapBounds* bounds) {
  const std::vector<double>& lon = aircraft.Column("lon_deg");
  const std::vector<double>& lat = aircraft.Column("lat_deg");
  for (size_t i = 0; i < lon.size() && i < lat.size(); ++i) bounds->AddGeodetic(lon[i], lat[i]);
  const std::vector<double>& x_m = aircraft.Column("x_m");
  const std::vector<double>& y_m = aircraft.Column("y_m");
  for (size_t i = 0; i < x_m.size(); ++i) bounds->AddGrid(x_m[i], y_m[i]);
  if (raw == nullptr) return;
  for (size_t i = 0; i < raw->t_s.size(); ++i) {
    bounds->AddGeodetic(raw->lon_deg[i], raw->lat_deg[i]);
    bounds->AddGrid(raw->x_m[i], raw->y_m[i]);
  }
}

Figure AircraftMapFigure(const AircraftRows& aircraft, const RawFixes* raw,
                         const MapFrame& frame, const std::string& title) {
  Figure figure(1800, 1100, 1, 2);
  figure.SetTitle(title);
  Axes& full = figure.axes(0, 0);
  Axes& zoom = figure.axes(0, 1);
  frame.Apply(&full);
  frame.Apply(&zoom);
  full.SetTitle("whole flight");
  zoom.SetLegend(LegendLocation::kNone);
  const MapLine estimate = EstimatePoints(aircraft, frame);
  MapLine raw_points;
  if (raw != nullptr) {
    for (size_t i = 0; i < raw->t_s.size(); ++i) {
      const cv::Point2d p = frame.Point(raw->lon_deg[i], raw->lat_deg[i], raw->x_m[i], raw->y_m[i]);
      raw_points.x.push_back(p.x);
      raw_points.y.push_back(p.y);
    }
  }
  MapLine truth;
  const bool has_truth = aircraft.Has("true_x_m") && aircraft.Has("true_y_m");
  if (has_truth) truth = TruthPoints(aircraft, estimate, frame);
  const MapLine* raw_line = raw != nullptr ? &raw_points : nullptr;
  const MapLine* truth_line = has_truth ? &truth : nullptr;
  DrawAircraft(&full, aircraft, estimate, raw_line, truth_line, true, 0.8);
  DrawAircraft(&zoom, aircraft, estimate, raw_line, truth_line, false, 1.4);

  // Broken between segments: a jump across a gap is no turn.
  const MapLine reference = Broken(aircraft, has_truth ? truth : estimate);
  const size_t turn = SharpestTurn(reference, frame);
  if (turn < reference.x.size() && std::isfinite(reference.x[turn]) &&
      std::isfinite(reference.y[turn])) {
    const cv::Size2d half_m = ZoomHalfSizeM(figure, SpanMetres(reference, frame));
    const double zx = reference.x[turn], zy = reference.y[turn];
    ShowZoomBox(zx - half_m.width / frame.metres_per_x(), zx + half_m.width / frame.metres_per_x(),
                zy - half_m.height / frame.metres_per_y(),
                zy + half_m.height / frame.metres_per_y(), &full, &zoom);
  } else {
    zoom.SetTitle("zoom");
  }
  return figure;
}

Figure OverviewMapFigure(const std::vector<const AircraftRows*>& aircraft,
                         const std::vector<std::string>& labels, const MapFrame& frame,
                         const std::string& title) {
  Figure figure(1800, 1400, 1, 1);
  figure.SetTitle(title);
  Axes& axes = figure.axes();
  frame.Apply(&axes);
  axes.SetLegend(LegendLocation::kNone);
  axes.SetMargins(0.08, 0.05);
  for (size_t a = 0; a < aircraft.size(); ++a) {
    const MapLine line = Broken(*aircraft[a], EstimatePoints(*aircraft[a], frame));
    Style style;
    style.color = PaletteColor(a + 1);  // black (the palette's first) for none
    style.width_px = 2.5;
    axes.Plot(line.x, line.y, "", style);
    for (size_t i = line.x.size(); i-- > 0;) {
      if (!std::isfinite(line.x[i]) || !std::isfinite(line.y[i])) continue;
      Style end = style;
      end.line = LineStyle::kNone;
      end.marker = Marker::kCircle;
      end.marker_px = 5.0;
      axes.Plot({line.x[i]}, {line.y[i]}, "", end);
      axes.AddText(line.x[i], line.y[i], a < labels.size() ? labels[a] : "", style.color);
      break;
    }
  }
  return figure;
}

}  // namespace plots
}  // namespace adsbtrack
