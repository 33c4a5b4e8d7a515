#include "core/track/kf6d.h"

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/util/errors.h"

namespace adsbtrack {
namespace {

using Matrix6d = Eigen::Matrix<double, 6, 6>;

constexpr int kRollingWindow = 17;
constexpr double kRejectSigma = 3.0;
constexpr double kInitialVariance = 1e5;

// Sample standard deviation (ddof 1) of v_i - mean(v_{i-w+1..i}) over i >= w - 1, of the
// finite values of `values` (a NaN one is an unobserved velocity: left out, as pandas does).
double RollingResidualStd(const std::vector<double>& values, int window) {
  std::vector<double> v;
  v.reserve(values.size());
  for (const double x : values) {
    if (std::isfinite(x)) v.push_back(x);
  }
  const int n = static_cast<int>(v.size());
  if (n < 2) return 0.0;
  window = std::min(window, n - 1);
  window = std::max(window, 1);
  std::vector<double> residuals;
  residuals.reserve(static_cast<size_t>(n));
  double sum = 0.0;
  for (int i = 0; i < n; ++i) {
    sum += v[static_cast<size_t>(i)];
    if (i >= window) sum -= v[static_cast<size_t>(i - window)];
    if (i >= window - 1) residuals.push_back(v[static_cast<size_t>(i)] - sum / window);
  }
  if (residuals.size() < 2) return 0.0;
  double mean = 0.0;
  for (double r : residuals) mean += r;
  mean /= static_cast<double>(residuals.size());
  double squares = 0.0;
  for (double r : residuals) squares += (r - mean) * (r - mean);
  return std::sqrt(squares / static_cast<double>(residuals.size() - 1));
}

// One step of traffic's filter over dt_s (negative: backward): predict with F(dt) and
// Q(dt), the chi-square fault test and per-component replacement, Joseph-form update.
// Returns true when every component of the message was replaced (nothing of it used).
bool Kf6dStep(double dt_s, const Kf6dNoise& noise, const Vector6d& obs, Vector6d* x_io,
              Matrix6d* p_io) {
  Vector6d& x = *x_io;
  Matrix6d& p = *p_io;
  bool gated = false;
  const Matrix6d a = Kf6dTransition(dt_s);
  const Vector6d x_pre = a * x;
  const Matrix6d p_pre = a * p * a.transpose() + Kf6dProcessNoise(noise.q, dt_s);
  Vector6d z = obs;
  Matrix6d h = Matrix6d::Identity();
  // An unobserved (NaN) component is replaced by the prediction, as a faulty one below.
  for (int j = 0; j < 6; ++j) {
    if (std::isfinite(z(j))) continue;
    z(j) = x_pre(j);
    h(j, j) = 0.0;
  }
  Vector6d nu = z - x_pre;
  Matrix6d s = h * p_pre * h.transpose() + noise.r;
  Vector6d s_inv_nu = s.ldlt().solve(nu);
  if (nu.dot(s_inv_nu) > kRejectSigma * kRejectSigma * 6.0) {
    // Per-component fault replacement, as traffic: (S^-1 nu)_j nu_j above 3^2.
    bool any = false;
    for (int j = 0; j < 6; ++j) {
      if (s_inv_nu(j) * nu(j) > kRejectSigma * kRejectSigma) {
        z(j) = x_pre(j);
        h(j, j) = 0.0;
        any = true;
      }
    }
    if (any) {
      nu = z - x_pre;
      s = h * p_pre * h.transpose() + noise.r;
    }
    gated = h.diagonal().isZero();
  }
  // K = P H^T S^-1 (S symmetric positive definite: R alone is).
  const Matrix6d k_gain = s.ldlt().solve(h * p_pre).transpose();
  x = x_pre + k_gain * nu;
  const Matrix6d i_kh = Matrix6d::Identity() - k_gain * h;
  p = i_kh * p_pre * i_kh.transpose() + k_gain * noise.r * k_gain.transpose();
  p = 0.5 * (p + p.transpose());
  return gated;
}

// The observation with its unobserved (NaN) components 0: the start (their variance is
// kInitialVariance's, as every component's).
Vector6d Observed(const Vector6d& obs) {
  return obs.unaryExpr([](double v) { return std::isfinite(v) ? v : 0.0; });
}

// Whether a step left a usable state: an interval no filter can cover (1e80 s between two
// stamps the readers accept) overflows the prediction to Inf or NaN.
bool IsFiniteState(const Vector6d& x, const Matrix6d& p) { return x.allFinite() && p.allFinite(); }

// The step from sample k - 1 to k (k >= 1), s.
double StepS(const CartesianTrack& track, size_t k, Kf6dDt dt) {
  return dt == Kf6dDt::kUnit ? 1.0 : track.samples[k].t_s - track.samples[k - 1].t_s;
}

}  // namespace

Kf6dDt ParseKf6dDt(const std::string& text) {
  if (text == "real") return Kf6dDt::kReal;
  if (text == "unit") return Kf6dDt::kUnit;
  throw UsageError("--kf6d_dt must be real or unit (got '" + text + "')");
}

const char* Kf6dDtName(Kf6dDt dt) { return dt == Kf6dDt::kUnit ? "unit" : "real"; }

Matrix6d Kf6dTransition(double dt_s) {
  Matrix6d a = Matrix6d::Identity();
  for (int i = 0; i < 3; ++i) a(i, i + 3) = dt_s;
  return a;
}

Matrix6d Kf6dProcessNoise(const Matrix6d& q1, double dt_s) {
  const double dt = std::fabs(dt_s);
  Vector6d d;
  d << dt * dt, dt * dt, dt * dt, dt, dt, dt;
  return d.asDiagonal() * q1 * d.asDiagonal();
}

Kf6dNoise Kf6dNoiseFromTrack(const CartesianTrack& track) {
  Kf6dNoise noise;
  std::vector<double> component(track.samples.size());
  for (int j = 0; j < 6; ++j) {
    for (size_t k = 0; k < track.samples.size(); ++k) component[k] = track.samples[k].obs(j);
    const double sd = RollingResidualStd(component, kRollingWindow);
    noise.r(j, j) = std::max(sd * sd, 1e-12);
  }
  const double scale[6] = {0.25, 0.25, 0.25, 1.0, 1.0, 1.0};
  for (int j = 0; j < 6; ++j) noise.q(j, j) = 0.1 * scale[j] * noise.r(j, j);
  for (int i = 0; i < 3; ++i) {
    noise.q(i, i + 3) = noise.q(i + 3, i) = 0.5 * noise.q(i + 3, i + 3);
  }
  return noise;
}

void RunKf6d(const CartesianTrack& track, Kf6dDt dt, FilterRun* run, RowProgress* progress,
             Kf6dNoise* noise_out) {
  const size_t n = track.samples.size();
  *run = FilterRun();
  run->rows.resize(n);
  const Kf6dNoise noise = Kf6dNoiseFromTrack(track);
  if (noise_out != nullptr) *noise_out = noise;
  Vector6d x = Vector6d::Zero();
  Matrix6d p = kInitialVariance * Matrix6d::Identity();
  for (size_t k = 0; k < n; ++k) {
    const CartesianSample& sample = track.samples[k];
    EstimateRow& row = run->rows[k];
    row.t_s = sample.t_s;
    row.mu.setConstant(kNaN);
    if (k == 0) {
      x = Observed(sample.obs);
      row.reinitialised = true;
    } else {
      row.gated = Kf6dStep(StepS(track, k, dt), noise, sample.obs, &x, &p);
      if (row.gated) ++run->events.gated_messages;
      if (!IsFiniteState(x, p)) {  // started again at this message, as at the first
        x = Observed(sample.obs);
        p = kInitialVariance * Matrix6d::Identity();
        row.gated = false;
        row.reinitialised = true;
      }
    }
    row.state = x;
    row.variance = p.diagonal();
    if (!EstimateIsFinite(row)) ThrowNonFiniteRestart(sample.t_s);
    if (progress != nullptr) progress->RowsFinished(k + 1);
  }
  if (progress != nullptr) progress->Publish(n);
}

FilterRun RunKf6d(const CartesianTrack& track, Kf6dDt dt, Kf6dNoise* noise) {
  FilterRun run;
  RunKf6d(track, dt, &run, nullptr, noise);
  return run;
}

void RunKf6dSmoother(const CartesianTrack& track, Kf6dDt dt, FilterRun* run,
                     RowProgress* progress) {
  const size_t n = track.samples.size();
  *run = FilterRun();
  run->rows.resize(n);
  if (n == 0) {
    if (progress != nullptr) progress->Publish(0);
    return;
  }
  const Kf6dNoise noise = Kf6dNoiseFromTrack(track);
  std::vector<Vector6d> x_forward(n);
  std::vector<Matrix6d> p_forward(n);
  {
    Vector6d x = Observed(track.samples[0].obs);
    Matrix6d p = kInitialVariance * Matrix6d::Identity();
    for (size_t k = 0; k < n; ++k) {
      if (k > 0 && Kf6dStep(StepS(track, k, dt), noise, track.samples[k].obs, &x, &p)) {
        ++run->events.gated_messages;
        run->rows[k].gated = true;
      }
      if (!IsFiniteState(x, p)) {
        x = Observed(track.samples[k].obs);
        p = kInitialVariance * Matrix6d::Identity();
        run->rows[k].reinitialised = true;
      }
      x_forward[k] = x;
      p_forward[k] = p;
    }
  }
  // Backward pass over rows n-1 .. 0 (aligned: the estimate kept at k has used row k),
  // from the forward pass's last state with 100 times its covariance; fused at every row.
  Vector6d x = x_forward[n - 1];
  Matrix6d p = 100.0 * p_forward[n - 1];
  for (size_t k = n; k-- > 0;) {
    if (k + 1 < n) Kf6dStep(-StepS(track, k + 1, dt), noise, track.samples[k].obs, &x, &p);
    if (!IsFiniteState(x, p)) {  // started again from the forward pass, as at row n - 1
      x = x_forward[k];
      p = 100.0 * p_forward[k];
    }
    // (P1^-1 + P2^-1)^-1 (P1^-1 x1 + P2^-1 x2) = x1 + P1 (P1 + P2)^-1 (x2 - x1),
    // covariance P1 - P1 (P1 + P2)^-1 P1.
    const Eigen::LLT<Matrix6d> llt(p_forward[k] + p);
    const Matrix6d gain = llt.solve(p_forward[k]).transpose();  // P1 (P1 + P2)^-1
    EstimateRow& row = run->rows[k];
    row.t_s = track.samples[k].t_s;
    row.mu.setConstant(kNaN);
    row.reinitialised = k == 0 || row.reinitialised;
    row.state = x_forward[k] + gain * (x - x_forward[k]);
    const Matrix6d p_fused = p_forward[k] - gain * p_forward[k];
    row.variance = p_fused.diagonal();
    if (!EstimateIsFinite(row)) ThrowNonFiniteRestart(row.t_s);
  }
  if (progress != nullptr) progress->Publish(n);
}

}  // namespace adsbtrack
