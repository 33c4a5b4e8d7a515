#include "plots/axes.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <tuple>

#include "core/io/atomic_file.h"

namespace adsbtrack {
namespace plots {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

int Px(double length, double scale) {
  return std::max(1, static_cast<int>(std::lround(length * scale)));
}

// Linear ticks with a given step inside [lo, hi] (the equal-aspect axes share one step);
// the axis' own ticks when that step gives too few or too many.
Ticks TicksWithStep(double lo, double hi, double step, const Ticks& own) {
  Ticks ticks;
  ticks.step = step;
  ticks.major = MultiplesOfStep(lo, hi, step);
  return ticks.major.size() < 2 ? own : ticks;
}

const cv::Scalar kMinorGrid = Rgb(0xF1F1F1);
const cv::Scalar kLegendEdge = Rgb(0xC8C8C8);

// A legend's labels: the widest and the tallest [px], and a row's height (the taller of a
// label and the 20 px sample, and the 12 px gap).
struct LegendLabels {
  int width = 0;
  int height = 0;
  int row_h = 0;
};

LegendLabels MeasureLegendLabels(const std::vector<LegendEntry>& entries, const FontSet& fonts) {
  LegendLabels labels;
  for (const LegendEntry& entry : entries) {
    const cv::Size size = TextSize(entry.label, fonts.legend);
    labels.width = std::max(labels.width, size.width);
    labels.height = std::max(labels.height, size.height);
  }
  labels.row_h = std::max(labels.height, Px(20, fonts.scale)) + Px(12, fonts.scale);
  return labels;
}

}  // namespace

FontSet FontSet::ForCanvas(cv::Size canvas) {
  FontSet fonts;
  fonts.scale = std::min(canvas.width / 1800.0, canvas.height / 1100.0);
  const double s = fonts.scale;
  const int thick = std::max(1, static_cast<int>(std::lround(2.0 * s)));
  fonts.title = {cv::FONT_HERSHEY_DUPLEX, 1.2 * s, thick};
  fonts.axes_title = {cv::FONT_HERSHEY_DUPLEX, 1.0 * s, thick};
  fonts.label = {cv::FONT_HERSHEY_DUPLEX, 0.95 * s, std::max(1, thick - 1)};
  fonts.tick = {cv::FONT_HERSHEY_SIMPLEX, 0.8 * s, thick};
  fonts.legend = {cv::FONT_HERSHEY_SIMPLEX, 0.8 * s, thick};
  fonts.annotation = {cv::FONT_HERSHEY_SIMPLEX, 0.62 * s, thick};
  return fonts;
}

cv::Size LegendSize(const std::vector<LegendEntry>& entries, const FontSet& fonts) {
  if (entries.empty()) return {0, 0};
  const double s = fonts.scale;
  const LegendLabels labels = MeasureLegendLabels(entries, fonts);
  return {Px(16, s) + Px(52, s) + Px(12, s) + labels.width + Px(16, s),
          2 * Px(16, s) + static_cast<int>(entries.size()) * labels.row_h - Px(12, s)};
}

cv::Rect DrawLegend(cv::Mat* image, const std::vector<LegendEntry>& entries, const cv::Rect& plot,
                    LegendLocation location, const std::vector<cv::Point2d>& avoid,
                    const FontSet& fonts) {
  if (entries.empty() || location == LegendLocation::kNone) return {};
  const double s = fonts.scale;
  const int pad = Px(16, s);
  const int sample = Px(52, s);
  const int gap = Px(12, s);
  const LegendLabels labels = MeasureLegendLabels(entries, fonts);
  const int text_h = labels.height;
  const int row_h = labels.row_h;
  const cv::Size box_size = LegendSize(entries, fonts);
  const int box_w = box_size.width;
  const int box_h = box_size.height;
  const int inset = Px(14, s);
  const std::vector<LegendLocation> candidates = {
      LegendLocation::kUpperRight, LegendLocation::kUpperLeft, LegendLocation::kLowerLeft,
      LegendLocation::kLowerRight};
  auto rect_at = [&](LegendLocation where) {
    const bool right = where == LegendLocation::kUpperRight || where == LegendLocation::kLowerRight;
    const bool upper = where == LegendLocation::kUpperRight || where == LegendLocation::kUpperLeft;
    const int x = right ? plot.x + plot.width - inset - box_w : plot.x + inset;
    const int y = upper ? plot.y + inset : plot.y + plot.height - inset - box_h;
    return cv::Rect(x, y, box_w, box_h);
  };
  cv::Rect box;
  if (location == LegendLocation::kOutsideRight) {
    box = cv::Rect(plot.x + plot.width + Px(18, s), plot.y, box_w, box_h);
  } else if (location != LegendLocation::kBest) {
    box = rect_at(location);
  } else {
    size_t best_count = std::numeric_limits<size_t>::max();
    for (LegendLocation where : candidates) {
      const cv::Rect r = rect_at(where);
      const cv::Rect2d grown(r.x - 6.0, r.y - 6.0, r.width + 12.0, r.height + 12.0);
      size_t count = 0;
      for (const cv::Point2d& p : avoid) count += grown.contains(p) ? 1 : 0;
      if (count < best_count) {
        best_count = count;
        box = r;
      }
    }
  }
  cv::rectangle(*image, box, kWhite, cv::FILLED);
  cv::rectangle(*image, box, kLegendEdge, std::max(1, Px(1.5, s)), cv::LINE_AA);
  for (size_t i = 0; i < entries.size(); ++i) {
    const LegendEntry& entry = entries[i];
    const double cy = box.y + pad + i * row_h + text_h / 2.0;
    const double x0 = box.x + pad;
    if (entry.patch) {
      const int half = Px(11, s);
      cv::rectangle(*image,
                    cv::Rect(static_cast<int>(x0 + sample / 2.0 - 1.6 * half),
                             static_cast<int>(cy - half), static_cast<int>(3.2 * half), 2 * half),
                    entry.style.color, cv::FILLED);
    } else {
      DrawPolyline(image, {{x0, cy}, {x0 + sample, cy}}, entry.style);
      DrawMarker(image, {x0 + sample / 2.0, cy}, entry.style);
    }
    DrawText(image, entry.label, {x0 + sample + gap, cy}, fonts.legend, kTextColor, HAlign::kLeft,
             VAlign::kCenter);
  }
  return box;
}

void Axes::SetXLimits(double lo, double hi) {
  x_fixed_ = true;
  x_fixed_lo_ = lo;
  x_fixed_hi_ = hi;
}

void Axes::SetYLimits(double lo, double hi) {
  y_fixed_ = true;
  y_fixed_lo_ = lo;
  y_fixed_hi_ = hi;
}

void Axes::SetMargins(double x_fraction, double y_fraction) {
  x_margin_ = x_fraction;
  y_margin_ = y_fraction;
}

void Axes::SetXTickLabels(std::vector<double> positions, std::vector<std::string> labels) {
  x_category_positions_ = std::move(positions);
  x_category_labels_ = std::move(labels);
  x_category_labels_.resize(x_category_positions_.size());
}

void Axes::Plot(const std::vector<double>& x, const std::vector<double>& y,
                const std::string& label, const Style& style) {
  Line line;
  const size_t n = std::min(x.size(), y.size());
  line.x.assign(x.begin(), x.begin() + static_cast<std::ptrdiff_t>(n));
  line.y.assign(y.begin(), y.begin() + static_cast<std::ptrdiff_t>(n));
  line.label = label;
  line.style = style;
  lines_.push_back(std::move(line));
}

void Axes::AddXSpan(double x_lo, double x_hi, const cv::Scalar& color) {
  x_spans_.push_back({x_lo, x_hi, color});
}

void Axes::AddText(double x, double y, std::string text, const cv::Scalar& color) {
  texts_.push_back({x, y, std::move(text), color});
}

std::vector<std::string> Axes::XTickLabels() const {
  std::vector<std::string> labels;
  for (size_t i = 0; i < x_ticks_.major.size(); ++i) {
    labels.push_back(x_category_positions_.empty()
                         ? FormatTick(x_format_, x_ticks_.major[i], x_ticks_.step)
                         : x_category_labels_[i]);
  }
  return labels;
}

std::vector<std::string> Axes::YTickLabels() const {
  std::vector<std::string> labels;
  for (double value : y_ticks_.major) {
    labels.push_back(log_y_ ? FormatLogTick(value) : FormatTick(y_format_, value, y_ticks_.step));
  }
  return labels;
}

void Axes::Bar(double x_center, double width, double height, const cv::Scalar& color,
               const std::string& value_label) {
  bars_.push_back({x_center, width, height, color, value_label});
}

double Axes::ScaleY(double y) const {
  if (!log_y_) return y;
  return y > 0.0 ? std::log10(y) : kNaN;
}

void Axes::ComputeLimits() {
  double x_min = std::numeric_limits<double>::infinity();
  double x_max = -x_min;
  double y_min = x_min;
  double y_max = -x_min;
  auto add = [&](double x, double y) {
    if (!std::isfinite(x) || !std::isfinite(y) || (log_y_ && !(y > 0.0))) return;
    x_min = std::min(x_min, x);
    x_max = std::max(x_max, x);
    y_min = std::min(y_min, y);
    y_max = std::max(y_max, y);
  };
  for (const Line& line : lines_) {
    for (size_t i = 0; i < line.x.size(); ++i) add(line.x[i], line.y[i]);
  }
  for (const BarItem& bar : bars_) {
    add(bar.x_center - bar.width / 2.0, bar.height);
    add(bar.x_center + bar.width / 2.0, bar.height);
  }
  for (const TextItem& text : texts_) add(text.x, text.y);
  for (double position : x_category_positions_) {
    if (std::isfinite(position)) {
      x_min = std::min(x_min, position);
      x_max = std::max(x_max, position);
    }
  }
  if (y_includes_zero_ && !log_y_ && std::isfinite(y_min)) {
    y_min = std::min(y_min, 0.0);
    y_max = std::max(y_max, 0.0);
  }
  // x.
  if (x_fixed_) {
    std::tie(x_lo_, x_hi_) = SafeRange(x_fixed_lo_, x_fixed_hi_);
  } else {
    std::tie(x_lo_, x_hi_) = SafeRange(x_min, x_max);
    const double span = x_hi_ - x_lo_;
    x_lo_ -= x_margin_ * span;
    x_hi_ += x_margin_ * span;
  }
  // y, in the scale's units for margins.
  if (y_fixed_) {
    if (log_y_) {
      const double lo = y_fixed_lo_ > 0.0 ? y_fixed_lo_ : 1.0;
      const double hi = y_fixed_hi_ > lo ? y_fixed_hi_ : lo * 10.0;
      y_lo_ = lo;
      y_hi_ = hi;
    } else {
      std::tie(y_lo_, y_hi_) = SafeRange(y_fixed_lo_, y_fixed_hi_);
    }
  } else if (log_y_) {
    double lo = std::isfinite(y_min) ? std::log10(y_min) : 0.0;
    double hi = std::isfinite(y_max) ? std::log10(y_max) : 1.0;
    if (hi - lo < 1e-9) {
      lo -= 0.5;
      hi += 0.5;
    }
    const double span = hi - lo;
    y_lo_ = std::pow(10.0, lo - y_margin_ * span);
    y_hi_ = std::pow(10.0, hi + y_margin_ * span);
  } else {
    std::tie(y_lo_, y_hi_) = SafeRange(y_min, y_max);
    const double span = y_hi_ - y_lo_;
    const bool zero_floor = y_includes_zero_ && y_lo_ == 0.0;
    if (!zero_floor) y_lo_ -= y_margin_ * span;
    y_hi_ += y_margin_ * span;
  }
}

void Axes::ComputeTicks() {
  const int x_target = std::max(2, plot_.width / 150);
  const int y_target = std::max(2, plot_.height / (log_y_ ? 45 : 95));
  if (x_category_positions_.empty()) {
    x_ticks_ = x_format_ == TickFormat::kUtcClock ? UtcClockTicks(x_lo_, x_hi_, x_target)
                                                  : LinearTicks(x_lo_, x_hi_, x_target);
  } else {
    x_ticks_ = Ticks();
    for (double position : x_category_positions_) x_ticks_.major.push_back(position);
  }
  y_ticks_ = log_y_ ? LogTicks(y_lo_, y_hi_, y_target) : LinearTicks(y_lo_, y_hi_, y_target);
  // Equal aspect on plain numbers: one step on both axes, so the grid is square.
  if (data_aspect_ == 1.0 && x_category_positions_.empty() && !log_y_ &&
      x_format_ == TickFormat::kNumber && y_format_ == TickFormat::kNumber) {
    const double step = std::max(x_ticks_.step, y_ticks_.step);
    x_ticks_ = TicksWithStep(x_lo_, x_hi_, step, x_ticks_);
    y_ticks_ = TicksWithStep(y_lo_, y_hi_, step, y_ticks_);
  }
}

std::vector<LegendEntry> Axes::LegendEntries() const {
  std::vector<LegendEntry> entries;
  for (const Line& line : lines_) {
    if (!line.label.empty()) entries.push_back({line.label, line.style, false});
  }
  for (const LegendEntry& entry : extra_legend_) entries.push_back(entry);
  return entries;
}

int Axes::RequiredRightMargin(const FontSet& fonts) const {
  const double s = fonts.scale;
  int right = Px(14, s) + Px(28, s);
  if (legend_location_ == LegendLocation::kOutsideRight) {
    const std::vector<LegendEntry> entries = LegendEntries();
    if (!entries.empty()) right = Px(18, s) + LegendSize(entries, fonts).width + Px(14, s);
  }
  return right;
}

cv::Rect Axes::PlotRectFor(const cv::Rect& cell, const FontSet& fonts, int left, int right) const {
  const double s = fonts.scale;
  const int pad = Px(14, s);
  const int gap = Px(10, s);
  const int tick_len = Px(10, s);
  int top = pad;
  if (!title_.empty()) top += TextSize(title_, fonts.axes_title).height + 2 * gap;
  int bottom = pad + tick_len;
  if (x_tick_labels_visible_) bottom += gap + TextSize("0123456789", fonts.tick).height;
  if (!x_label_.empty()) bottom += gap + TextSize(x_label_, fonts.label).height + gap;
  return {cell.x + left, cell.y + top, std::max(10, cell.width - left - right),
          std::max(10, cell.height - top - bottom)};
}

int Axes::RequiredLeftMargin(const cv::Rect& cell, const FontSet& fonts) {
  const double s = fonts.scale;
  ComputeLimits();
  plot_ = PlotRectFor(cell, fonts, Px(140, s), RequiredRightMargin(fonts));
  ComputeTicks();
  int widest = 0;
  for (const std::string& label : YTickLabels()) {
    widest = std::max(widest, TextSize(label, fonts.tick).width);
  }
  int left = Px(14, s) + widest + Px(10, s) + Px(10, s);
  if (!y_label_.empty()) left += TextSize(y_label_, fonts.label).height + Px(16, s);
  return left;
}

void Axes::Layout(const cv::Rect& cell, const FontSet& fonts, int min_left_px,
                  int min_right_px) {
  const int left = std::max(min_left_px, RequiredLeftMargin(cell, fonts));
  const int right = std::max(min_right_px, RequiredRightMargin(fonts));
  ComputeLimits();
  plot_ = PlotRectFor(cell, fonts, left, right);
  if (data_aspect_ > 0.0 && std::isfinite(data_aspect_) && !log_y_) {
    // One y unit a times as long as one x unit: y units per pixel = x units per pixel / a.
    const double x_per_px = (x_hi_ - x_lo_) / plot_.width;
    const double y_per_px = (y_hi_ - y_lo_) / plot_.height;
    if (x_per_px / data_aspect_ > y_per_px) {
      const double mid = 0.5 * (y_lo_ + y_hi_);
      y_lo_ = mid - 0.5 * x_per_px / data_aspect_ * plot_.height;
      y_hi_ = mid + 0.5 * x_per_px / data_aspect_ * plot_.height;
    } else {
      const double mid = 0.5 * (x_lo_ + x_hi_);
      x_lo_ = mid - 0.5 * y_per_px * data_aspect_ * plot_.width;
      x_hi_ = mid + 0.5 * y_per_px * data_aspect_ * plot_.width;
    }
  }
  ComputeTicks();
}

cv::Point2d Axes::DataToPixel(double x, double y) const {
  const double sy = ScaleY(y);
  if (!std::isfinite(x) || !std::isfinite(sy)) return {kNaN, kNaN};
  const double lo = ScaleY(y_lo_);
  const double hi = ScaleY(y_hi_);
  const double px = plot_.x + (x - x_lo_) / (x_hi_ - x_lo_) * plot_.width;
  const double py = plot_.y + plot_.height - (sy - lo) / (hi - lo) * plot_.height;
  return {px, py};
}

// Draw's steps, in drawing order: each later layer covers the earlier ones. Pixel
// coordinates are the image's; `roi` is the image's plot_ rectangle (its origin at
// plot_.tl()), which clips what is drawn on it to the plot.

void Axes::DrawSpansAndGrid(cv::Mat* roi, double scale) const {
  const double grid_w = std::max(1.0, 1.5 * scale);
  for (const XSpan& span : x_spans_) {
    const double a = std::clamp(DataToPixel(span.lo, y_hi_).x - plot_.x, -1.0, plot_.width + 1.0);
    const double b = std::clamp(DataToPixel(span.hi, y_hi_).x - plot_.x, -1.0, plot_.width + 1.0);
    if (!std::isfinite(a) || !std::isfinite(b) || b - a < 0.5) continue;
    const cv::Rect band = cv::Rect(cv::Point(static_cast<int>(std::lround(a)), 0),
                                   cv::Point(static_cast<int>(std::lround(b)), roi->rows)) &
                          cv::Rect(0, 0, roi->cols, roi->rows);
    if (!band.empty()) cv::rectangle(*roi, band, span.color, cv::FILLED);
  }
  for (double value : y_ticks_.minor) {
    const double py = DataToPixel(x_lo_, value).y - plot_.y;
    DrawSegment(roi, {0, py}, {static_cast<double>(plot_.width), py}, kMinorGrid, grid_w);
  }
  for (double value : x_ticks_.major) {
    if (!x_category_positions_.empty()) break;
    const double px = DataToPixel(value, y_hi_).x - plot_.x;
    DrawSegment(roi, {px, 0}, {px, static_cast<double>(plot_.height)}, kGridGrey, grid_w);
  }
  for (double value : y_ticks_.major) {
    const double py = DataToPixel(x_lo_, value).y - plot_.y;
    DrawSegment(roi, {0, py}, {static_cast<double>(plot_.width), py}, kGridGrey, grid_w);
  }
}

void Axes::DrawBars(cv::Mat* roi) const {
  const cv::Point2d origin(plot_.x, plot_.y);
  for (const BarItem& bar : bars_) {
    const cv::Point2d top_left = DataToPixel(bar.x_center - bar.width / 2.0, bar.height) - origin;
    const cv::Point2d bottom_right =
        DataToPixel(bar.x_center + bar.width / 2.0, log_y_ ? y_lo_ : 0.0) - origin;
    if (!std::isfinite(top_left.y) || !std::isfinite(bottom_right.y)) continue;
    const cv::Rect2d r(cv::Point2d(top_left.x, std::min(top_left.y, bottom_right.y)),
                       cv::Point2d(bottom_right.x, std::max(top_left.y, bottom_right.y)));
    // Clamped to a margin around the plot before the conversion to int.
    const auto px = [&](double v, int size) {
      return static_cast<int>(std::lround(std::clamp(v, -1.0, size + 1.0)));
    };
    const cv::Rect clipped =
        cv::Rect(cv::Point(px(r.x, roi->cols), px(r.y, roi->rows)),
                 cv::Point(px(r.x + r.width, roi->cols), px(r.y + r.height, roi->rows))) &
        cv::Rect(0, 0, roi->cols, roi->rows);
    if (!clipped.empty()) cv::rectangle(*roi, clipped, bar.color, cv::FILLED);
  }
}

void Axes::DrawLines(cv::Mat* roi, std::vector<cv::Point2d>* occupied) const {
  const cv::Point2d origin(plot_.x, plot_.y);
  for (const Line& line : lines_) {
    std::vector<cv::Point2d> points(line.x.size());
    for (size_t i = 0; i < line.x.size(); ++i) {
      points[i] = DataToPixel(line.x[i], line.y[i]) - origin;
    }
    DrawPolyline(roi, points, line.style);
    if (line.style.marker != Marker::kNone) {
      const size_t every = static_cast<size_t>(std::max(1, line.style.marker_every));
      for (size_t i = 0; i < points.size(); i += every) DrawMarker(roi, points[i], line.style);
    }
    // At most ~400 of the line's own points mark it occupied for the legend's placement.
    const size_t stride = std::max<size_t>(1, points.size() / 400);
    for (size_t i = 0; i < points.size(); i += stride) occupied->push_back(points[i] + origin);
    // Interpolate long segments so the legend also avoids lines between sparse points.
    for (size_t i = 1; i < points.size(); ++i) {
      const double length = cv::norm(points[i] - points[i - 1]);
      if (!std::isfinite(length) || length < 40.0) continue;
      // At most 200 pieces; the length (finite, but up to ~1e308 px for a huge value) is
      // clamped before the conversion to int, which would overflow.
      const int pieces = static_cast<int>(std::min(200.0, length / 20.0));
      for (int k = 1; k < pieces; ++k) {
        occupied->push_back(points[i - 1] + (points[i] - points[i - 1]) * (static_cast<double>(k) / pieces) +
                            origin);
      }
    }
  }
}

void Axes::DrawTexts(cv::Mat* image, const FontSet& fonts,
                     std::vector<cv::Point2d>* occupied) const {
  const double s = fonts.scale;
  for (const TextItem& text : texts_) {
    const cv::Point2d at = DataToPixel(text.x, text.y);
    if (!plot_.contains(cv::Point(static_cast<int>(at.x), static_cast<int>(at.y)))) continue;
    // On a white box, so that the lines under it do not cross the letters.
    const cv::Size size = TextSize(text.text, fonts.annotation);
    const int pad = Px(3, s);
    cv::rectangle(*image,
                  cv::Rect(static_cast<int>(at.x) + Px(8, s) - pad,
                           static_cast<int>(at.y) - size.height / 2 - pad, size.width + 2 * pad,
                           size.height + 2 * pad) & plot_,
                  kWhite, cv::FILLED);
    const cv::Rect box = DrawText(image, text.text, {at.x + Px(8, s), at.y}, fonts.annotation,
                                  text.color, HAlign::kLeft, VAlign::kCenter);
    occupied->push_back({box.x + box.width / 2.0, box.y + box.height / 2.0});
  }
}

void Axes::DrawBarValueLabels(cv::Mat* image, const FontSet& fonts,
                              std::vector<cv::Point2d>* occupied) const {
  const double s = fonts.scale;
  for (const BarItem& bar : bars_) {
    if (bar.value_label.empty()) continue;
    const cv::Point2d top = DataToPixel(bar.x_center, bar.height);
    const double bar_px = DataToPixel(bar.x_center + bar.width / 2.0, bar.height).x -
                          DataToPixel(bar.x_center - bar.width / 2.0, bar.height).x;
    if (!std::isfinite(top.y)) continue;
    const double y = std::max<double>(top.y, plot_.y) - Px(6, s);
    // Vertical when the label is wider than the bar (with 5 % slack).
    const bool vertical = TextSize(bar.value_label, fonts.annotation).width > 1.05 * bar_px;
    DrawText(image, bar.value_label, {top.x, y}, fonts.annotation, kTextColor, HAlign::kCenter,
             VAlign::kBottom, vertical);
    occupied->push_back({top.x, y - 10});
  }
}

int Axes::DrawSpinesAndTicks(cv::Mat* image, const FontSet& fonts) const {
  const double s = fonts.scale;
  const int tick_len = Px(10, s);
  const int gap = Px(10, s);
  const int spine = std::max(1, static_cast<int>(std::lround(1.6 * s)));
  cv::rectangle(*image, plot_, kSpineGrey, spine, cv::LINE_AA);
  const double bottom = plot_.y + plot_.height;
  const std::vector<std::string> x_labels = XTickLabels();
  for (size_t i = 0; i < x_ticks_.major.size(); ++i) {
    const double value = x_ticks_.major[i];
    const double px = DataToPixel(value, y_hi_).x;
    if (px < plot_.x - 1 || px > plot_.x + plot_.width + 1) continue;
    DrawSegment(image, {px, bottom}, {px, bottom + tick_len}, kSpineGrey, spine);
    if (!x_tick_labels_visible_) continue;
    DrawText(image, x_labels[i], {px, bottom + tick_len + gap}, fonts.tick, kTextColor, HAlign::kCenter,
             VAlign::kTop);
  }
  for (double value : y_ticks_.minor) {
    const double py = DataToPixel(x_lo_, value).y;
    DrawSegment(image, {plot_.x - 0.6 * tick_len, py}, {static_cast<double>(plot_.x), py},
                kSpineGrey, std::max(1.0, 0.6 * spine));
  }
  int widest = 0;
  const std::vector<std::string> y_labels = YTickLabels();
  for (size_t i = 0; i < y_ticks_.major.size(); ++i) {
    const double py = DataToPixel(x_lo_, y_ticks_.major[i]).y;
    DrawSegment(image, {static_cast<double>(plot_.x - tick_len), py},
                {static_cast<double>(plot_.x), py}, kSpineGrey, spine);
    const cv::Rect box = DrawText(image, y_labels[i], {plot_.x - tick_len - gap * 0.8, py}, fonts.tick,
                                  kTextColor, HAlign::kRight, VAlign::kCenter);
    widest = std::max(widest, box.width);
  }
  return widest;
}

void Axes::DrawAxisLabelsAndTitle(cv::Mat* image, const FontSet& fonts,
                                  int widest_y_label) const {
  const double s = fonts.scale;
  const int tick_len = Px(10, s);
  const int gap = Px(10, s);
  const double bottom = plot_.y + plot_.height;
  if (!x_label_.empty()) {
    const double y = bottom + tick_len + gap +
                     (x_tick_labels_visible_ ? TextSize("0123456789", fonts.tick).height + gap : 0);
    DrawText(image, x_label_, {plot_.x + plot_.width / 2.0, y}, fonts.label, kTextColor,
             HAlign::kCenter, VAlign::kTop);
  }
  if (!y_label_.empty()) {
    const double x = plot_.x - tick_len - gap * 0.8 - widest_y_label - Px(16, s);
    DrawText(image, y_label_, {x, plot_.y + plot_.height / 2.0}, fonts.label, kTextColor,
             HAlign::kRight, VAlign::kCenter, /*vertical=*/true);
  }
  if (!title_.empty()) {
    DrawText(image, title_, {plot_.x + plot_.width / 2.0, static_cast<double>(plot_.y - gap)},
             fonts.axes_title, kTextColor, HAlign::kCenter, VAlign::kBottom);
  }
}

void Axes::Draw(cv::Mat* image, const FontSet& fonts) const {
  cv::Mat roi = (*image)(plot_);
  DrawSpansAndGrid(&roi, fonts.scale);
  DrawBars(&roi);
  // Pixels the legend should not cover: samples of the lines, the texts, the bar labels.
  std::vector<cv::Point2d> occupied;
  DrawLines(&roi, &occupied);
  DrawTexts(image, fonts, &occupied);
  // Bar value labels may rise above the bars into the plot's headroom.
  DrawBarValueLabels(image, fonts, &occupied);
  const int widest_y_label = DrawSpinesAndTicks(image, fonts);
  DrawAxisLabelsAndTitle(image, fonts, widest_y_label);
  DrawLegend(image, LegendEntries(), plot_, legend_location_, occupied, fonts);
}

Figure::Figure(int width_px, int height_px, int rows, int cols)
    : width_px_(width_px),
      height_px_(height_px),
      rows_(std::max(1, rows)),
      cols_(std::max(1, cols)),
      fonts_(FontSet::ForCanvas({width_px, height_px})),
      axes_(static_cast<size_t>(rows_ * cols_)),
      painters_(static_cast<size_t>(rows_ * cols_)) {
  if (width_px <= 0 || height_px <= 0) throw std::invalid_argument("Figure: empty canvas");
}

Axes& Figure::axes(int row, int col) {
  return axes_.at(static_cast<size_t>(row * cols_ + col));
}

void Figure::SetPainter(int row, int col,
                        std::function<void(cv::Mat*, const cv::Rect&, const FontSet&)> painter) {
  painters_.at(static_cast<size_t>(row * cols_ + col)) = std::move(painter);
}

cv::Rect Figure::Cell(int row, int col) const {
  const double s = fonts_.scale;
  int top = Px(10, s);
  if (!title_.empty()) top += TextSize(title_, fonts_.title).height + Px(26, s);
  const int bottom = Px(6, s);
  std::vector<double> weights = row_weights_;
  weights.resize(static_cast<size_t>(rows_), 1.0);
  double total = 0.0;
  for (double w : weights) total += w;
  double start = 0.0;
  for (int r = 0; r < row; ++r) start += weights[static_cast<size_t>(r)];
  const double usable = height_px_ - top - bottom;
  const int y0 = top + static_cast<int>(std::lround(usable * start / total));
  const int y1 = top + static_cast<int>(std::lround(
                           usable * (start + weights[static_cast<size_t>(row)]) / total));
  const int x0 = width_px_ * col / cols_;
  const int x1 = width_px_ * (col + 1) / cols_;
  return {x0, y0, x1 - x0, y1 - y0};
}

cv::Mat Figure::Render() {
  cv::Mat image(height_px_, width_px_, CV_8UC3, kWhite);
  if (!title_.empty()) {
    DrawText(&image, title_, {width_px_ / 2.0, static_cast<double>(Px(18, fonts_.scale))},
             fonts_.title, kTextColor, HAlign::kCenter, VAlign::kTop);
  }
  for (int col = 0; col < cols_; ++col) {
    int left = 0;
    int right = 0;
    for (int row = 0; row < rows_; ++row) {
      if (painters_[static_cast<size_t>(row * cols_ + col)]) continue;
      left = std::max(left, axes(row, col).RequiredLeftMargin(Cell(row, col), fonts_));
      right = std::max(right, axes(row, col).RequiredRightMargin(fonts_));
    }
    for (int row = 0; row < rows_; ++row) {
      const auto& painter = painters_[static_cast<size_t>(row * cols_ + col)];
      if (painter) {
        painter(&image, Cell(row, col), fonts_);
        continue;
      }
      Axes& a = axes(row, col);
      a.Layout(Cell(row, col), fonts_, left, right);
      a.Draw(&image, fonts_);
    }
  }
  return image;
}

std::string EncodePng(const cv::Mat& image) {
  std::vector<unsigned char> buffer;
  if (!cv::imencode(".png", image, buffer)) throw std::runtime_error("PNG encoding failed");
  return std::string(buffer.begin(), buffer.end());
}

std::string Figure::EncodePng() { return plots::EncodePng(Render()); }

void Figure::SavePng(const std::string& path) { WriteFileAtomically(path, EncodePng()); }

}  // namespace plots
}  // namespace adsbtrack
