#include "plots/estimate_time_figures.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "plots/figures.h"

namespace adsbtrack {
namespace plots {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
const cv::Scalar kGapShade = Rgb(0xEDEDED);

// `values` (one per row) times `factor`, with a NaN between segments.
std::vector<double> Broken(const AircraftRows& aircraft, const std::vector<double>& values,
                           double factor = 1.0) {
  std::vector<double> out;
  if (values.empty()) return out;
  out.reserve(values.size() + 16);
  for (const auto& [begin, end] : aircraft.SegmentRanges()) {
    if (!out.empty()) out.push_back(kNaN);
    for (size_t i = begin; i < end; ++i) out.push_back(values[i] * factor);
  }
  return out;
}

// Draws `values` (one per row, times `factor`) as one line broken between segments, and
// the rows of one-row segments (no line to draw) as markers.
void PlotSegments(Axes* axes, const AircraftRows& aircraft, const std::vector<double>& t,
                  const std::vector<double>& values, double factor, const std::string& label,
                  const Style& style) {
  axes->Plot(t, Broken(aircraft, values, factor), label, style);
  if (values.empty()) return;
  const std::vector<double>& t_s = aircraft.Column("t_s");
  std::vector<double> single_t, single_v;
  for (const auto& [begin, end] : aircraft.SegmentRanges()) {
    if (end - begin != 1) continue;
    single_t.push_back(t_s[begin]);
    single_v.push_back(values[begin] * factor);
  }
  if (single_t.empty()) return;
  Style marker = style;
  marker.line = LineStyle::kNone;
  marker.marker = Marker::kCircle;
  marker.marker_px = std::max(3.0, style.width_px * 1.5);
  axes->Plot(single_t, single_v, "", marker);
}

// The time axis of an aircraft: clock or seconds, with its gaps shaded.
class TimeAxis {
 public:
  explicit TimeAxis(const AircraftRows& aircraft) : t_(Broken(aircraft, aircraft.Column("t_s"))) {
    const std::vector<double>& t_s = aircraft.Column("t_s");
    lo_ = std::numeric_limits<double>::infinity();
    hi_ = -lo_;
    for (double t : t_s) {
      if (!std::isfinite(t)) continue;
      lo_ = std::min(lo_, t);
      hi_ = std::max(hi_, t);
    }
    clock_ = IsUnixClockTime(lo_) && IsUnixClockTime(hi_);
    const auto ranges = aircraft.SegmentRanges();
    for (size_t s = 1; s < ranges.size(); ++s) {
      const double a = t_s[ranges[s - 1].second - 1], b = t_s[ranges[s].first];
      if (b > a) gaps_.emplace_back(a, b);
    }
  }

  const std::vector<double>& t() const { return t_; }
  double lo() const { return std::isfinite(lo_) ? lo_ : 0.0; }
  double hi() const { return std::isfinite(hi_) ? hi_ : 1.0; }

  // Tick format, gap shading (with its legend entry when `legend`) and, when `labelled`,
  // the x label.
  void Apply(Axes* axes, bool labelled, bool legend) const {
    // Every figure of the aircraft over its whole time span, with 2 % margins.
    const double margin = 0.02 * (hi() - lo());
    axes->SetXLimits(lo() - margin, hi() + margin);
    if (clock_) axes->SetXTickFormat(TickFormat::kUtcClock);
    if (labelled) axes->SetXLabel(clock_ ? UtcClockAxisLabel(lo_, hi_) : "t_s [s]");
    for (const auto& [a, b] : gaps_) axes->AddXSpan(a, b, kGapShade);
    if (legend && !gaps_.empty()) {
      Style patch;
      patch.color = kGapShade;
      axes->AddLegendEntry({"gap between segments (" + std::to_string(gaps_.size()) + ")",
                            patch, true});
    }
  }

 private:
  std::vector<double> t_;
  double lo_, hi_;
  bool clock_ = false;
  std::vector<std::pair<double, double>> gaps_;
};

Style EstimateStyle() { return MethodStyle("estimate", 0); }

Style RawStyle() {
  Style style = MethodStyle("raw", 0);
  style.line = LineStyle::kNone;
  style.marker = Marker::kCircle;
  style.marker_px *= 0.8;
  return style;
}

std::vector<double> ScaledCopy(const std::vector<double>& values, double factor) {
  std::vector<double> out(values.size());
  for (size_t i = 0; i < values.size(); ++i) out[i] = values[i] * factor;
  return out;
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

}  // namespace

Figure AltitudeFigure(const AircraftRows& aircraft, const RawFixes* raw, UnitSystem units,
                      const std::string& name) {
  const Scale scale = AltitudeScale(units);
  Figure figure;
  figure.SetTitle(name + ": altitude");
  Axes& axes = figure.axes();
  const TimeAxis time(aircraft);
  time.Apply(&axes, true, true);
  axes.SetYLabel("z (altitude) [" + scale.unit + "]");
  if (raw != nullptr) {
    axes.Plot(raw->t_s, ScaledCopy(raw->z_m, scale.factor), MethodDisplayName("raw"), RawStyle());
  }
  if (aircraft.Has("true_z_m")) {
    axes.Plot(time.t(), Broken(aircraft, aircraft.Column("true_z_m"), scale.factor), "truth",
              TruthUnderlayStyle());
  }
  const std::vector<double>& z = aircraft.Column("z_m");
  if (aircraft.Has("sigma_z_m")) {
    const std::vector<double>& sigma = aircraft.Column("sigma_z_m");
    std::vector<double> lo(z.size()), hi(z.size());
    for (size_t i = 0; i < z.size(); ++i) {
      lo[i] = z[i] - 2.0 * sigma[i];
      hi[i] = z[i] + 2.0 * sigma[i];
    }
    Style band = EstimateStyle();
    band.width_px = 1.5;
    band.line = LineStyle::kDotted;
    axes.Plot(time.t(), Broken(aircraft, lo, scale.factor), "estimate +-2 sigma_z", band);
    axes.Plot(time.t(), Broken(aircraft, hi, scale.factor), "", band);
  }
  PlotSegments(&axes, aircraft, time.t(), z, scale.factor, "estimate", EstimateStyle());
  axes.SetLegend(LegendLocation::kOutsideRight);
  return figure;
}

Figure SpeedFigure(const AircraftRows& aircraft, UnitSystem units, const std::string& name) {
  const Scale horizontal = HorizontalSpeedScale(units), vertical = VerticalRateScale(units);
  Figure figure(1800, 1100, 2, 1);
  figure.SetTitle(name + ": speed of the estimate");
  const TimeAxis time(aircraft);
  const std::vector<double>& vx = aircraft.Column("vx_mps");
  const std::vector<double>& vy = aircraft.Column("vy_mps");
  std::vector<double> ground(std::min(vx.size(), vy.size()));
  for (size_t i = 0; i < ground.size(); ++i) ground[i] = std::hypot(vx[i], vy[i]);
  Axes& top = figure.axes(0, 0);
  time.Apply(&top, false, true);
  top.SetXTickLabelsVisible(false);
  top.SetYLabel("ground speed [" + horizontal.unit + "]");
  PlotSegments(&top, aircraft, time.t(), ground, horizontal.factor, "estimate", EstimateStyle());
  top.SetLegend(LegendLocation::kOutsideRight);
  Axes& bottom = figure.axes(1, 0);
  time.Apply(&bottom, true, false);
  bottom.SetYLabel("vertical rate [" + vertical.unit + "]");
  PlotSegments(&bottom, aircraft, time.t(), aircraft.Column("vz_mps"), vertical.factor, "",
               EstimateStyle());
  bottom.SetLegend(LegendLocation::kOutsideRight);
  return figure;
}

Figure NisFigure(const AircraftRows& aircraft, const std::string& name) {
  Figure figure;
  const TimeAxis time(aircraft);
  const std::vector<double>& nis = aircraft.Column("nis");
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
  time.Apply(&axes, true, true);
  axes.SetYLabel("NIS (6 degrees of freedom)");
  Style points = EstimateStyle();
  points.line = LineStyle::kNone;
  points.marker = Marker::kCircle;
  points.marker_px = 3.0;
  axes.Plot(time.t(), Broken(aircraft, nis), "NIS", points);
  Style band;
  band.color = kSpineGrey;
  band.width_px = 2.0;
  band.line = LineStyle::kDashed;
  axes.Plot({time.lo(), time.hi()}, {kChiSquare6Lower95, kChiSquare6Lower95},
            "chi-square(6) 95 % band [1.24, 14.45]", band);
  axes.Plot({time.lo(), time.hi()}, {kChiSquare6Upper95, kChiSquare6Upper95}, "", band);
  axes.SetLegend(LegendLocation::kOutsideRight);
  return figure;
}

Figure ModeFigure(const AircraftRows& aircraft, const std::string& name) {
  Figure figure;
  figure.SetTitle(name + ": mode probabilities");
  Axes& axes = figure.axes();
  const TimeAxis time(aircraft);
  time.Apply(&axes, true, true);
  axes.SetYLabel("mode probability");
  axes.SetYLimits(-0.02, 1.02);
  Style cv;
  cv.color = okabe_ito::kBlue;
  cv.width_px = 2.5;
  Style cj;
  cj.color = okabe_ito::kVermillion;
  cj.width_px = 2.5;
  PlotSegments(&axes, aircraft, time.t(), aircraft.Column("mu_cv"), 1.0,
               "mu_cv (constant velocity)", cv);
  PlotSegments(&axes, aircraft, time.t(), aircraft.Column("mu_cj"), 1.0, "mu_cj (constant jerk)",
               cj);
  axes.SetLegend(LegendLocation::kOutsideRight);
  return figure;
}

Figure InnovationFigure(const AircraftRows& aircraft, UnitSystem units, const std::string& name) {
  const char* const kColumns[] = {"innov_x_m",    "innov_y_m",    "innov_z_m",
                                  "innov_vx_mps", "innov_vy_mps", "innov_vz_mps"};
  const char* const kAxes[] = {"x east", "y north", "z up", "vx east", "vy north", "vz up"};
  const Scale distance = DistanceScale(units), horizontal = HorizontalSpeedScale(units),
              vertical = VerticalRateScale(units);
  const Scale scales[] = {distance, distance, distance, horizontal, horizontal, vertical};
  Figure figure(1800, 1100, 3, 2);
  figure.SetTitle(name + ": innovations o - z before each update (grid frame)");
  const TimeAxis time(aircraft);
  Style style = EstimateStyle();
  style.width_px = 1.5;
  for (int i = 0; i < 6; ++i) {
    Axes& axes = figure.axes(i % 3, i / 3);
    axes.SetYLabel(std::string(kAxes[i]) + " [" + scales[i].unit + "]");
    axes.SetLegend(LegendLocation::kNone);
    time.Apply(&axes, i % 3 == 2, false);
    if (i % 3 != 2) axes.SetXTickLabelsVisible(false);
    const std::vector<double> innovation = Broken(aircraft, aircraft.Column(kColumns[i]),
                                                  scales[i].factor);
    axes.Plot(time.t(), innovation, "", style);
    const size_t off_axis = RobustYLimits(&axes, innovation);
    if (off_axis > 0) axes.SetTitle(std::to_string(off_axis) + " beyond the axis");
  }
  return figure;
}

}  // namespace plots
}  // namespace adsbtrack
