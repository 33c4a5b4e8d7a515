// A small matplotlib-like plotting layer on cv::Mat: a Figure holds a grid of Axes; an
// Axes maps data to pixels through linear or log10 scales, draws grid lines, ticks with
// "nice" labels (ticks.h), axis labels with units, a title, a legend box, lines with
// markers and bars. Everything is drawn off-screen; Figure::EncodePng gives the PNG bytes
// and SavePng writes them atomically (core/io/atomic_file.h).
//
// Scale (per axis):  linear  p = p0 + (v - lo) / (hi - lo) * length
//                    log10   p = p0 + (log10 v - log10 lo) / (log10 hi - log10 lo) * length
// with y growing upwards on screen. Values that are NaN, infinite, or <= 0 on a log axis
// are skipped (lines break there). Empty or degenerate data still give valid limits
// (ticks.h SafeRange). With a data aspect a (equal aspect: a = 1), the range of the axis
// with fewer pixels per unit is kept and the other widened until one y unit is a times as
// long on screen as one x unit: a = 1 / cos(latitude) on a longitude / latitude map draws
// a degree of longitude cos(latitude) as long as one of latitude (equirectangular, shapes
// true near that latitude). Tick labels are numbers or, per axis, UTC clock times and
// degrees (tick_formats.h).
//
// Use: add data, then Figure::Render() lays out every Axes (Layout) and draws it (Draw);
// after Render, Axes::DataToPixel gives the pixel of a data point (used by the tests).
#pragma once

#include <opencv2/core.hpp>

#include <functional>
#include <string>
#include <vector>

#include "plots/canvas.h"
#include "plots/tick_formats.h"
#include "plots/ticks.h"

namespace adsbtrack {
namespace plots {

// kOutsideRight puts the legend right of the plot area, top-aligned (the plot narrows).
enum class LegendLocation {
  kBest, kUpperRight, kUpperLeft, kLowerLeft, kLowerRight, kOutsideRight, kNone };

// Font sizes for a canvas, scaled with its size (1 at 1800 x 1100).
struct FontSet {
  Font title, axes_title, label, tick, legend, annotation;
  double scale = 1.0;  // lengths (tick length, paddings, line widths) scale with this
  static FontSet ForCanvas(cv::Size canvas);
};

struct LegendEntry {
  std::string label;
  Style style;
  bool patch = false;  // a filled square (bars) instead of a line sample
};

// Size in pixels of the legend box DrawLegend draws for `entries`.
cv::Size LegendSize(const std::vector<LegendEntry>& entries, const FontSet& fonts);

// Draws a legend box for `entries` inside `plot` at `location` (kBest: the corner that
// covers the fewest of `avoid` pixels). Returns the box.
cv::Rect DrawLegend(cv::Mat* image, const std::vector<LegendEntry>& entries, const cv::Rect& plot,
                    LegendLocation location, const std::vector<cv::Point2d>& avoid,
                    const FontSet& fonts);

class Axes {
 public:
  void SetTitle(std::string title) { title_ = std::move(title); }
  void SetXLabel(std::string label) { x_label_ = std::move(label); }
  void SetYLabel(std::string label) { y_label_ = std::move(label); }
  void SetXLimits(double lo, double hi);
  void SetYLimits(double lo, double hi);
  void SetLogY(bool log_y) { log_y_ = log_y; }
  void SetEqualAspect(bool equal) { data_aspect_ = equal ? 1.0 : 0.0; }
  // Pixels of one y unit per pixel of one x unit (> 0; 0 lets both ranges follow the data).
  void SetDataAspect(double y_px_per_x_px) { data_aspect_ = y_px_per_x_px; }
  // How the tick labels read (tick_formats.h); a clock x axis also gets clock ticks.
  void SetXTickFormat(TickFormat format) { x_format_ = format; }
  void SetYTickFormat(TickFormat format) { y_format_ = format; }
  // Fraction of the data range added on each side when limits are automatic.
  void SetMargins(double x_fraction, double y_fraction);
  // Makes automatic y limits include zero (bar charts).
  void SetYIncludesZero(bool include) { y_includes_zero_ = include; }
  void SetLegend(LegendLocation location) { legend_location_ = location; }
  // Replaces automatic x ticks with these positions and labels (categories).
  void SetXTickLabels(std::vector<double> positions, std::vector<std::string> labels);
  // Hides the x tick labels (stacked panels sharing the x axis of the bottom one).
  void SetXTickLabelsVisible(bool visible) { x_tick_labels_visible_ = visible; }

  // A line (and/or markers) through (x[i], y[i]); sizes must match (the shorter wins).
  // An empty label keeps it out of the legend.
  void Plot(const std::vector<double>& x, const std::vector<double>& y, const std::string& label,
            const Style& style);
  // A bar from y = 0 to `height` centred on `x_center`, `width` in data units, with an
  // optional value label above it (placed vertically when it is wider than the bar).
  void Bar(double x_center, double width, double height, const cv::Scalar& color,
           const std::string& value_label);
  void AddLegendEntry(LegendEntry entry) { extra_legend_.push_back(std::move(entry)); }
  // A band over x in [x_lo, x_hi] and the whole height, under the grid and the data.
  void AddXSpan(double x_lo, double x_hi, const cv::Scalar& color);
  // `text` with its left end at data point (x, y), in the annotation font; the point
  // counts for the automatic limits.
  void AddText(double x, double y, std::string text, const cv::Scalar& color);

  // Lays out inside `cell` (pixels): computes limits, ticks and the plot rectangle. The
  // left margin is at least `min_left_px` so that stacked panels align.
  void Layout(const cv::Rect& cell, const FontSet& fonts, int min_left_px = 0,
              int min_right_px = 0);
  // Left margin this axes needs in `cell` (tick labels and y label).
  int RequiredLeftMargin(const cv::Rect& cell, const FontSet& fonts);
  // Right margin it needs (an outside legend).
  int RequiredRightMargin(const FontSet& fonts) const;
  void Draw(cv::Mat* image, const FontSet& fonts) const;

  // Valid after Layout.
  cv::Point2d DataToPixel(double x, double y) const;
  const cv::Rect& plot_rect() const { return plot_; }
  double x_lo() const { return x_lo_; }
  double x_hi() const { return x_hi_; }
  double y_lo() const { return y_lo_; }
  double y_hi() const { return y_hi_; }
  const Ticks& x_ticks() const { return x_ticks_; }
  const Ticks& y_ticks() const { return y_ticks_; }
  const std::string& x_label() const { return x_label_; }
  const std::string& y_label() const { return y_label_; }
  // The labels drawn at x_ticks().major and y_ticks().major.
  std::vector<std::string> XTickLabels() const;
  std::vector<std::string> YTickLabels() const;

 private:
  struct Line {
    std::vector<double> x, y;
    std::string label;
    Style style;
  };
  struct BarItem {
    double x_center, width, height;
    cv::Scalar color;
    std::string value_label;
  };
  struct XSpan {
    double lo, hi;
    cv::Scalar color;
  };
  struct TextItem {
    double x, y;
    std::string text;
    cv::Scalar color;
  };

  void ComputeLimits();
  void ComputeTicks();
  double ScaleY(double y) const;  // to the scale's unit (log10 on a log axis)
  cv::Rect PlotRectFor(const cv::Rect& cell, const FontSet& fonts, int left, int right) const;
  std::vector<LegendEntry> LegendEntries() const;
  // Draw's steps (axes.cc), in drawing order; `roi` is the image's plot rectangle.
  void DrawSpansAndGrid(cv::Mat* roi, double scale) const;
  void DrawBars(cv::Mat* roi) const;
  void DrawLines(cv::Mat* roi, std::vector<cv::Point2d>* occupied) const;
  void DrawTexts(cv::Mat* image, const FontSet& fonts, std::vector<cv::Point2d>* occupied) const;
  void DrawBarValueLabels(cv::Mat* image, const FontSet& fonts,
                          std::vector<cv::Point2d>* occupied) const;
  int DrawSpinesAndTicks(cv::Mat* image, const FontSet& fonts) const;  // widest y tick label, px
  void DrawAxisLabelsAndTitle(cv::Mat* image, const FontSet& fonts, int widest_y_label) const;

  std::string title_, x_label_, y_label_;
  bool x_fixed_ = false, y_fixed_ = false;
  double x_fixed_lo_ = 0, x_fixed_hi_ = 1, y_fixed_lo_ = 0, y_fixed_hi_ = 1;
  bool log_y_ = false;
  double data_aspect_ = 0.0;
  TickFormat x_format_ = TickFormat::kNumber, y_format_ = TickFormat::kNumber;
  bool y_includes_zero_ = false;
  bool x_tick_labels_visible_ = true;
  double x_margin_ = 0.03, y_margin_ = 0.05;
  LegendLocation legend_location_ = LegendLocation::kBest;
  std::vector<double> x_category_positions_;
  std::vector<std::string> x_category_labels_;
  std::vector<Line> lines_;
  std::vector<BarItem> bars_;
  std::vector<XSpan> x_spans_;
  std::vector<TextItem> texts_;
  std::vector<LegendEntry> extra_legend_;

  // Layout results.
  cv::Rect plot_;
  double x_lo_ = 0, x_hi_ = 1, y_lo_ = 0, y_hi_ = 1;  // data units (not log)
  Ticks x_ticks_, y_ticks_;
};

class Figure {
 public:
  // A canvas of width x height pixels with a rows x cols grid of Axes.
  explicit Figure(int width_px = 1800, int height_px = 1100, int rows = 1, int cols = 1);

  Axes& axes(int row = 0, int col = 0);
  void SetTitle(std::string title) { title_ = std::move(title); }
  // Relative heights of the rows (default all equal).
  void SetRowHeights(std::vector<double> weights) { row_weights_ = std::move(weights); }
  // Replaces the Axes at (row, col) with a custom painter given the cell rectangle.
  void SetPainter(int row, int col,
                  std::function<void(cv::Mat*, const cv::Rect&, const FontSet&)> painter);

  cv::Size size() const { return {width_px_, height_px_}; }
  const FontSet& fonts() const { return fonts_; }
  cv::Mat Render();
  std::string EncodePng();
  void SavePng(const std::string& path);

 private:
  cv::Rect Cell(int row, int col) const;

  int width_px_, height_px_, rows_, cols_;
  FontSet fonts_;
  std::string title_;
  std::vector<double> row_weights_;
  std::vector<Axes> axes_;
  std::vector<std::function<void(cv::Mat*, const cv::Rect&, const FontSet&)>> painters_;
};

// PNG bytes of `image` (cv::imencode); throws std::runtime_error on failure.
std::string EncodePng(const cv::Mat& image);

}  // namespace plots
}  // namespace adsbtrack
