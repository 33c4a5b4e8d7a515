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

}  // namespace

void DrawTrajectory3d(cv::Mat* image, const cv::Rect& cell, const FontSet& fonts,
                      const std::vector<Series>& tracks) {
  const double s = fonts.scale;
  // Data box.
  Box box;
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
  const double unit_factor = km ? 1e-3 : 1.0;
  const std::string unit = km ? "km" : "m";
  // Nice ticks first, then the box snaps to them so the grid reaches the box edges.
  Ticks ticks[3];
  for (int k = 0; k < 3; ++k) {
    const double f = k < 2 ? unit_factor : 1.0;
    ticks[k] = LinearTicks(box.lo[k] * f, box.hi[k] * f, k < 2 ? 5 : 4);
    const double step = ticks[k].step / f;
    box.lo[k] = std::floor(box.lo[k] / step) * step;
    box.hi[k] = std::ceil(box.hi[k] / step) * step;
    ticks[k] = LinearTicks(box.lo[k] * f, box.hi[k] * f, k < 2 ? 5 : 4);
  }
  const double span_x = box.hi[0] - box.lo[0];
  const double span_y = box.hi[1] - box.lo[1];
  box.half[0] = span_x / std::max(span_x, span_y);
  box.half[1] = span_y / std::max(span_x, span_y);
  box.half[2] = 0.45;

  const Projector projector(box, -60.0, 28.0, 7.0);
  const cv::Vec3d eye = projector.eye();
  // Back panes: the walls farther from the eye, and the floor.
  const double back_x = eye[0] > 0.0 ? box.lo[0] : box.hi[0];
  const double front_x = eye[0] > 0.0 ? box.hi[0] : box.lo[0];
  const double back_y = eye[1] > 0.0 ? box.lo[1] : box.hi[1];
  const double front_y = eye[1] > 0.0 ? box.hi[1] : box.lo[1];
  const double floor_z = box.lo[2];
  const double top_z = box.hi[2];

  // Fit the projected box into the cell, leaving room for labels and the legend.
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
  // The legend goes right of the box, so it never hides data or panes.
  std::vector<LegendEntry> legend;
  for (const Series& series : tracks) {
    if (series.kind == SeriesKind::kTruth) {
      legend.push_back({"truth, ground track and drop lines", GroundTrackStyle(), false});
    }
  }
  for (SeriesKind kind : {SeriesKind::kObservation, SeriesKind::kTruth, SeriesKind::kEstimate}) {
    for (size_t i = 0; i < tracks.size(); ++i) {
      if (tracks[i].kind == kind) legend.push_back({MethodDisplayName(tracks[i].method), TrackStyle(tracks[i], i, s), false});
    }
  }
  const cv::Size legend_size = LegendSize(legend, fonts);
  const double margin_l = 230.0 * s, margin_r = legend_size.width + 60.0 * s, margin_t = 30.0 * s,
               margin_b = 110.0 * s;
  const double avail_w = cell.width - margin_l - margin_r;
  const double avail_h = cell.height - margin_t - margin_b;
  Fit fit;
  fit.scale = std::min(avail_w / (qx1 - qx0), avail_h / (qy1 - qy0));
  fit.offset = cv::Point2d(cell.x + margin_l + 0.5 * (avail_w - fit.scale * (qx1 - qx0)) -
                               fit.scale * qx0,
                           cell.y + margin_t + 0.5 * (avail_h - fit.scale * (qy1 - qy0)) -
                               fit.scale * qy0);

  auto to_pixel = [&](double x, double y, double z) {
    return fit(projector.Project({projector.Normalise(x, y, z)})[0]);
  };
  auto to_pixels = [&](const std::vector<double>& x, const std::vector<double>& y,
                       const std::vector<double>& z) {
    const size_t n = std::min({x.size(), y.size(), z.size()});
    std::vector<cv::Point3d> points(n);
    std::vector<size_t> bad;
    for (size_t i = 0; i < n; ++i) {
      if (!std::isfinite(x[i]) || !std::isfinite(y[i]) || !std::isfinite(z[i])) {
        bad.push_back(i);
        points[i] = cv::Point3d(0, 0, 0);
      } else {
        points[i] = projector.Normalise(x[i], y[i], z[i]);
      }
    }
    std::vector<cv::Point2d> out = projector.Project(points);
    for (cv::Point2d& p : out) p = fit(p);
    for (size_t i : bad) out[i] = {std::numeric_limits<double>::quiet_NaN(), 0.0};
    return out;
  };

  // Panes.
  const cv::Scalar pane_fill = Rgb(0xF4F4F4);
  const cv::Scalar pane_edge = Rgb(0xA8A8A8);
  const cv::Scalar pane_grid = Rgb(0xDADADA);
  auto fill_pane = [&](const std::vector<cv::Point2d>& quad) {
    std::vector<cv::Point> fixed;
    for (const cv::Point2d& p : quad) {
      fixed.emplace_back(static_cast<int>(std::lround(p.x * 16)),
                         static_cast<int>(std::lround(p.y * 16)));
    }
    cv::fillConvexPoly(*image, fixed, pane_fill, cv::LINE_AA, 4);
  };
  fill_pane({to_pixel(box.lo[0], box.lo[1], floor_z), to_pixel(box.hi[0], box.lo[1], floor_z),
             to_pixel(box.hi[0], box.hi[1], floor_z), to_pixel(box.lo[0], box.hi[1], floor_z)});
  fill_pane({to_pixel(back_x, box.lo[1], floor_z), to_pixel(back_x, box.hi[1], floor_z),
             to_pixel(back_x, box.hi[1], top_z), to_pixel(back_x, box.lo[1], top_z)});
  fill_pane({to_pixel(box.lo[0], back_y, floor_z), to_pixel(box.hi[0], back_y, floor_z),
             to_pixel(box.hi[0], back_y, top_z), to_pixel(box.lo[0], back_y, top_z)});
  const double grid_w = std::max(1.0, 1.5 * s);
  for (double tick : ticks[0].major) {
    const double x = tick / unit_factor;
    DrawSegment(image, to_pixel(x, box.lo[1], floor_z), to_pixel(x, box.hi[1], floor_z), pane_grid,
                grid_w);
    DrawSegment(image, to_pixel(x, back_y, floor_z), to_pixel(x, back_y, top_z), pane_grid, grid_w);
  }
  for (double tick : ticks[1].major) {
    const double y = tick / unit_factor;
    DrawSegment(image, to_pixel(box.lo[0], y, floor_z), to_pixel(box.hi[0], y, floor_z), pane_grid,
                grid_w);
    DrawSegment(image, to_pixel(back_x, y, floor_z), to_pixel(back_x, y, top_z), pane_grid, grid_w);
  }
  for (double z : ticks[2].major) {
    DrawSegment(image, to_pixel(back_x, box.lo[1], z), to_pixel(back_x, box.hi[1], z), pane_grid,
                grid_w);
    DrawSegment(image, to_pixel(box.lo[0], back_y, z), to_pixel(box.hi[0], back_y, z), pane_grid,
                grid_w);
  }
  // Pane edges.
  const double edge_w = std::max(1.0, 1.6 * s);
  const cv::Point2d f00 = to_pixel(front_x, front_y, floor_z);
  const cv::Point2d fb = to_pixel(back_x, front_y, floor_z);
  const cv::Point2d bf = to_pixel(front_x, back_y, floor_z);
  const cv::Point2d bb = to_pixel(back_x, back_y, floor_z);
  for (const auto& [a, b] : std::vector<std::pair<cv::Point2d, cv::Point2d>>{
           {f00, fb}, {f00, bf}, {fb, bb}, {bf, bb},
           {bb, to_pixel(back_x, back_y, top_z)},
           {fb, to_pixel(back_x, front_y, top_z)},
           {bf, to_pixel(front_x, back_y, top_z)},
           {to_pixel(back_x, front_y, top_z), to_pixel(back_x, back_y, top_z)},
           {to_pixel(front_x, back_y, top_z), to_pixel(back_x, back_y, top_z)}}) {
    DrawSegment(image, a, b, pane_edge, edge_w);
  }

  // Data: the truth's ground track on the floor, then observations, estimates, truth.
  // The truth's ground track, with drop lines about every 40th sample so that the eye
  // can tell height from depth.
  for (const Series& series : tracks) {
    if (series.kind != SeriesKind::kTruth) continue;
    std::vector<double> floor(series.z_m.size(), floor_z);
    const std::vector<cv::Point2d> ground = to_pixels(series.x_m, series.y_m, floor);
    const std::vector<cv::Point2d> air = to_pixels(series.x_m, series.y_m, series.z_m);
    const size_t every = std::max<size_t>(1, air.size() / 20);
    for (size_t i = 0; i < std::min(air.size(), ground.size()); i += every) {
      DrawSegment(image, ground[i], air[i], Rgb(0xD0D0D0), std::max(1.0, 1.5 * s));
    }
    DrawPolyline(image, ground, GroundTrackStyle());
  }
  // The truth under the estimates, as in the top view (TrajectoryDrawOrder).
  for (SeriesKind kind : {SeriesKind::kObservation, SeriesKind::kTruth, SeriesKind::kEstimate}) {
    for (size_t i = 0; i < tracks.size(); ++i) {
      const Series& series = tracks[i];
      if (series.kind != kind) continue;
      const Style style = TrackStyle(series, i, s);
      const std::vector<cv::Point2d> pixels = to_pixels(series.x_m, series.y_m, series.z_m);
      if (kind == SeriesKind::kObservation) {
        for (const cv::Point2d& p : pixels) DrawMarker(image, p, style);
      } else {
        DrawPolyline(image, pixels, style);
      }
    }
  }

  // Ticks and labels on the front edges: x along y = front_y, y along x = front_x, z on
  // the vertical edge that projects leftmost.
  auto label_at = [&](cv::Point2d p, cv::Point2d direction, const std::string& text,
                      const Font& font) {
    // Anchor the label on the side facing away from the box.
    const HAlign h = direction.x > 0.35 * cv::norm(direction)
                         ? HAlign::kLeft
                         : (direction.x < -0.35 * cv::norm(direction) ? HAlign::kRight
                                                                      : HAlign::kCenter);
    const VAlign v = direction.y > 0.35 * cv::norm(direction)
                         ? VAlign::kTop
                         : (direction.y < -0.35 * cv::norm(direction) ? VAlign::kBottom
                                                                      : VAlign::kCenter);
    DrawText(image, text, p, font, kTextColor, h, v);
  };
  const double tick_len = 12.0 * s;
  const int spine = std::max(1, static_cast<int>(std::lround(1.6 * s)));
  // Horizontal axes: tick direction is along the floor, away from the box.
  for (int k = 0; k < 2; ++k) {
    const cv::Point2d edge_a = k == 0 ? to_pixel(box.lo[0], front_y, floor_z)
                                      : to_pixel(front_x, box.lo[1], floor_z);
    const cv::Point2d edge_b = k == 0 ? to_pixel(box.hi[0], front_y, floor_z)
                                      : to_pixel(front_x, box.hi[1], floor_z);
    DrawSegment(image, edge_a, edge_b, kSpineGrey, spine);
    // Floor direction pointing away from the box for this edge.
    const cv::Point2d inner = k == 0 ? to_pixel(box.lo[0], back_y, floor_z)
                                     : to_pixel(back_x, box.lo[1], floor_z);
    cv::Point2d away = edge_a - inner;
    away *= 1.0 / std::max(1e-9, cv::norm(away));
    for (double tick : ticks[k].major) {
      const double v = tick / unit_factor;
      const cv::Point2d p = k == 0 ? to_pixel(v, front_y, floor_z) : to_pixel(front_x, v, floor_z);
      DrawSegment(image, p, p + away * tick_len, kSpineGrey, spine);
      label_at(p + away * (tick_len + 8.0 * s), away, FormatLinearTick(tick, ticks[k].step),
               fonts.tick);
    }
    const cv::Point2d mid = 0.5 * (edge_a + edge_b);
    const std::string name = k == 0 ? "x east [" + unit + "]" : "y north [" + unit + "]";
    label_at(mid + away * (tick_len + 62.0 * s), away, name, fonts.label);
  }
  // Vertical axis.
  struct Edge {
    double x, y;
  };
  const Edge candidates[3] = {{back_x, front_y}, {front_x, back_y}, {front_x, front_y}};
  Edge z_edge = candidates[0];
  double leftmost = 1e300;
  for (const Edge& e : candidates) {
    const double px = to_pixel(e.x, e.y, floor_z).x;
    if (px < leftmost) {
      leftmost = px;
      z_edge = e;
    }
  }
  const cv::Point2d z_bottom = to_pixel(z_edge.x, z_edge.y, floor_z);
  const cv::Point2d z_top = to_pixel(z_edge.x, z_edge.y, top_z);
  DrawSegment(image, z_bottom, z_top, kSpineGrey, spine);
  const cv::Point2d z_away(-1.0, 0.0);
  double label_left = std::min(z_bottom.x, z_top.x);
  for (double z : ticks[2].major) {
    const cv::Point2d p = to_pixel(z_edge.x, z_edge.y, z);
    DrawSegment(image, p, p + z_away * tick_len, kSpineGrey, spine);
    // The floor's tick label would sit on the x axis' first label: left out.
    if (std::fabs(z - floor_z) < 1e-9 * std::max(1.0, std::fabs(floor_z))) continue;
    const std::string text = FormatLinearTick(z, ticks[2].step);
    const cv::Rect drawn = DrawText(image, text, p + z_away * (tick_len + 8.0 * s), fonts.tick,
                                    kTextColor, HAlign::kRight, VAlign::kCenter);
    label_left = std::min(label_left, static_cast<double>(drawn.x));
  }
  DrawText(image, "z altitude [m], vertical exaggerated",
           {label_left - 22.0 * s, 0.5 * (z_bottom.y + z_top.y)}, fonts.label, kTextColor,
           HAlign::kRight, VAlign::kCenter, /*vertical=*/true);

  const cv::Rect legend_area(cell.x, cell.y + static_cast<int>(margin_t + 40.0 * s),
                             cell.width - static_cast<int>(10.0 * s), cell.height);
  DrawLegend(image, legend, legend_area, LegendLocation::kUpperRight, {}, fonts);
}

}  // namespace plots
}  // namespace adsbtrack
