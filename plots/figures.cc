#include "plots/figures.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <limits>
#include <map>

namespace adsbtrack {
namespace plots {
namespace {

constexpr double kKmThreshold_m = 3000.0;

struct Extent {
  double x_lo = std::numeric_limits<double>::infinity();
  double x_hi = -std::numeric_limits<double>::infinity();
  double y_lo = x_lo, y_hi = x_hi;
  bool empty() const { return !(x_hi >= x_lo); }
  double span() const { return empty() ? 0.0 : std::max(x_hi - x_lo, y_hi - y_lo); }
};

Extent HorizontalExtent(const std::vector<Series>& tracks) {
  Extent e;
  for (const Series& s : tracks) {
    const size_t n = std::min(s.x_m.size(), s.y_m.size());
    for (size_t i = 0; i < n; ++i) {
      if (!std::isfinite(s.x_m[i]) || !std::isfinite(s.y_m[i])) continue;
      e.x_lo = std::min(e.x_lo, s.x_m[i]);
      e.x_hi = std::max(e.x_hi, s.x_m[i]);
      e.y_lo = std::min(e.y_lo, s.y_m[i]);
      e.y_hi = std::max(e.y_hi, s.y_m[i]);
    }
  }
  return e;
}

std::vector<double> Scaled(const std::vector<double>& values, double factor) {
  std::vector<double> out(values.size());
  for (size_t i = 0; i < values.size(); ++i) out[i] = values[i] * factor;
  return out;
}

double FiniteMean(const std::vector<double>& values) {
  double sum = 0.0;
  size_t n = 0;
  for (double v : values) {
    if (!std::isfinite(v)) continue;
    sum += v;
    ++n;
  }
  return n > 0 ? sum / static_cast<double>(n) : std::numeric_limits<double>::quiet_NaN();
}

std::string Fixed(double value, int decimals) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.*f", decimals, value);
  return buffer;
}

// Decimals for a value label: three significant digits, at most two decimals.
int LabelDecimals(double value) {
  const double a = std::fabs(value);
  if (a >= 100.0) return 0;
  if (a >= 10.0) return 1;
  return 2;
}

// Index of the sharpest turn of a track: largest heading change over +-k samples.
size_t SharpestTurn(const Series& s) {
  const size_t n = std::min(s.x_m.size(), s.y_m.size());
  const size_t k = 8;
  size_t best = n / 2;
  double best_turn = -1.0;
  for (size_t i = k; i + k < n; ++i) {
    const double ax = s.x_m[i] - s.x_m[i - k];
    const double ay = s.y_m[i] - s.y_m[i - k];
    const double bx = s.x_m[i + k] - s.x_m[i];
    const double by = s.y_m[i + k] - s.y_m[i];
    const double turn = std::fabs(std::atan2(ax * by - ay * bx, ax * bx + ay * by));
    if (std::isfinite(turn) && turn > best_turn) {
      best_turn = turn;
      best = i;
    }
  }
  return best;
}

void PlotTrack(Axes* axes, const Series& s, size_t index, double factor, bool labelled,
               double marker_scale) {
  Style style = s.kind == SeriesKind::kTruth ? TruthUnderlayStyle() : MethodStyle(s.method, index);
  // Thinner estimates than elsewhere: those drawn first still show beside the later ones.
  if (s.kind == SeriesKind::kEstimate) style.width_px *= 0.7;
  if (s.kind == SeriesKind::kObservation) {
    style.line = LineStyle::kNone;
    style.marker = Marker::kCircle;
    style.marker_px *= marker_scale;
  }
  axes->Plot(Scaled(s.x_m, factor), Scaled(s.y_m, factor),
             labelled ? MethodDisplayName(s.method) : "", style);
}

// The p-quantile (0..1) of the finite values, by nearest rank; NaN when there are none.
double FiniteQuantile(const std::vector<double>& values, double p) {
  std::vector<double> finite;
  for (double v : values) {
    if (std::isfinite(v)) finite.push_back(v);
  }
  if (finite.empty()) return std::numeric_limits<double>::quiet_NaN();
  const size_t k = std::min(finite.size() - 1,
                            static_cast<size_t>(std::ceil(p * static_cast<double>(finite.size()))) -
                                (p > 0.0 ? 1 : 0));
  std::nth_element(finite.begin(), finite.begin() + static_cast<std::ptrdiff_t>(k), finite.end());
  return finite[k];
}

// Order of the error lines: raw first (underneath), the RNN last (on top).
std::vector<size_t> ErrorDrawOrder(const std::vector<ErrorSeries>& errors) {
  std::vector<size_t> order;
  for (size_t i = 0; i < errors.size(); ++i) {
    if (errors[i].method == "raw") order.push_back(i);
  }
  for (size_t i = 0; i < errors.size(); ++i) {
    if (errors[i].method != "raw" && errors[i].method != "rnn") order.push_back(i);
  }
  for (size_t i = 0; i < errors.size(); ++i) {
    if (errors[i].method == "rnn") order.push_back(i);
  }
  return order;
}

}  // namespace

std::vector<size_t> TrajectoryDrawOrder(const std::vector<Series>& tracks) {
  std::vector<size_t> order;
  for (SeriesKind kind : {SeriesKind::kObservation, SeriesKind::kTruth, SeriesKind::kEstimate}) {
    for (size_t i = 0; i < tracks.size(); ++i) {
      if (tracks[i].kind == kind) order.push_back(i);
    }
  }
  return order;
}

cv::Size2d ZoomHalfSizeM(const Figure& figure, double span_m) {
  const double plot_w = figure.size().width / 2.0 - 190.0 * figure.fonts().scale;
  const double plot_h = figure.size().height - 250.0 * figure.fonts().scale;
  const double half_w_m = std::max(150.0, 0.006 * span_m);
  return {half_w_m, half_w_m * plot_h / plot_w};
}

void ShowZoomBox(double x0, double x1, double y0, double y1, Axes* full, Axes* zoom) {
  zoom->SetXLimits(x0, x1);
  zoom->SetYLimits(y0, y1);
  Style outline;
  outline.color = kMidGrey;
  outline.width_px = 2.0;
  full->Plot({x0, x1, x1, x0, x0}, {y0, y0, y1, y1, y0}, "", outline);
  zoom->SetTitle("zoom on the sharpest turn (grey box)");
}

Style TruthUnderlayStyle() {
  Style style;
  style.color = okabe_ito::kBlack;  // kf6d is grey
  style.width_px = 1.5;
  style.line = LineStyle::kSolid;
  return style;
}

AxisRange FilterErrorRange(const std::vector<ErrorSeries>& errors) {
  double hi = 0.0;
  for (const ErrorSeries& e : errors) {
    if (e.method == "raw") continue;
    const double q = FiniteQuantile(e.error_3d_m, 0.99);
    if (std::isfinite(q)) hi = std::max(hi, q);
  }
  AxisRange range;
  if (hi > 0.0) range.hi = 1.1 * hi;
  return range;
}

std::string MethodDisplayName(const std::string& method) {
  static const std::map<std::string, std::string> kNames = {
      {"truth", "truth"},
      {"raw", "raw ADS-B"},
      {"kf6d", "traffic KalmanFilter6D"},
      {"cv", "CV Kalman filter (joint fit)"},
      {"imm", "IMM-KF"},
      {"empirical", "IMM-KF (empirical)"},
      {"oracle", "IMM-KF (oracle)"},
      {"oracle-tv", "IMM-KF (oracle, time-varying)"},
      {"adaptive", "adaptive IMM-KF"},
      {"rnn", "RNN-IMM-KF"},
      {"kf6d-smoother", "traffic KalmanSmoother6D (aligned)"},
      {"empirical-smoother", "IMM smoother (empirical)"},
      {"oracle-smoother", "IMM smoother (oracle)"},
      {"estimate", "estimate"}};
  const auto it = kNames.find(method);
  return it == kNames.end() ? method : it->second;
}

Style MethodStyle(const std::string& method, size_t index) {
  using namespace okabe_ito;  // NOLINT(build/namespaces)
  Style style;
  style.width_px = 3.0;
  if (method == "truth") {
    style.color = kBlack;
    style.width_px = 2.5;
    style.line = LineStyle::kDashed;
  } else if (method == "raw") {
    style.color = kSkyBlue;
    style.width_px = 2.0;
    style.marker_px = 3.5;
  } else if (method == "kf6d") {  // the common practice: neutral grey
    style.color = Rgb(0x8C8C8C);
    style.width_px = 2.5;
  } else if (method == "cv") {  // the IMM's single-model ablation: black, dotted
    style.color = kBlack;
    style.width_px = 2.5;
    style.line = LineStyle::kDotted;
  } else if (method == "empirical" || method == "imm") {
    style.color = kOrange;
  } else if (method == "oracle") {
    style.color = kBluishGreen;
  } else if (method == "oracle-tv") {
    style.color = kReddishPurple;
  } else if (method == "adaptive") {
    style.color = kBlue;
  } else if (method == "rnn") {
    style.color = kVermillion;
    style.width_px = 3.5;
  } else if (method == "kf6d-smoother") {  // the offline methods: colours no filter has
    style.color = kBlack;
    style.width_px = 2.0;
  } else if (method == "empirical-smoother") {
    style.color = Rgb(0x7A5C00);  // dark gold: empirical's orange, darkened
  } else if (method == "oracle-smoother") {
    style.color = Rgb(0x9AD9C4);  // pale green: oracle's green, lightened
  } else if (method == "estimate") {  // plot --estimates: the one estimate of a file
    style.color = kVermillion;
  } else {
    style.color = PaletteColor(index + 1);
  }
  return style;
}

Figure TrajectoryTopFigure(const std::vector<Series>& tracks, const std::string& title,
                           cv::Size size) {
  Figure figure(size.width, size.height, 1, 2);
  figure.SetTitle(title);
  const Extent extent = HorizontalExtent(tracks);
  const bool km = extent.span() > kKmThreshold_m;
  const double factor = km ? 1e-3 : 1.0;
  const std::string unit = km ? "km" : "m";

  Axes& full = figure.axes(0, 0);
  Axes& zoom = figure.axes(0, 1);
  for (Axes* a : {&full, &zoom}) {
    a->SetEqualAspect(true);
    a->SetXLabel("x east [" + unit + "]");
    a->SetYLabel("y north [" + unit + "]");
  }
  full.SetTitle("whole flight");
  zoom.SetLegend(LegendLocation::kNone);

  // Zoom window around the sharpest turn of the truth (or the first track).
  const Series* reference = nullptr;
  for (const Series& s : tracks) {
    if (s.kind == SeriesKind::kTruth) reference = &s;
  }
  if (reference == nullptr && !tracks.empty()) reference = &tracks.front();
  bool have_zoom = false;
  double zx = 0.0, zy = 0.0;
  if (reference != nullptr && !reference->x_m.empty()) {
    const size_t i = SharpestTurn(*reference);
    if (i < reference->x_m.size() && i < reference->y_m.size() &&
        std::isfinite(reference->x_m[i]) && std::isfinite(reference->y_m[i])) {
      zx = reference->x_m[i];
      zy = reference->y_m[i];
      have_zoom = true;
    }
  }
  for (size_t i : TrajectoryDrawOrder(tracks)) {
    PlotTrack(&full, tracks[i], i, factor, true, 0.8);
    PlotTrack(&zoom, tracks[i], i, factor, false, 1.4);
  }
  if (have_zoom) {
    const cv::Size2d half_m = ZoomHalfSizeM(figure, extent.span());
    ShowZoomBox((zx - half_m.width) * factor, (zx + half_m.width) * factor,
                (zy - half_m.height) * factor, (zy + half_m.height) * factor, &full, &zoom);
  } else {
    zoom.SetTitle("zoom");
  }
  return figure;
}

Figure Trajectory3dFigure(const std::vector<Series>& tracks, const std::string& title,
                          cv::Size size) {
  Figure figure(size.width, size.height, 1, 1);
  figure.SetTitle(title);
  figure.SetPainter(0, 0, [tracks](cv::Mat* image, const cv::Rect& cell, const FontSet& fonts) {
    DrawTrajectory3d(image, cell, fonts, tracks);
  });
  return figure;
}

Figure Error3dFigure(const std::vector<ErrorSeries>& errors, const std::string& title,
                     cv::Size size) {
  // Raw ADS-B (0-120 m) would set a single axis's range and squeeze the filters (2-20 m)
  // into its bottom sixth: the top panel shows every method, the bottom one the filters
  // on their own range.
  Figure figure(size.width, size.height, 2, 1);
  figure.SetTitle(title);
  figure.SetRowHeights({1.0, 1.5});
  Axes& all = figure.axes(0, 0);
  Axes& filters = figure.axes(1, 0);
  all.SetTitle("every method, raw ADS-B included");
  all.SetYIncludesZero(true);
  all.SetMargins(0.0, 0.04);
  all.SetXTickLabelsVisible(false);
  const AxisRange range = FilterErrorRange(errors);
  filters.SetTitle("the filters alone (their first steps run off the top)");
  filters.SetYLimits(range.lo, range.hi);
  filters.SetXLabel("time t [s]");
  double t_lo = std::numeric_limits<double>::infinity();
  double t_hi = -t_lo;
  for (const ErrorSeries& e : errors) {
    for (double t : e.t_s) {
      if (!std::isfinite(t)) continue;
      t_lo = std::min(t_lo, t);
      t_hi = std::max(t_hi, t);
    }
  }
  for (Axes* a : {&all, &filters}) {
    a->SetYLabel("3D position error [m]");
    a->SetLegend(LegendLocation::kOutsideRight);
    if (t_hi > t_lo) a->SetXLimits(t_lo, t_hi);
  }
  for (size_t i : ErrorDrawOrder(errors)) {
    const ErrorSeries& e = errors[i];
    Style style = MethodStyle(e.method, i);
    style.marker = Marker::kNone;
    style.line = LineStyle::kSolid;
    style.width_px = e.method == "raw" ? 1.5 : 2.5;
    const double mean = FiniteMean(e.error_3d_m);
    std::string label = MethodDisplayName(e.method);
    if (std::isfinite(mean)) label += "  (mean " + Fixed(mean, LabelDecimals(mean)) + " m)";
    const bool raw = e.method == "raw";
    all.Plot(e.t_s, e.error_3d_m, raw ? label : "", style);
    if (!raw) filters.Plot(e.t_s, e.error_3d_m, label, style);
  }
  return figure;
}

Figure RmseBarsFigure(const std::vector<MethodRmse>& rmse, const std::string& title,
                      cv::Size size) {
  Figure figure(size.width, size.height, 1, 1);
  figure.SetTitle(title);
  Axes& axes = figure.axes();
  axes.SetYLabel("RMSE [m]");
  axes.SetYIncludesZero(true);
  axes.SetMargins(0.0, 0.12);
  axes.SetLegend(LegendLocation::kOutsideRight);
  const std::vector<std::string> groups = {"x (east)", "y (north)", "z (up)", "total"};
  axes.SetXTickLabels({0.0, 1.0, 2.0, 3.0}, groups);
  axes.SetXLimits(-0.5, 3.5);
  const double group_width = 0.82;
  const double bar_width = rmse.empty() ? group_width : group_width / rmse.size();
  for (size_t m = 0; m < rmse.size(); ++m) {
    const Style style = MethodStyle(rmse[m].method, m);
    const double values[4] = {rmse[m].rmse_x_m, rmse[m].rmse_y_m, rmse[m].rmse_z_m,
                              rmse[m].rmse_total_m};
    for (int g = 0; g < 4; ++g) {
      const double x = g - group_width / 2.0 + (m + 0.5) * bar_width;
      const double v = values[g];
      if (!std::isfinite(v)) continue;
      axes.Bar(x, bar_width * 0.92, v, style.color, Fixed(v, LabelDecimals(v)));
    }
    axes.AddLegendEntry({MethodDisplayName(rmse[m].method), style, true});
  }
  return figure;
}

Figure RnnSigmasFigure(const SigmaHistory& sigmas, const std::string& title, cv::Size size) {
  using namespace okabe_ito;  // NOLINT(build/namespaces)
  Figure figure(size.width, size.height, 3, 1);
  figure.SetTitle(title);
  figure.SetRowHeights({1.0, 1.0, 1.22});  // the bottom row also holds the time axis labels
  const cv::Scalar axis_colors[3] = {kBlue, kOrange, kBluishGreen};
  const char* axis_names[3] = {"x", "y", "z"};
  const std::string who = MethodDisplayName(sigmas.method);
  auto chosen = [&](double width) {
    Style style;
    style.width_px = width;
    return style;
  };
  auto truth = [&](LineStyle line) {
    Style style;
    style.color = kBlack;
    style.width_px = 2.5;
    style.line = line;
    return style;
  };

  // One time axis for the three panels, labelled on the bottom one only.
  double t_lo = std::numeric_limits<double>::infinity();
  double t_hi = -t_lo;
  for (double t : sigmas.t_s) {
    if (!std::isfinite(t)) continue;
    t_lo = std::min(t_lo, t);
    t_hi = std::max(t_hi, t);
  }
  for (int row = 0; row < 3; ++row) {
    Axes& a = figure.axes(row, 0);
    if (t_hi > t_lo) a.SetXLimits(t_lo, t_hi);
    a.SetMargins(0.0, 0.08);
    a.SetLegend(LegendLocation::kOutsideRight);
    a.SetXTickLabelsVisible(row == 2);
  }

  Axes& pos = figure.axes(0, 0);
  pos.SetYLabel("sigma [m]");
  pos.SetTitle("observation noise R, position: " + who + " vs simulated");
  pos.SetYIncludesZero(true);
  for (int a = 0; a < 3; ++a) {
    Style style = chosen(2.5);
    style.color = axis_colors[a];
    pos.Plot(sigmas.t_s, sigmas.r_sigma_pos_m[static_cast<size_t>(a)],
             std::string("R sigma_") + axis_names[a], style);
  }
  pos.Plot(sigmas.t_s, sigmas.noise_sigma_h_m, "true sigma_h", truth(LineStyle::kDashed));
  Style dotted = truth(LineStyle::kDotted);
  dotted.width_px = 4.0;
  pos.Plot(sigmas.t_s, sigmas.noise_sigma_v_m, "true sigma_v", dotted);

  Axes& vel = figure.axes(1, 0);
  vel.SetYLabel("sigma [m/s]");
  vel.SetTitle("observation noise R, velocity");
  vel.SetYIncludesZero(true);
  for (int a = 0; a < 3; ++a) {
    Style style = chosen(2.5);
    style.color = axis_colors[a];
    vel.Plot(sigmas.t_s, sigmas.r_sigma_vel_mps[static_cast<size_t>(a)],
             std::string("R sigma_v") + axis_names[a], style);
  }
  vel.Plot(sigmas.t_s, sigmas.noise_sigma_vel_mps, "true sigma_vel", truth(LineStyle::kDashed));

  Axes& process = figure.axes(2, 0);
  process.SetYLabel("sigma (log)");
  process.SetTitle("process noise Q: CV sigma_vw [m/s^1.5], CJ sigma_jw [m/s^3.5]");
  process.SetLogY(true);
  process.SetXLabel("time t [s]");
  for (int a = 0; a < 3; ++a) {
    Style style = chosen(2.5);
    style.color = axis_colors[a];
    process.Plot(sigmas.t_s, sigmas.sigma_vw[static_cast<size_t>(a)],
                 std::string("CV sigma_vw,") + axis_names[a], style);
  }
  for (int a = 0; a < 3; ++a) {
    Style style = chosen(2.5);
    style.color = axis_colors[a];
    style.line = LineStyle::kDashed;
    process.Plot(sigmas.t_s, sigmas.sigma_jw[static_cast<size_t>(a)],
                 std::string("CJ sigma_jw,") + axis_names[a], style);
  }
  return figure;
}

}  // namespace plots
}  // namespace adsbtrack
