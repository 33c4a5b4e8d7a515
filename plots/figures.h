// The project's figures, each a function of plain data (no file reading here; see
// results_figures.h for the results.json side). Every function returns a Figure whose
// EncodePng()/SavePng() gives the PNG (default 1800 x 1100).
//
//   TrajectoryTopFigure   top view, x east vs y north, equal aspect ratio (km above 3 km
//                         extent), two panels: the whole flight, and a zoom (equal aspect)
//                         on the sharpest turn of the truth, outlined on the first panel.
//                         The truth is drawn underneath, thin and solid, the estimates on
//                         top (TrajectoryDrawOrder), so a filter on the truth stays visible.
//   Trajectory3dFigure    oblique 3D view through cv::projectPoints: back panes with grid,
//                         ticks and labels on x, y, z; the truth's ground track on the floor.
//                         Vertical scale is exaggerated (the box is half as high as wide)
//                         and says so on the z label.
//   Error3dFigure         3D position error |estimate - truth| per time step (paper Fig. 5a),
//                         two panels: every method with raw ADS-B (0-120 m), then the
//                         filters alone on the range FilterErrorRange gives them.
//   RmseBarsFigure        RMSE x, y, z and total, grouped by axis, one bar per method with
//                         its value (paper Fig. 5b). Grouping by axis keeps each method's
//                         colour the one it has in every other figure.
//   RnnSigmasFigure       the observation and process-noise sigmas the RNN chose over time
//                         against the simulator's true noise; process noise on a log axis.
//
// Method colours and names are fixed per method name (MethodStyle), so a method looks the
// same in every figure.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "plots/axes.h"

namespace adsbtrack {
namespace plots {

enum class SeriesKind { kTruth, kObservation, kEstimate };

// One trajectory in the grid frame (x east, y north, z up; metres). NaN entries are gaps.
struct Series {
  std::string method;  // "truth", "raw", "empirical", "rnn", ... (chooses style and name)
  SeriesKind kind = SeriesKind::kEstimate;
  std::vector<double> t_s, x_m, y_m, z_m;
};

struct ErrorSeries {
  std::string method;
  std::vector<double> t_s, error_3d_m;
};

struct MethodRmse {
  std::string method;
  double rmse_x_m = 0.0, rmse_y_m = 0.0, rmse_z_m = 0.0, rmse_total_m = 0.0;
};

// The sigmas in force at each step (any vector may be empty: that curve is dropped).
struct SigmaHistory {
  std::string method = "rnn";
  std::vector<double> t_s;
  std::array<std::vector<double>, 3> r_sigma_pos_m;     // observation noise x, y, z
  std::array<std::vector<double>, 3> r_sigma_vel_mps;   // observation noise vx, vy, vz
  std::array<std::vector<double>, 3> sigma_vw;          // CV process noise, m s^-1.5
  std::array<std::vector<double>, 3> sigma_jw;          // CJ process noise, m s^-3.5
  std::vector<double> noise_sigma_h_m, noise_sigma_v_m, noise_sigma_vel_mps;  // truth
};

// The order the trajectory views draw `tracks` in (indices): observations, then the truth,
// then the estimates on top.
std::vector<size_t> TrajectoryDrawOrder(const std::vector<Series>& tracks);

// The truth's style in the top view: under the estimates, thinner and lighter than they are.
Style TruthUnderlayStyle();

// A two-panel map's zoom window (whole flight left, zoom right, in `figure`): its half width
// and height [m], about 300 m across on a 26 km flight (0.006 of the horizontal extent
// `span_m`, at least 150 m each side; the estimates lie within metres of the truth and of each
// other, which a window of kilometres drew as one line), in the aspect ratio of the zoom
// panel's plot area, so that its outline on the whole-flight panel is what the zoom shows.
cv::Size2d ZoomHalfSizeM(const Figure& figure, double span_m);

// Sets `zoom`'s limits to [x0, x1] x [y0, y1], outlines that box in grey on `full` and titles
// the zoom panel.
void ShowZoomBox(double x0, double x1, double y0, double y1, Axes* full, Axes* zoom);

struct AxisRange {
  double lo = 0.0, hi = 1.0;
};

// The y range of error_3d.png's filter panel: [0, 1.1 x the largest 99th percentile of a
// filter's error], every method but the observations ("raw", SeriesKind::kObservation's
// method) counted. The 1 % above it (the first steps, initialised from the first message)
// runs off the top. [0, 1] without a finite filter error.
AxisRange FilterErrorRange(const std::vector<ErrorSeries>& errors);

// Display name for a method key ("rnn" -> "RNN-IMM-KF"); unknown keys pass through.
std::string MethodDisplayName(const std::string& method);
// Line style of a method; `index` picks a palette colour for unknown methods.
Style MethodStyle(const std::string& method, size_t index);

Figure TrajectoryTopFigure(const std::vector<Series>& tracks, const std::string& title,
                           cv::Size size = {1800, 1100});
Figure Trajectory3dFigure(const std::vector<Series>& tracks, const std::string& title,
                          cv::Size size = {1800, 1100});
Figure Error3dFigure(const std::vector<ErrorSeries>& errors, const std::string& title,
                     cv::Size size = {1800, 1100});
Figure RmseBarsFigure(const std::vector<MethodRmse>& rmse, const std::string& title,
                      cv::Size size = {1800, 1100});
Figure RnnSigmasFigure(const SigmaHistory& sigmas, const std::string& title,
                       cv::Size size = {1800, 1100});

// Draws the oblique 3D view of `tracks` into `cell` (trajectory_3d.cc).
void DrawTrajectory3d(cv::Mat* image, const cv::Rect& cell, const FontSet& fonts,
                      const std::vector<Series>& tracks);

}  // namespace plots
}  // namespace adsbtrack
