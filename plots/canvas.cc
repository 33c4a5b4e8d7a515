#include "plots/canvas.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace adsbtrack {
namespace plots {
namespace {

constexpr int kShiftBits = 4;
constexpr double kShiftScale = 1 << kShiftBits;

// Pixel coordinates far outside any image (data far outside a zoomed axis) are clamped to
// +-2^20 px before the conversion to 28.4 fixed point, which would overflow int.
constexpr double kMaxPixel = 1 << 20;

cv::Point Fixed(cv::Point2d p) {
  return {static_cast<int>(std::lround(std::clamp(p.x, -kMaxPixel, kMaxPixel) * kShiftScale)),
          static_cast<int>(std::lround(std::clamp(p.y, -kMaxPixel, kMaxPixel) * kShiftScale))};
}

bool Finite(cv::Point2d p) { return std::isfinite(p.x) && std::isfinite(p.y); }

int Thickness(double width_px) { return std::max(1, static_cast<int>(std::lround(width_px))); }

// Blends `color` into `image` through the 8-bit coverage mask `alpha` placed at `origin`.
void BlendMask(cv::Mat* image, const cv::Mat& alpha, cv::Point origin, const cv::Scalar& color) {
  const cv::Rect target = cv::Rect(origin, alpha.size()) & cv::Rect(0, 0, image->cols, image->rows);
  if (target.empty()) return;
  for (int r = target.y; r < target.y + target.height; ++r) {
    auto* row = image->ptr<cv::Vec3b>(r);
    const auto* mask_row = alpha.ptr<unsigned char>(r - origin.y);
    for (int c = target.x; c < target.x + target.width; ++c) {
      const double a = mask_row[c - origin.x] / 255.0;
      if (a <= 0.0) continue;
      for (int k = 0; k < 3; ++k) {
        row[c][k] = cv::saturate_cast<unsigned char>((1.0 - a) * row[c][k] + a * color[k]);
      }
    }
  }
}

}  // namespace

cv::Scalar Rgb(unsigned rgb) {
  return cv::Scalar(rgb & 0xFFu, (rgb >> 8) & 0xFFu, (rgb >> 16) & 0xFFu);
}

const std::vector<cv::Scalar>& Palette() {
  static const std::vector<cv::Scalar> kPalette = {
      okabe_ito::kBlack,      okabe_ito::kOrange, okabe_ito::kSkyBlue,
      okabe_ito::kBluishGreen, okabe_ito::kBlue,  okabe_ito::kVermillion,
      okabe_ito::kReddishPurple, okabe_ito::kYellow};
  return kPalette;
}

cv::Scalar PaletteColor(size_t index) { return Palette()[index % Palette().size()]; }

cv::Size TextSize(const std::string& text, const Font& font) {
  int baseline = 0;
  const cv::Size size = cv::getTextSize(text, font.face, font.scale, font.thickness, &baseline);
  return {size.width, size.height + baseline};
}

cv::Rect DrawText(cv::Mat* image, const std::string& text, cv::Point2d anchor, const Font& font,
                  const cv::Scalar& color, HAlign h_align, VAlign v_align, bool vertical) {
  if (text.empty()) return {};
  int baseline = 0;
  const cv::Size ink = cv::getTextSize(text, font.face, font.scale, font.thickness, &baseline);
  const int pad = font.thickness + 2;
  // Render the coverage mask horizontally, rotate if needed, then place and blend.
  cv::Mat mask = cv::Mat::zeros(ink.height + baseline + 2 * pad, ink.width + 2 * pad, CV_8U);
  cv::putText(mask, text, cv::Point(pad, pad + ink.height), font.face, font.scale,
              cv::Scalar(255), font.thickness, cv::LINE_AA);
  // Cap-height centre within the mask, for VAlign::kCenter.
  double cap_center = pad + ink.height / 2.0;
  if (vertical) {
    cv::rotate(mask, mask, cv::ROTATE_90_COUNTERCLOCKWISE);
    // After rotation the text's vertical axis is the mask's x axis.
    cap_center = pad + ink.height / 2.0;
  }
  const double w = mask.cols;
  const double h = mask.rows;
  double x0 = anchor.x;
  double y0 = anchor.y;
  if (!vertical) {
    if (h_align == HAlign::kCenter) x0 -= w / 2.0;
    if (h_align == HAlign::kRight) x0 -= w - pad;
    if (h_align == HAlign::kLeft) x0 -= pad;
    if (v_align == VAlign::kTop) y0 -= pad;
    if (v_align == VAlign::kCenter) y0 -= cap_center;
    if (v_align == VAlign::kBottom) y0 -= h - pad;
  } else {
    // Horizontal alignment of a vertical label refers to its box: kCenter centres the
    // cap height on the anchor, which keeps rotated labels optically centred.
    if (h_align == HAlign::kCenter) x0 -= cap_center;
    if (h_align == HAlign::kRight) x0 -= w - pad;
    if (h_align == HAlign::kLeft) x0 -= pad;
    if (v_align == VAlign::kTop) y0 -= pad;
    if (v_align == VAlign::kCenter) y0 -= h / 2.0;
    if (v_align == VAlign::kBottom) y0 -= h - pad;
  }
  const cv::Point origin(static_cast<int>(std::lround(x0)), static_cast<int>(std::lround(y0)));
  BlendMask(image, mask, origin, color);
  return {origin.x + pad, origin.y + pad, mask.cols - 2 * pad, mask.rows - 2 * pad};
}

bool ClipSegment(const cv::Rect2d& bounds, cv::Point2d* a, cv::Point2d* b) {
  const double dx = b->x - a->x;
  const double dy = b->y - a->y;
  double t0 = 0.0;
  double t1 = 1.0;
  const double p[4] = {-dx, dx, -dy, dy};
  const double q[4] = {a->x - bounds.x, bounds.x + bounds.width - a->x, a->y - bounds.y,
                       bounds.y + bounds.height - a->y};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0.0) {
      if (q[i] < 0.0) return false;
      continue;
    }
    const double t = q[i] / p[i];
    if (p[i] < 0.0) {
      t0 = std::max(t0, t);
    } else {
      t1 = std::min(t1, t);
    }
    if (t0 > t1) return false;
  }
  const cv::Point2d start = *a;
  *a = start + t0 * cv::Point2d(dx, dy);
  *b = start + t1 * cv::Point2d(dx, dy);
  return true;
}

void DrawSegment(cv::Mat* image, cv::Point2d a, cv::Point2d b, const cv::Scalar& color,
                 double width_px) {
  if (!Finite(a) || !Finite(b)) return;
  const double margin = 4.0 * width_px + 4.0;
  const cv::Rect2d bounds(-margin, -margin, image->cols + 2 * margin, image->rows + 2 * margin);
  if (!ClipSegment(bounds, &a, &b)) return;
  cv::line(*image, Fixed(a), Fixed(b), color, Thickness(width_px), cv::LINE_AA, kShiftBits);
}

void DrawPolyline(cv::Mat* image, const std::vector<cv::Point2d>& points, const Style& style) {
  if (style.line == LineStyle::kNone) return;
  // Dash pattern in pixels: on, off.
  double on = 0.0;
  double off = 0.0;
  if (style.line == LineStyle::kDashed) {
    on = 5.0 * style.width_px + 6.0;
    off = 3.0 * style.width_px + 4.0;
  } else if (style.line == LineStyle::kDotted) {
    on = 0.01;
    off = 2.5 * style.width_px + 2.0;
  }
  const bool patterned = on > 0.0;
  double phase = 0.0;  // distance into the current on+off period
  for (size_t i = 1; i < points.size(); ++i) {
    const cv::Point2d a = points[i - 1];
    const cv::Point2d b = points[i];
    if (!Finite(a) || !Finite(b)) {
      phase = 0.0;
      continue;
    }
    if (!patterned) {
      DrawSegment(image, a, b, style.color, style.width_px);
      continue;
    }
    const double length = cv::norm(b - a);
    if (length > 4.0 * (image->cols + image->rows)) {
      DrawSegment(image, a, b, style.color, style.width_px);  // off-image: no pattern
      continue;
    }
    double s = 0.0;
    const cv::Point2d direction = length > 0.0 ? (b - a) / length : cv::Point2d(0, 0);
    while (s < length) {
      const double period = on + off;
      const bool drawing = phase < on;
      const double remaining = drawing ? on - phase : period - phase;
      const double piece = std::min(remaining, length - s);
      if (drawing) {
        const cv::Point2d p0 = a + s * direction;
        const cv::Point2d p1 = a + (s + piece) * direction;
        if (style.line == LineStyle::kDotted) {
          cv::circle(*image, Fixed(p0), static_cast<int>(std::lround(0.6 * style.width_px *
                                                                     kShiftScale)),
                     style.color, cv::FILLED, cv::LINE_AA, kShiftBits);
        } else {
          DrawSegment(image, p0, p1, style.color, style.width_px);
        }
      }
      s += piece;
      phase += piece;
      if (phase >= period - 1e-12) phase = 0.0;
    }
  }
}

void DrawMarker(cv::Mat* image, cv::Point2d center, const Style& style) {
  if (!Finite(center) || style.marker == Marker::kNone) return;
  if (center.x < -50 || center.y < -50 || center.x > image->cols + 50 ||
      center.y > image->rows + 50) {
    return;
  }
  const double r = style.marker_px;
  auto poly = [&](std::vector<cv::Point2d> corners) {
    std::vector<cv::Point> fixed;
    for (const cv::Point2d& c : corners) fixed.push_back(Fixed(center + c));
    cv::fillConvexPoly(*image, fixed, style.color, cv::LINE_AA, kShiftBits);
  };
  switch (style.marker) {
    case Marker::kCircle:
      cv::circle(*image, Fixed(center), static_cast<int>(std::lround(r * kShiftScale)),
                 style.color, cv::FILLED, cv::LINE_AA, kShiftBits);
      break;
    case Marker::kSquare:
      poly({{-0.85 * r, -0.85 * r}, {0.85 * r, -0.85 * r}, {0.85 * r, 0.85 * r},
            {-0.85 * r, 0.85 * r}});
      break;
    case Marker::kTriangle:
      poly({{0.0, -1.15 * r}, {r, 0.75 * r}, {-r, 0.75 * r}});
      break;
    case Marker::kDiamond:
      poly({{0.0, -1.2 * r}, {r, 0.0}, {0.0, 1.2 * r}, {-r, 0.0}});
      break;
    case Marker::kCross:
      DrawSegment(image, center + cv::Point2d(-r, -r), center + cv::Point2d(r, r), style.color,
                  std::max(2.0, 0.35 * r));
      DrawSegment(image, center + cv::Point2d(-r, r), center + cv::Point2d(r, -r), style.color,
                  std::max(2.0, 0.35 * r));
      break;
    case Marker::kNone:
      break;
  }
}

}  // namespace plots
}  // namespace adsbtrack
