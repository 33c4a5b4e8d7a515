// Oblique 3D view of trajectories (figures.h). The data box is mapped to a normalised
// box B = [-wx, wx] x [-wy, wy] x [-h, h] with wx, wy proportional to the horizontal
// extents (largest = 1, so x and y keep their true ratio) and h = 0.45 (vertical
// exaggeration, stated on the z label). A pinhole camera at azimuth -60 deg, elevation
// 28 deg (matplotlib's default view direction), distance 7 from the centre, looks at the
// centre; cv::projectPoints projects B and the data; the projection of B is fitted into the
// cell with one scale for both image axes.
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>
#include <utility>

#include "plots/figures.h"

namespace adsbtrack {
namespace plots {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct Box {
  double lo[3] = {0, 0, 0};
  double hi[3] = {1, 1, 1};
  double half[3] = {1, 1, 0.45};  // normalised half-lengths
};

class Projector {
 public:
  Projector(const Box& box, double azimuth_deg, double elevation_deg, double distance)
      : box_(box) {
    const double az = azimuth_deg * kPi / 180.0;
    const double el = elevation_deg * kPi / 180.0;
    eye_ = cv::Vec3d(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el)) *
           distance;
    const cv::Vec3d forward = cv::normalize(-eye_);
    const cv::Vec3d up(0, 0, 1);
    const cv::Vec3d right = cv::normalize(forward.cross(up));
    const cv::Vec3d down = forward.cross(right);
    cv::Matx33d rotation(right[0], right[1], right[2], down[0], down[1], down[2], forward[0],
                         forward[1], forward[2]);
    cv::Rodrigues(rotation, rvec_);
    const cv::Vec3d t = -(rotation * eye_);
    tvec_ = cv::Mat(t).clone();
  }

  // Normalised coordinates of a data point (metres).
  cv::Point3d Normalise(double x, double y, double z) const {
    const double v[3] = {x, y, z};
    double n[3];
    for (int k = 0; k < 3; ++k) {
      const double span = box_.hi[k] - box_.lo[k];
      n[k] = ((v[k] - box_.lo[k]) / span * 2.0 - 1.0) * box_.half[k];
    }
    return {n[0], n[1], n[2]};
  }

  // Normalised image coordinates (before fitting to the cell).
  std::vector<cv::Point2d> Project(const std::vector<cv::Point3d>& points) const {
    std::vector<cv::Point2d> out;
    if (points.empty()) return out;
    cv::projectPoints(points, rvec_, tvec_, cv::Matx33d::eye(), cv::noArray(), out);
    return out;
  }

  const cv::Vec3d& eye() const { return eye_; }

 private:
  Box box_;
  cv::Vec3d eye_;
  cv::Mat rvec_, tvec_;
};

// Maps normalised image coordinates to the cell: p = offset + scale * q.
struct Fit {
  double scale = 1.0;
  cv::Point2d offset;
  cv::Point2d operator()(const cv::Point2d& q) const {
    if (!std::isfinite(q.x) || !std::isfinite(q.y)) {
      return {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
    }
    return offset + scale * q;
  }
};

Style GroundTrackStyle() {
  Style style;
  style.color = Rgb(0xBDBDBD);
  style.width_px = 2.0;
  return style;
}

Style TrackStyle(const Series& series, size_t index, double scale) {
  Style style = MethodStyle(series.method, index);
  if (series.kind == SeriesKind::kObservation) {
    style.line = LineStyle::kNone;
    style.marker = Marker::kCircle;
    style.marker_px = 2.5 * scale;
  }
  return style;
}

// The data's bounding box in metres (SafeRange per axis: a flat axis gets a span), with
// ticks; the box then snaps outwards to the tick steps so the grid reaches its edges. The
// horizontal axes are in km when the larger horizontal span exceeds 3 km.
struct AxesBox {
  Box box;
  Ticks ticks[3];           // x and y in `unit`, z in metres
  double unit_factor = 1.0;  // metres to `unit` (1e-3 for km)
  std::string unit;
};

AxesBox BoxAroundTracks(const std::vector<Series>& tracks) {
  AxesBox axes;
  Box& box = axes.box;
  double lo[3] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                  std::numeric_limits<double>::infinity()};
  double hi[3] = {-lo[0], -lo[1], -lo[2]};
  for (const Series& series : tracks) {
    const size_t n = std::min({series.x_m.size(), series.y_m.size(), series.z_m.size()});
    for (size_t i = 0; i < n; ++i) {
      const double v[3] = {series.x_m[i], series.y_m[i], series.z_m[i]};
      if (!std::isfinite(v[0]) || !std::isfinite(v[1]) || !std::isfinite(v[2])) continue;
      for (int k = 0; k < 3; ++k) {
        lo[k] = std::min(lo[k], v[k]);
        hi[k] = std::max(hi[k], v[k]);
      }
    }
  }
  for (int k = 0; k < 3; ++k) std::tie(box.lo[k], box.hi[k]) = SafeRange(lo[k], hi[k]);
  const double horizontal = std::max(box.hi[0] - box.lo[0], box.hi[1] - box.lo[1]);
  const bool km = horizontal > 3000.0;
  axes.unit_factor = km ? 1e-3 : 1.0;
  axes.unit = km ? "km" : "m";
  // Nice ticks first, then the box snaps to them so the grid reaches the box edges.
  for (int k = 0; k < 3; ++k) {
    const double f = k < 2 ? axes.unit_factor : 1.0;
    axes.ticks[k] = LinearTicks(box.lo[k] * f, box.hi[k] * f, k < 2 ? 5 : 4);
    const double step = axes.ticks[k].step / f;
    box.lo[k] = std::floor(box.lo[k] / step) * step;
    box.hi[k] = std::ceil(box.hi[k] / step) * step;
    axes.ticks[k] = LinearTicks(box.lo[k] * f, box.hi[k] * f, k < 2 ? 5 : 4);
  }
  // Normalised half-lengths: the larger horizontal one is 1, so x and y keep their ratio.
  const double span_x = box.hi[0] - box.lo[0];
  const double span_y = box.hi[1] - box.lo[1];
  box.half[0] = span_x / std::max(span_x, span_y);
  box.half[1] = span_y / std::max(span_x, span_y);
  box.half[2] = 0.45;
  return axes;
}

// The legend, right of the box so it never hides data or panes: the ground track's entry
// (with the truth), then the tracks in drawing order (observations, truth, estimates).
std::vector<LegendEntry> TrajectoryLegend(const std::vector<Series>& tracks, double scale) {
  std::vector<LegendEntry> legend;
  for (const Series& series : tracks) {
    if (series.kind == SeriesKind::kTruth) {
      legend.push_back({"truth, ground track and drop lines", GroundTrackStyle(), false});
    }
  }
  for (SeriesKind kind : {SeriesKind::kObservation, SeriesKind::kTruth, SeriesKind::kEstimate}) {
    for (size_t i = 0; i < tracks.size(); ++i) {
      if (tracks[i].kind == kind) legend.push_back({MethodDisplayName(tracks[i].method), TrackStyle(tracks[i], i, scale), false});
    }
  }
  return legend;
}

// Margins (pixels) around the projected box: room for the labels and, right, the legend.
struct Margins {
  double left, right, top, bottom;
};

Margins CellMargins(const cv::Size& legend_size, double scale) {
  return {230.0 * scale, legend_size.width + 60.0 * scale, 30.0 * scale, 110.0 * scale};
}

// The projected box's bounding rectangle fitted (one scale for both image axes, centred)
// into the cell less the margins.
Fit FitBoxToCell(const Projector& projector, const Box& box, const cv::Rect& cell,
                 const Margins& margins) {
  std::vector<cv::Point3d> corners;
  for (int i = 0; i < 8; ++i) {
    corners.push_back(projector.Normalise((i & 1) ? box.hi[0] : box.lo[0],
                                          (i & 2) ? box.hi[1] : box.lo[1],
                                          (i & 4) ? box.hi[2] : box.lo[2]));
  }
  const std::vector<cv::Point2d> projected_corners = projector.Project(corners);
  double qx0 = 1e300, qx1 = -1e300, qy0 = 1e300, qy1 = -1e300;
  for (const cv::Point2d& q : projected_corners) {
    qx0 = std::min(qx0, q.x);
    qx1 = std::max(qx1, q.x);
    qy0 = std::min(qy0, q.y);
    qy1 = std::max(qy1, q.y);
  }
  const double avail_w = cell.width - margins.left - margins.right;
  const double avail_h = cell.height - margins.top - margins.bottom;
  Fit fit;
  fit.scale = std::min(avail_w / (qx1 - qx0), avail_h / (qy1 - qy0));
  fit.offset = cv::Point2d(cell.x + margins.left + 0.5 * (avail_w - fit.scale * (qx1 - qx0)) -
                               fit.scale * qx0,
                           cell.y + margins.top + 0.5 * (avail_h - fit.scale * (qy1 - qy0)) -
                               fit.scale * qy0);
  return fit;
}

// Data (metres) to cell pixels, and the box's faces as seen from the eye: the back walls are
// the ones farther from the eye, the floor is z = lo.
class View {
 public:
  View(const Box& box, const Projector& projector, const Fit& fit)
      : box_(box), projector_(projector), fit_(fit) {
    const cv::Vec3d eye = projector.eye();
    back_x = eye[0] > 0.0 ? box.lo[0] : box.hi[0];
    front_x = eye[0] > 0.0 ? box.hi[0] : box.lo[0];
    back_y = eye[1] > 0.0 ? box.lo[1] : box.hi[1];
    front_y = eye[1] > 0.0 ? box.hi[1] : box.lo[1];
    floor_z = box.lo[2];
    top_z = box.hi[2];
  }

  cv::Point2d ToPixel(double x, double y, double z) const {
    return fit_(projector_.Project({projector_.Normalise(x, y, z)})[0]);
  }

  // A non-finite sample maps to (NaN, 0), which the polyline and marker drawing skip.
  std::vector<cv::Point2d> ToPixels(const std::vector<double>& x, const std::vector<double>& y,
                                    const std::vector<double>& z) const {
    const size_t n = std::min({x.size(), y.size(), z.size()});
    std::vector<cv::Point3d> points(n);
    std::vector<size_t> bad;
    for (size_t i = 0; i < n; ++i) {
      if (!std::isfinite(x[i]) || !std::isfinite(y[i]) || !std::isfinite(z[i])) {
        bad.push_back(i);
        points[i] = cv::Point3d(0, 0, 0);
      } else {
        points[i] = projector_.Normalise(x[i], y[i], z[i]);
      }
    }
    std::vector<cv::Point2d> out = projector_.Project(points);
    for (cv::Point2d& p : out) p = fit_(p);
    for (size_t i : bad) out[i] = {std::numeric_limits<double>::quiet_NaN(), 0.0};
    return out;
  }

  const Box& box() const { return box_; }

  double back_x, front_x, back_y, front_y, floor_z, top_z;

 private:
  Box box_;
  const Projector& projector_;
  Fit fit_;
};

// The floor and the two back walls, filled, with the major tick grid on each.
void DrawPaneFillsAndGrid(cv::Mat* image, const View& view, const AxesBox& axes, double scale) {
  const Box& box = view.box();
  const cv::Scalar pane_fill = Rgb(0xF4F4F4);
  const cv::Scalar pane_grid = Rgb(0xDADADA);
  auto fill_pane = [&](const std::vector<cv::Point2d>& quad) {
    // 4 fractional bits: corners at 1/16 pixel.
    std::vector<cv::Point> fixed;
    for (const cv::Point2d& p : quad) {
      fixed.emplace_back(static_cast<int>(std::lround(p.x * 16)),
                         static_cast<int>(std::lround(p.y * 16)));
    }
    cv::fillConvexPoly(*image, fixed, pane_fill, cv::LINE_AA, 4);
  };
  const double back_x = view.back_x, back_y = view.back_y;
  const double floor_z = view.floor_z, top_z = view.top_z;
  auto at = [&](double x, double y, double z) { return view.ToPixel(x, y, z); };
  fill_pane({at(box.lo[0], box.lo[1], floor_z), at(box.hi[0], box.lo[1], floor_z),
             at(box.hi[0], box.hi[1], floor_z), at(box.lo[0], box.hi[1], floor_z)});
  fill_pane({at(back_x, box.lo[1], floor_z), at(back_x, box.hi[1], floor_z),
             at(back_x, box.hi[1], top_z), at(back_x, box.lo[1], top_z)});
  fill_pane({at(box.lo[0], back_y, floor_z), at(box.hi[0], back_y, floor_z),
             at(box.hi[0], back_y, top_z), at(box.lo[0], back_y, top_z)});
  const double grid_w = std::max(1.0, 1.5 * scale);
  for (double tick : axes.ticks[0].major) {
    const double x = tick / axes.unit_factor;
    DrawSegment(image, at(x, box.lo[1], floor_z), at(x, box.hi[1], floor_z), pane_grid, grid_w);
    DrawSegment(image, at(x, back_y, floor_z), at(x, back_y, top_z), pane_grid, grid_w);
  }
  for (double tick : axes.ticks[1].major) {
    const double y = tick / axes.unit_factor;
    DrawSegment(image, at(box.lo[0], y, floor_z), at(box.hi[0], y, floor_z), pane_grid, grid_w);
    DrawSegment(image, at(back_x, y, floor_z), at(back_x, y, top_z), pane_grid, grid_w);
  }
  for (double z : axes.ticks[2].major) {
    DrawSegment(image, at(back_x, box.lo[1], z), at(back_x, box.hi[1], z), pane_grid, grid_w);
    DrawSegment(image, at(box.lo[0], back_y, z), at(box.hi[0], back_y, z), pane_grid, grid_w);
  }
}

// The panes' visible edges: the floor's outline and the back walls' vertical and top edges.
void DrawPaneEdges(cv::Mat* image, const View& view, double scale) {
  const cv::Scalar pane_edge = Rgb(0xA8A8A8);
  const double edge_w = std::max(1.0, 1.6 * scale);
  const double back_x = view.back_x, front_x = view.front_x;
  const double back_y = view.back_y, front_y = view.front_y;
  const double floor_z = view.floor_z, top_z = view.top_z;
  const cv::Point2d f00 = view.ToPixel(front_x, front_y, floor_z);
  const cv::Point2d fb = view.ToPixel(back_x, front_y, floor_z);
  const cv::Point2d bf = view.ToPixel(front_x, back_y, floor_z);
  const cv::Point2d bb = view.ToPixel(back_x, back_y, floor_z);
  for (const auto& [a, b] : std::vector<std::pair<cv::Point2d, cv::Point2d>>{
           {f00, fb}, {f00, bf}, {fb, bb}, {bf, bb},
           {bb, view.ToPixel(back_x, back_y, top_z)},
           {fb, view.ToPixel(back_x, front_y, top_z)},
           {bf, view.ToPixel(front_x, back_y, top_z)},
           {view.ToPixel(back_x, front_y, top_z), view.ToPixel(back_x, back_y, top_z)},
           {view.ToPixel(front_x, back_y, top_z), view.ToPixel(back_x, back_y, top_z)}}) {
    DrawSegment(image, a, b, pane_edge, edge_w);
  }
}

// The data: the truth's ground track on the floor, with drop lines about every 20th of its
// length so that the eye can tell height from depth; then observations, truth, estimates
// (the truth under the estimates, as in the top view: TrajectoryDrawOrder).
void DrawTracks(cv::Mat* image, const View& view, const std::vector<Series>& tracks,
                double scale) {
  for (const Series& series : tracks) {
    if (series.kind != SeriesKind::kTruth) continue;
    std::vector<double> floor(series.z_m.size(), view.floor_z);
    const std::vector<cv::Point2d> ground = view.ToPixels(series.x_m, series.y_m, floor);
    const std::vector<cv::Point2d> air = view.ToPixels(series.x_m, series.y_m, series.z_m);
    const size_t every = std::max<size_t>(1, air.size() / 20);
    for (size_t i = 0; i < std::min(air.size(), ground.size()); i += every) {
      DrawSegment(image, ground[i], air[i], Rgb(0xD0D0D0), std::max(1.0, 1.5 * scale));
    }
    DrawPolyline(image, ground, GroundTrackStyle());
  }
  for (SeriesKind kind : {SeriesKind::kObservation, SeriesKind::kTruth, SeriesKind::kEstimate}) {
    for (size_t i = 0; i < tracks.size(); ++i) {
      const Series& series = tracks[i];
      if (series.kind != kind) continue;
      const Style style = TrackStyle(series, i, scale);
      const std::vector<cv::Point2d> pixels = view.ToPixels(series.x_m, series.y_m, series.z_m);
      if (kind == SeriesKind::kObservation) {
        for (const cv::Point2d& p : pixels) DrawMarker(image, p, style);
      } else {
        DrawPolyline(image, pixels, style);
      }
    }
  }
}

// Text at p anchored on the side facing `direction` (away from the box): a direction within
// about 70 deg of an image axis (|component| > 0.35 |direction|) sets that axis' alignment.
void DrawLabelAway(cv::Mat* image, cv::Point2d p, cv::Point2d direction, const std::string& text,
                   const Font& font) {
  const HAlign h = direction.x > 0.35 * cv::norm(direction)
                       ? HAlign::kLeft
                       : (direction.x < -0.35 * cv::norm(direction) ? HAlign::kRight
                                                                    : HAlign::kCenter);
  const VAlign v = direction.y > 0.35 * cv::norm(direction)
                       ? VAlign::kTop
                       : (direction.y < -0.35 * cv::norm(direction) ? VAlign::kBottom
                                                                    : VAlign::kCenter);
  DrawText(image, text, p, font, kTextColor, h, v);
}

int SpineWidth(double scale) { return std::max(1, static_cast<int>(std::lround(1.6 * scale))); }

// The x and y axes on the front floor edges (x along y = front_y, y along x = front_x), ticks
// pointing along the floor away from the box.
void DrawHorizontalAxes(cv::Mat* image, const View& view, const AxesBox& axes,
                        const FontSet& fonts) {
  const double s = fonts.scale;
  const Box& box = view.box();
  const double tick_len = 12.0 * s;
  const int spine = SpineWidth(s);
  for (int k = 0; k < 2; ++k) {
    const cv::Point2d edge_a = k == 0 ? view.ToPixel(box.lo[0], view.front_y, view.floor_z)
                                      : view.ToPixel(view.front_x, box.lo[1], view.floor_z);
    const cv::Point2d edge_b = k == 0 ? view.ToPixel(box.hi[0], view.front_y, view.floor_z)
                                      : view.ToPixel(view.front_x, box.hi[1], view.floor_z);
    DrawSegment(image, edge_a, edge_b, kSpineGrey, spine);
    // Floor direction pointing away from the box for this edge.
    const cv::Point2d inner = k == 0 ? view.ToPixel(box.lo[0], view.back_y, view.floor_z)
                                     : view.ToPixel(view.back_x, box.lo[1], view.floor_z);
    cv::Point2d away = edge_a - inner;
    away *= 1.0 / std::max(1e-9, cv::norm(away));
    for (double tick : axes.ticks[k].major) {
      const double v = tick / axes.unit_factor;
      const cv::Point2d p = k == 0 ? view.ToPixel(v, view.front_y, view.floor_z)
                                   : view.ToPixel(view.front_x, v, view.floor_z);
      DrawSegment(image, p, p + away * tick_len, kSpineGrey, spine);
      DrawLabelAway(image, p + away * (tick_len + 8.0 * s), away,
                    FormatLinearTick(tick, axes.ticks[k].step), fonts.tick);
    }
    const cv::Point2d mid = 0.5 * (edge_a + edge_b);
    const std::string name =
        k == 0 ? "x east [" + axes.unit + "]" : "y north [" + axes.unit + "]";
    DrawLabelAway(image, mid + away * (tick_len + 62.0 * s), away, name, fonts.label);
  }
}

// The z axis on whichever of the three visible vertical edges projects leftmost, ticks and
// labels pointing left; the floor's tick label is left out (it would sit on the x axis' first).
void DrawVerticalAxis(cv::Mat* image, const View& view, const Ticks& z_ticks,
                      const FontSet& fonts) {
  const double s = fonts.scale;
  const double tick_len = 12.0 * s;
  const int spine = SpineWidth(s);
  const double floor_z = view.floor_z;
  struct Edge {
    double x, y;
  };
  const Edge candidates[3] = {
      {view.back_x, view.front_y}, {view.front_x, view.back_y}, {view.front_x, view.front_y}};
  Edge z_edge = candidates[0];
  double leftmost = 1e300;
  for (const Edge& e : candidates) {
    const double px = view.ToPixel(e.x, e.y, floor_z).x;
    if (px < leftmost) {
      leftmost = px;
      z_edge = e;
    }
  }
  const cv::Point2d z_bottom = view.ToPixel(z_edge.x, z_edge.y, floor_z);
  const cv::Point2d z_top = view.ToPixel(z_edge.x, z_edge.y, view.top_z);
  DrawSegment(image, z_bottom, z_top, kSpineGrey, spine);
  const cv::Point2d z_away(-1.0, 0.0);
  double label_left = std::min(z_bottom.x, z_top.x);
  for (double z : z_ticks.major) {
    const cv::Point2d p = view.ToPixel(z_edge.x, z_edge.y, z);
    DrawSegment(image, p, p + z_away * tick_len, kSpineGrey, spine);
    if (std::fabs(z - floor_z) < 1e-9 * std::max(1.0, std::fabs(floor_z))) continue;
    const std::string text = FormatLinearTick(z, z_ticks.step);
    const cv::Rect drawn = DrawText(image, text, p + z_away * (tick_len + 8.0 * s), fonts.tick,
                                    kTextColor, HAlign::kRight, VAlign::kCenter);
    label_left = std::min(label_left, static_cast<double>(drawn.x));
  }
  DrawText(image, "z altitude [m], vertical exaggerated",
           {label_left - 22.0 * s, 0.5 * (z_bottom.y + z_top.y)}, fonts.label, kTextColor,
           HAlign::kRight, VAlign::kCenter, /*vertical=*/true);
}

}  // namespace

void DrawTrajectory3d(cv::Mat* image, const cv::Rect& cell, const FontSet& fonts,
                      const std::vector<Series>& tracks) {
  const double s = fonts.scale;
  const AxesBox axes = BoxAroundTracks(tracks);
  const Projector projector(axes.box, -60.0, 28.0, 7.0);
  const std::vector<LegendEntry> legend = TrajectoryLegend(tracks, s);
  const Margins margins = CellMargins(LegendSize(legend, fonts), s);
  const View view(axes.box, projector, FitBoxToCell(projector, axes.box, cell, margins));

  DrawPaneFillsAndGrid(image, view, axes, s);
  DrawPaneEdges(image, view, s);
  DrawTracks(image, view, tracks, s);
  DrawHorizontalAxes(image, view, axes, fonts);
  DrawVerticalAxis(image, view, axes.ticks[2], fonts);

  const cv::Rect legend_area(cell.x, cell.y + static_cast<int>(margins.top + 40.0 * s),
                             cell.width - static_cast<int>(10.0 * s), cell.height);
  DrawLegend(image, legend, legend_area, LegendLocation::kUpperRight, {}, fonts);
}

}  // namespace plots
}  // namespace adsbtrack
