#include "plots/figures.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace adsbtrack {
namespace plots {
namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();

double ColorDistance(const cv::Vec3b& pixel, const cv::Scalar& color) {
  double d = 0.0;
  for (int k = 0; k < 3; ++k) d = std::max(d, std::fabs(pixel[k] - color[k]));
  return d;
}

int CountColor(const cv::Mat& image, const cv::Scalar& color, double tolerance) {
  int count = 0;
  for (int r = 0; r < image.rows; ++r) {
    for (int c = 0; c < image.cols; ++c) {
      if (ColorDistance(image.at<cv::Vec3b>(r, c), color) < tolerance) ++count;
    }
  }
  return count;
}

std::vector<Series> Circle(size_t n) {
  Series truth{"truth", SeriesKind::kTruth, {}, {}, {}, {}};
  Series rnn{"rnn", SeriesKind::kEstimate, {}, {}, {}, {}};
  for (size_t i = 0; i < n; ++i) {
    const double t = static_cast<double>(i);
    const double a = t / static_cast<double>(n) * 2.0 * 3.14159265358979;
    truth.t_s.push_back(t);
    truth.x_m.push_back(4000.0 * std::cos(a));
    truth.y_m.push_back(2500.0 * std::sin(a));
    truth.z_m.push_back(300.0 + 100.0 * std::sin(2.0 * a));
    rnn.t_s.push_back(t);
    rnn.x_m.push_back(truth.x_m.back() + 30.0);
    rnn.y_m.push_back(truth.y_m.back());
    rnn.z_m.push_back(i == n / 2 ? kNaN : truth.z_m.back());
  }
  return {truth, rnn};
}

TEST(MethodStyle, FixedColoursFromTheOkabeItoPalette) {
  EXPECT_EQ(MethodStyle("rnn", 0).color, okabe_ito::kVermillion);
  EXPECT_EQ(MethodStyle("truth", 3).color, okabe_ito::kBlack);
  EXPECT_EQ(MethodStyle("oracle", 9).color, okabe_ito::kBluishGreen);
  for (size_t i = 0; i < 20; ++i) {
    const cv::Scalar color = MethodStyle("some-new-method", i).color;
    bool in_palette = false;
    for (const cv::Scalar& p : Palette()) in_palette = in_palette || p == color;
    EXPECT_TRUE(in_palette);
  }
  EXPECT_EQ(MethodDisplayName("rnn"), "RNN-IMM-KF");
  EXPECT_EQ(MethodDisplayName("mine"), "mine");
}

TEST(Figures, TrajectoryViewsDrawEverySeries) {
  const std::vector<Series> tracks = Circle(400);
  const cv::Mat top = TrajectoryTopFigure(tracks, "top").Render();
  const cv::Mat oblique = Trajectory3dFigure(tracks, "3d").Render();
  for (const cv::Mat& image : {top, oblique}) {
    EXPECT_EQ(image.size(), cv::Size(1800, 1100));
    EXPECT_GT(CountColor(image, okabe_ito::kVermillion, 30.0), 1000);
  }
  EXPECT_GT(CountColor(top, TruthUnderlayStyle().color, 30.0), 1000);
  EXPECT_GT(CountColor(oblique, okabe_ito::kBlack, 30.0), 1000);
}

TEST(Figures, TrajectoryViewsDrawTheTruthFirstAndTheEstimatesOnTop) {
  std::vector<Series> tracks = Circle(400);
  Series raw = tracks[1];
  raw.method = "raw";
  raw.kind = SeriesKind::kObservation;
  tracks.push_back(raw);
  const std::vector<size_t> order = TrajectoryDrawOrder(tracks);  // truth, rnn, raw
  ASSERT_EQ(order.size(), 3u);
  EXPECT_EQ(order[0], 2u);  // the observations
  EXPECT_EQ(order[1], 0u);  // the truth
  EXPECT_EQ(order[2], 1u);  // the estimate, on top
  EXPECT_LT(TruthUnderlayStyle().width_px, MethodStyle("empirical", 0).width_px);
}

TEST(Figures, TrajectoryTopShowsAnEstimateLyingOnTheTruth) {
  std::vector<Series> tracks = Circle(400);
  tracks[1].x_m = tracks[0].x_m;  // the estimate exactly on the truth
  tracks[1].y_m = tracks[0].y_m;
  Figure figure = TrajectoryTopFigure(tracks, "top");
  const cv::Mat image = figure.Render();
  // Midway along the truth in the whole-flight panel, and at the zoom's centre: the
  // estimate's colour, not the truth's.
  int on_estimate = 0, checked = 0;
  for (size_t i = 10; i < 400; i += 20) {
    const cv::Point2d p = figure.axes(0, 0).DataToPixel(tracks[0].x_m[i] * 1e-3,
                                                         tracks[0].y_m[i] * 1e-3);
    const cv::Vec3b pixel =
        image.at<cv::Vec3b>(static_cast<int>(std::lround(p.y)), static_cast<int>(std::lround(p.x)));
    ++checked;
    on_estimate += ColorDistance(pixel, okabe_ito::kVermillion) < 40.0;
  }
  EXPECT_GE(on_estimate, checked * 9 / 10) << on_estimate << " of " << checked;
}

TEST(Figures, Error3dDrawsOneLinePerMethod) {
  ErrorSeries raw{"raw", {}, {}};
  ErrorSeries oracle{"oracle", {}, {}};
  for (int i = 0; i < 800; ++i) {
    raw.t_s.push_back(i);
    raw.error_3d_m.push_back(20.0 + 10.0 * std::sin(i * 0.1));
    oracle.t_s.push_back(i);
    oracle.error_3d_m.push_back(i % 97 == 0 ? kNaN : 4.0 + std::cos(i * 0.05));
  }
  Figure figure = Error3dFigure({raw, oracle}, "error");
  const cv::Mat image = figure.Render();
  EXPECT_GT(CountColor(image, okabe_ito::kSkyBlue, 30.0), 1000);
  EXPECT_GT(CountColor(image, okabe_ito::kBluishGreen, 30.0), 1000);
  // The oracle line near 4 m: its pixel at t = 400 carries its colour.
  const Axes& axes = figure.axes();
  const cv::Point2d p = axes.DataToPixel(400.0, 4.0 + std::cos(400 * 0.05));
  EXPECT_LT(ColorDistance(image.at<cv::Vec3b>(static_cast<int>(std::lround(p.y)),
                                              static_cast<int>(std::lround(p.x))),
                          okabe_ito::kBluishGreen),
            40.0);
  EXPECT_LE(axes.y_lo(), 0.0);  // error axis starts at zero
}

// Raw ADS-B errors reach 120 m, the filters' 20 m: the filter panel's range is the filters'.
TEST(Figures, Error3dFilterPanelRangeIsSetByTheFiltersNotByRaw) {
  ErrorSeries raw{"raw", {}, {}};
  ErrorSeries empirical{"empirical", {}, {}};
  ErrorSeries rnn{"rnn", {}, {}};
  for (int i = 0; i < 1000; ++i) {
    raw.t_s.push_back(i);
    raw.error_3d_m.push_back(60.0 + 60.0 * std::sin(i * 0.37));
    empirical.t_s.push_back(i);
    // The first steps at the first message's error, as a filter starts.
    empirical.error_3d_m.push_back(i < 3 ? 65.0 : 4.0 + 3.0 * std::sin(i * 0.1));
    rnn.t_s.push_back(i);
    rnn.error_3d_m.push_back(i < 3 ? 65.0 : 3.0 + 5.0 * std::fabs(std::cos(i * 0.05)));
  }
  const AxisRange range = FilterErrorRange({raw, empirical, rnn});
  EXPECT_EQ(range.lo, 0.0);
  EXPECT_GE(range.hi, 8.0);   // the rnn's largest steady error is visible
  EXPECT_LE(range.hi, 10.0);  // neither raw (120 m) nor the first steps (65 m) set it
  Figure figure = Error3dFigure({raw, empirical, rnn}, "error");
  figure.Render();
  EXPECT_DOUBLE_EQ(figure.axes(1, 0).y_hi(), range.hi);
  EXPECT_GE(figure.axes(0, 0).y_hi(), 119.0);  // the panel with raw shows all of it
  EXPECT_EQ(FilterErrorRange({raw}).hi, 1.0);  // no filter: a valid default
}

TEST(Figures, RmseBarsHaveTheMethodColourAndHeight) {
  const std::vector<MethodRmse> rmse = {{"raw", 20.0, 21.0, 14.0, 18.6},
                                        {"rnn", 3.0, 3.2, 2.0, 2.8}};
  Figure figure = RmseBarsFigure(rmse, "bars");
  const cv::Mat image = figure.Render();
  const Axes& axes = figure.axes();
  // Group "total" is at x = 3; raw is the left bar, rnn the right one.
  const double bar_width = 0.82 / 2.0;
  const cv::Point2d raw_mid = axes.DataToPixel(3.0 - bar_width / 2.0, 18.6 / 2.0);
  const cv::Point2d rnn_mid = axes.DataToPixel(3.0 + bar_width / 2.0, 2.8 / 2.0);
  auto pixel = [&](cv::Point2d p) {
    return image.at<cv::Vec3b>(static_cast<int>(std::lround(p.y)), static_cast<int>(std::lround(p.x)));
  };
  EXPECT_LT(ColorDistance(pixel(raw_mid), okabe_ito::kSkyBlue), 5.0);
  EXPECT_LT(ColorDistance(pixel(rnn_mid), okabe_ito::kVermillion), 5.0);
  // Above the rnn bar's top: not the bar colour.
  EXPECT_GT(ColorDistance(pixel(axes.DataToPixel(3.0 + bar_width / 2.0, 2.8 + 0.6)),
                          okabe_ito::kVermillion),
            100.0);
}

TEST(Figures, RnnSigmasUseALogAxisForProcessNoise) {
  SigmaHistory history;
  for (int i = 0; i < 300; ++i) {
    history.t_s.push_back(i);
    for (size_t a = 0; a < 3; ++a) {
      history.r_sigma_pos_m[a].push_back(10.0 + a);
      history.r_sigma_vel_mps[a].push_back(1.0 + 0.1 * a);
      history.sigma_vw[a].push_back(0.5 * (1.0 + a));
      history.sigma_jw[a].push_back(i == 10 ? kNaN : 1e-3 * (1.0 + a));
    }
    history.noise_sigma_h_m.push_back(12.0);
  }
  Figure figure = RnnSigmasFigure(history, "sigmas");
  const cv::Mat image = figure.Render();
  EXPECT_EQ(image.size(), cv::Size(1800, 1100));
  const Axes& process = figure.axes(2, 0);
  EXPECT_LE(process.y_lo(), 1e-3);
  EXPECT_GE(process.y_hi(), 1.5);
  for (double v : process.y_ticks().major) {
    EXPECT_NEAR(std::log10(v), std::round(std::log10(v)), 1e-9);
  }
}

TEST(Figures, EmptyInputsStillRender) {
  EXPECT_NO_THROW(TrajectoryTopFigure({}, "empty").Render());
  EXPECT_NO_THROW(Trajectory3dFigure({}, "empty").Render());
  EXPECT_NO_THROW(Error3dFigure({}, "empty").Render());
  EXPECT_NO_THROW(RmseBarsFigure({}, "empty").Render());
  EXPECT_NO_THROW(RnnSigmasFigure(SigmaHistory(), "empty").Render());
  Series one{"truth", SeriesKind::kTruth, {0.0}, {5.0}, {5.0}, {100.0}};
  EXPECT_NO_THROW(TrajectoryTopFigure({one}, "one point").Render());
  EXPECT_NO_THROW(Trajectory3dFigure({one}, "one point").Render());
}

}  // namespace
}  // namespace plots
}  // namespace adsbtrack
