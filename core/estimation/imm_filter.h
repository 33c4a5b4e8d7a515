// Interacting multiple model filter of CV (6 states) and constant jerk (12 states),
// templated on the scalar (double, ceres::Jet) so that the oracle tuning and the network
// training differentiate this very code.
//
// One Step(dt, o) is (Blom & Bar-Shalom 1988; Bar-Shalom et al. 2001, 11.6.6), with
// lambda = trans (row-stochastic, lambda_ij = P(j at k | i at k-1)), models 0 = CV, 1 = CJ:
//   1. predicted mode probability   cbar_j = sum_i lambda_ij mu_i   (mu = exp(log mu) is a
//      probability vector, so these sums neither overflow nor lose a relevant term)
//      mixing weights               omega_ij = lambda_ij mu_i / cbar_j
//      mixed inputs                 x0_j = sum_i omega_ij x_i,
//                                   P0_j = sum_i omega_ij (P_i + (x_i - x0_j)(x_i - x0_j)^T)
//      with x_i, P_i mapped into model j's space by EmbedCvInCj / TruncateCjToCv;
//   2. each model predicts over dt and updates with o (kalman.h), giving log L_j;
//   3. mu_j = cbar_j L_j / sum_l cbar_l L_l, computed as log mu_j = log cbar_j + log L_j -
//      logsumexp_l(log cbar_l + log L_l), so a 10^4-sigma innovation (log L ~ -5e7 in both
//      models) leaves finite probabilities instead of 0/0;
//   4. fused estimate x = sum_j mu_j x_j (CV zero-padded) and, on request, the fused
//      covariance P = sum_j mu_j (P_j + (x_j - x)(x_j - x)^T).
// Initialisation from the first observation o_0 (the peer reference's convention):
//   x_cv = o_0, P_cv = diag(r_pos^2, r_vel^2); x_cj = [o_0; 0; 0],
//   P_cj = diag(r_pos^2, r_vel^2, p0_acc^2, p0_jerk^2); mu = mu0.
// Unobserved velocity components: a NaN velocity component of o is not observed (a message
// without a usable velocity, core/track/flight.h). At the start it is 0 with sigma
// kUnobservedVelocitySigmaMps; in a step its R is raised to kRejectedComponentSigma with o_j
// at the CV prediction (its gain is then below 1e-7), and each model's log-likelihood gets
// back the term 1/2 (log 2 pi + 2 log kRejectedComponentSigma) of that component, so that
// log L_j is the density of the observed components alone (to O(P_jj / 1e10)).
//
// Invariants: mode probabilities sum to one; P_cv, P_cj symmetric positive semi-definite;
// dt >= 0 is the real interval between messages (never a fixed period).
// WARNING: the position components of o must be finite; only velocities may be NaN.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/estimation/kalman.h"
#include "core/estimation/model_embedding.h"
#include "core/estimation/noise_parameters.h"
#include "core/estimation/outlier_mixture.h"
#include "core/estimation/scalar_value.h"

namespace adsbtrack {

inline constexpr int kNumModels = 2;
inline constexpr int kCvModel = 0;
inline constexpr int kCjModel = 1;

template <typename T>
struct ImmStepInfo {
  bool ok = false;                    // at least one model updated
  T log_likelihood[kNumModels] = {T(0.0), T(0.0)};
  T nis[kNumModels] = {T(0.0), T(0.0)};
  bool model_ok[kNumModels] = {false, false};
  bool gated[kNumModels] = {false, false};  // innovation beyond ImmSettings::gate_nis
  // Bit j set: component j of the observation failed the outlier test (step 2b) or the
  // gross-field gate (step 2c) and was not fused.
  unsigned rejected_components = 0;
  // Bit j set: component j was left out by the gross-field gate (step 2c), with the rest
  // of its field: a message the whole-message gate would have thrown away, whose other
  // fields were fused.
  unsigned gross_components = 0;
  // Bit j set: component j of the observation was NaN, not observed (header).
  unsigned unobserved_components = 0;
  // log cbar_j, the predicted mode probabilities of step 1 (what the mixture predictive
  // density log sum_j cbar_j L_j needs); -inf for a model no model can switch into.
  T log_cbar[kNumModels] = {T(0.0), T(0.0)};
  // The fused pre-update innovation sum_j cbar_j (o - H x_j^-) = o - sum_j cbar_j H x_j^-
  // (x_j^- model j's prediction after mixing; position m, velocity m/s).
  ObsVector<T> innovation = ObsVector<T>::Zero();
  // With the gross-field gate: the horizontal fix is inconsistent with every model
  // (ImmFilter::StampTolerantFixNis beyond the chi-square 99.9 % point of 2 components). It is
  // fused all the same; a tentative track does not count it as a confirmation.
  bool fix_inconsistent = false;
  bool all_gated() const { return gated[kCvModel] && gated[kCjModel]; }
  // What the divergence restart counts and what fails a tentative track
  // (core/track/filter_run.h): a message every model gated, one with a gross field left
  // out, or one whose horizontal fix is inconsistent. A diverged filter finds every
  // message's position gross one step in two (the run rule of step 2c) and must still
  // restart.
  bool partly_gated() const { return all_gated() || gross_components != 0 || fix_inconsistent; }
};

// The IMM's predictive density of the observation before the update of step k, moment-
// matched over the models (Bar-Shalom et al. 2001, 11.6.6; the mixture of step 2's
// per-model predictions weighted by cbar_j):
//   z_j = H x-_j,  S_j = H P-_j H^T + R,
//   z = sum_j cbar_j z_j,  S = sum_j cbar_j (S_j + (z_j - z)(z_j - z)^T).
// The innovation o - z and its NIS (o - z)^T S^-1 (o - z) are the filter's one-step
// prediction error and its consistency, chi-square with 6 degrees of freedom when the
// models are right (core/track/filter_run.h, EstimateRow::nis).
template <typename T>
struct ImmPredictedObservation {
  ObsVector<T> z = ObsVector<T>::Zero();
  ObsMatrix<T> s = ObsMatrix<T>::Zero();
};

// Everything an ImmFilter carries between steps; Cast() moves it between scalar types
// (double -> Jet to differentiate a window from a known state, Jet -> double by value).
template <typename T>
struct ImmFilterState {
  CvState<T> x_cv = CvState<T>::Zero();
  CvCovariance<T> p_cv = CvCovariance<T>::Identity();
  CjState<T> x_cj = CjState<T>::Zero();
  CjCovariance<T> p_cj = CjCovariance<T>::Identity();
  Eigen::Matrix<T, kNumModels, 1> log_mu = Eigen::Matrix<T, kNumModels, 1>::Zero();

  template <typename U>
  ImmFilterState<U> Cast() const {
    ImmFilterState<U> out;
    out.x_cv = x_cv.unaryExpr([](const T& v) { return U(ScalarValue(v)); });
    out.p_cv = p_cv.unaryExpr([](const T& v) { return U(ScalarValue(v)); });
    out.x_cj = x_cj.unaryExpr([](const T& v) { return U(ScalarValue(v)); });
    out.p_cj = p_cj.unaryExpr([](const T& v) { return U(ScalarValue(v)); });
    out.log_mu = log_mu.unaryExpr([](const T& v) { return U(ScalarValue(v)); });
    return out;
  }
};

template <typename T>
class ImmFilter {
 public:
  explicit ImmFilter(const ImmSettings& settings = ImmSettings()) : settings_(settings) {}

  const ImmSettings& settings() const { return settings_; }

  // The bits of the NaN velocity components of `obs` (ImmStepInfo::unobserved_components).
  static unsigned UnobservedVelocity(const ObsVector<T>& obs) {
    using std::isfinite;
    unsigned unobserved = 0;
    for (int j = kNumAxes; j < kObsDim; ++j) {
      if (!isfinite(ScalarValue(obs(j)))) unobserved |= 1u << j;
    }
    return unobserved;
  }

  void Initialize(const ObsVector<T>& obs, const NoiseParameters<T>& noise) {
    x_cv_ = obs;
    p_cv_.setZero();
    p_cv_.diagonal() = noise.r_sigma.cwiseProduct(noise.r_sigma);
    const unsigned unobserved = UnobservedVelocity(obs);
    for (int j = kNumAxes; j < kObsDim; ++j) {
      if ((unobserved >> j & 1u) == 0) continue;
      x_cv_(j) = T(0.0);
      p_cv_(j, j) = T(kUnobservedVelocitySigmaMps * kUnobservedVelocitySigmaMps);
    }
    x_cj_.setZero();
    x_cj_.template head<kObsDim>() = x_cv_;
    p_cj_.setZero();
    p_cj_.template topLeftCorner<kObsDim, kObsDim>() = p_cv_;
    for (int axis = 0; axis < kNumAxes; ++axis) {
      const double acc = settings_.p0_acc_mps2(axis);
      const double jerk = settings_.p0_jerk_mps3(axis);
      p_cj_(ConstantJerk::Index(2, axis), ConstantJerk::Index(2, axis)) = T(acc * acc);
      p_cj_(ConstantJerk::Index(3, axis), ConstantJerk::Index(3, axis)) = T(jerk * jerk);
    }
    using std::log;
    for (int j = 0; j < kNumModels; ++j) log_mu_(j) = T(log(settings_.mu0(j)));
    last_step_ = ImmStepInfo<T>();
    Fuse();
  }

  // One IMM cycle over the interval dt_s (seconds, >= 0) with the observation `obs`;
  // `predicted`, when not null, receives the predictive moments of `obs` (above).
  ImmStepInfo<T> Step(const T& dt_s, const ObsVector<T>& obs, const NoiseParameters<T>& noise,
                      ImmPredictedObservation<T>* predicted = nullptr) {
    using std::exp;
    using std::log;
    // 1. Mixing, from mu = exp(log mu) (in [0, 1], summing to one: no overflow, and an
    // underflowed mu_i only drops a term below 1e-308 of cbar_j): cbar_j and omega_ij are
    // sums and ratios of probabilities, one log per model. A model that no model can
    // switch into (cbar_j = 0) keeps its own estimate (omega = identity column).
    Eigen::Matrix<T, kNumModels, 1> log_cbar;
    Eigen::Matrix<T, kNumModels, 1> cbar_j;
    Eigen::Matrix<T, kNumModels, kNumModels> omega;
    for (int j = 0; j < kNumModels; ++j) {
      T flows[kNumModels];  // trans_ij mu_i
      T cbar = T(0.0);
      for (int i = 0; i < kNumModels; ++i) {
        flows[i] = T(settings_.trans(i, j)) * mu_(i);
        cbar += flows[i];
      }
      cbar_j(j) = cbar;
      const bool reachable = cbar > T(0.0);
      log_cbar(j) = reachable ? T(log(cbar)) : NegativeInfinity();
      const T inverse_cbar = reachable ? T(T(1.0) / cbar) : T(0.0);
      for (int i = 0; i < kNumModels; ++i) {
        omega(i, j) = reachable ? T(flows[i] * inverse_cbar) : T(i == j ? 1.0 : 0.0);
      }
    }
    // With two sources a, b and weights w_a + w_b = 1 the mixed covariance is
    //   w_a P_a + w_b P_b + w_a w_b (x_a - x_b)(x_a - x_b)^T,
    // the spread term of sum_i w_i (P_i + (x_i - x0)(x_i - x0)^T) in closed form; both
    // mixes are done in place (the CV source for CJ is zero-padded, the CJ source for CV
    // truncated, as EmbedCvInCj / TruncateCjToCv define).
    const CvState<T> x_cv_previous = x_cv_;
    const CvCovariance<T> p_cv_previous = p_cv_;
    {
      const T w_cv = omega(kCvModel, kCvModel);
      const T w_cj = omega(kCjModel, kCvModel);
      const CvState<T> x_cj_as_cv = TruncateCjToCv(x_cj_);
      const CvState<T> difference = x_cv_previous - x_cj_as_cv;
      x_cv_ = w_cv * x_cv_previous + w_cj * x_cj_as_cv;
      p_cv_ = w_cv * p_cv_previous +
              w_cj * p_cj_.template topLeftCorner<kObsDim, kObsDim>() +
              (w_cv * w_cj) * difference * difference.transpose();
    }
    {
      const T w_cv = omega(kCvModel, kCjModel);
      const T w_cj = omega(kCjModel, kCjModel);
      const CjState<T> x_cv_as_cj = EmbedCvInCj(x_cv_previous);
      const CjState<T> difference = x_cv_as_cj - x_cj_;
      x_cj_ = w_cj * x_cj_ + w_cv * x_cv_as_cj;
      // One pass over P_cj: column j <- w_cj P_:j + (w_cv w_cj d_j) d.
      const CjState<T> spread = (w_cv * w_cj) * difference;
      for (int j = 0; j < ConstantJerk::kDim; ++j) {
        p_cj_.col(j) = w_cj * p_cj_.col(j) + spread(j) * difference;
      }
      p_cj_.template topLeftCorner<kObsDim, kObsDim>() += w_cv * p_cv_previous;
    }

    // 2. Model-matched prediction and update.
    KalmanPredict<ConstantVelocity>(dt_s, noise.sigma_vw, &x_cv_, &p_cv_);
    KalmanPredict<ConstantJerk>(dt_s, noise.sigma_jw, &x_cj_, &p_cj_);
    if (predicted != nullptr) PredictObservation(log_cbar, noise.r_sigma, predicted);
    // 2b. The per-component outlier test (ImmSettings::outlier_probability): component j is
    // rejected when log(1 - eps) + log N(o_j; z_j, S_jj) < log(eps / W_j) under every model,
    // the mixture's outlier part being the likelier; its R is raised so that the others are
    // fused alone.
    ObsVector<T> r_sigma = noise.r_sigma;
    ObsVector<T> observed = obs;
    const unsigned unobserved = UnobservedVelocity(obs);
    T unobserved_log_density = T(0.0);  // what the raised R adds to each log L_j (header)
    for (int j = kNumAxes; j < kObsDim; ++j) {
      if ((unobserved >> j & 1u) == 0) continue;
      observed(j) = x_cv_(j);
      r_sigma(j) = T(kRejectedComponentSigma);
      unobserved_log_density -= T(0.5 * kLog2Pi + std::log(kRejectedComponentSigma));
    }
    unsigned rejected = 0;
    if (settings_.outlier_probability > 0.0) {
      rejected = OutlierComponents(observed, unobserved, &r_sigma);
    }
    const double max_nis = settings_.gate_nis > 0.0 ? settings_.gate_nis
                                                    : std::numeric_limits<double>::infinity();
    // 2c. The gross-field gate (ImmSettings::gross_field_gate, with gate_nis): a field of the
    // message (the horizontal fix, the altitude, the horizontal velocity, the vertical rate)
    // is left out when its own NIS e_g^T S_g^-1 e_g is beyond the gate under every model.
    // Since e^T S^-1 e >= e_g^T S_g^-1 e_g, every model would gate such a message whole; its
    // other fields are fused instead when they agree with the model: their NIS (a left-out
    // component adds e_j^2 / 1e10, 0.05 for 22 km) within the chi-square 99.9 % point of
    // their number of components (ConsistentNis). A geometric altitude 20 km off does not
    // throw away the message's horizontal fix and velocity; a message whose every field is
    // off (another aircraft's, a burst of noise) is still gated whole.
    // With the gross-field gate, whether the horizontal fix is consistent with the track
    // (ImmStepInfo::fix_inconsistent; StampTolerantFixNis says how it is measured).
    const bool fix_inconsistent =
        settings_.gross_field_gate &&
        StampTolerantFixNis(observed, r_sigma, x_cv_, p_cv_) > ConsistentNis(2) &&
        StampTolerantFixNis(observed, r_sigma, x_cj_, p_cj_) > ConsistentNis(2);
    unsigned gross = 0;
    double update_gate = max_nis;
    if (settings_.gross_field_gate && settings_.gate_nis > 0.0) {
      int remaining = 0;
      gross = GrossComponents(observed, unobserved | rejected, max_nis, &r_sigma, &remaining);
      rejected |= gross;
      if (gross != 0) update_gate = std::min(max_nis, ConsistentNis(remaining));
    }
    UpdateResult<T> cv =
        KalmanUpdate<ConstantVelocity>(observed, r_sigma, &x_cv_, &p_cv_, update_gate);
    UpdateResult<T> cj =
        KalmanUpdate<ConstantJerk>(observed, r_sigma, &x_cj_, &p_cj_, update_gate);
    cv.log_likelihood -= unobserved_log_density;
    cj.log_likelihood -= unobserved_log_density;

    // 3. Mode probabilities; a model whose update failed gets likelihood zero.
    ImmStepInfo<T> info;
    info.model_ok[kCvModel] = cv.ok;
    info.model_ok[kCjModel] = cj.ok;
    info.log_likelihood[kCvModel] = cv.log_likelihood;
    info.log_likelihood[kCjModel] = cj.log_likelihood;
    info.nis[kCvModel] = cv.nis;
    info.nis[kCjModel] = cj.nis;
    info.gated[kCvModel] = cv.gated;
    info.gated[kCjModel] = cj.gated;
    info.rejected_components = rejected;
    info.gross_components = gross;
    info.fix_inconsistent = fix_inconsistent;
    info.unobserved_components = unobserved;
    info.ok = cv.ok || cj.ok;
    info.log_cbar[kCvModel] = log_cbar(kCvModel);
    info.log_cbar[kCjModel] = log_cbar(kCjModel);
    info.innovation = cbar_j(kCvModel) * cv.innovation + cbar_j(kCjModel) * cj.innovation;
    if (info.ok && !info.all_gated()) {
      T terms[kNumModels];
      terms[kCvModel] = cv.ok ? T(log_cbar(kCvModel) + cv.log_likelihood) : NegativeInfinity();
      terms[kCjModel] = cj.ok ? T(log_cbar(kCjModel) + cj.log_likelihood) : NegativeInfinity();
      const NormalisedLogWeights normalised = Normalise(terms);
      for (int j = 0; j < kNumModels; ++j) {
        log_mu_(j) = terms[j] - normalised.log_sum;
        mu_(j) = normalised.weight[j];
      }
      // 4. Combination.
      Combine();
    } else {
      // No usable measurement (both gated or both failed): a missed detection, the mode
      // probabilities are the predicted ones.
      log_mu_ = log_cbar;
      Fuse();
    }
    last_step_ = info;
    return info;
  }

  // What the last Step reported; all zeros (ok = false) after Initialize or
  // set_filter_state, before any Step.
  const ImmStepInfo<T>& last_step() const { return last_step_; }

  // Fused 12-state estimate [p, v, a, j] and mode probabilities after the last step.
  const CjState<T>& state() const { return x_fused_; }
  const Eigen::Matrix<T, kNumModels, 1>& mode_probabilities() const { return mu_; }
  const Eigen::Matrix<T, kNumModels, 1>& log_mode_probabilities() const { return log_mu_; }

  // Fused covariance with the spread-of-means term (computed on request).
  CjCovariance<T> covariance() const {
    const Eigen::Matrix<T, kNumModels, 1>& mu = mu_;
    CjState<T> x_cv_padded;
    CjCovariance<T> p_cv_padded;
    EmbedCvInCj(x_cv_, p_cv_, &x_cv_padded, &p_cv_padded);
    const CjState<T> d_cv = x_cv_padded - x_fused_;
    const CjState<T> d_cj = x_cj_ - x_fused_;
    return mu(kCvModel) * (p_cv_padded + d_cv * d_cv.transpose()) +
           mu(kCjModel) * (p_cj_ + d_cj * d_cj.transpose());
  }

  // Diagonal of the fused covariance for position and velocity only (cheap; per step).
  ObsVector<T> position_velocity_variance() const {
    const Eigen::Matrix<T, kNumModels, 1>& mu = mu_;
    const ObsVector<T> d_cv = x_cv_ - x_fused_.template head<kObsDim>();
    const ObsVector<T> d_cj = x_cj_.template head<kObsDim>() - x_fused_.template head<kObsDim>();
    return mu(kCvModel) * (p_cv_.diagonal() + d_cv.cwiseProduct(d_cv)) +
           mu(kCjModel) *
               (p_cj_.diagonal().template head<kObsDim>() + d_cj.cwiseProduct(d_cj));
  }

  // Fused 3 x 3 position covariance with the spread term (for NEES).
  Eigen::Matrix<T, 3, 3> position_covariance() const {
    const Eigen::Matrix<T, 3, 1> d_cv = x_cv_.template head<3>() - x_fused_.template head<3>();
    const Eigen::Matrix<T, 3, 1> d_cj = x_cj_.template head<3>() - x_fused_.template head<3>();
    return mu_(kCvModel) * (p_cv_.template topLeftCorner<3, 3>() + d_cv * d_cv.transpose()) +
           mu_(kCjModel) * (p_cj_.template topLeftCorner<3, 3>() + d_cj * d_cj.transpose());
  }

  // Snapshot and restore of the whole filter state (fused estimate recomputed).
  ImmFilterState<T> filter_state() const { return {x_cv_, p_cv_, x_cj_, p_cj_, log_mu_}; }
  void set_filter_state(const ImmFilterState<T>& state) {
    x_cv_ = state.x_cv;
    p_cv_ = state.p_cv;
    x_cj_ = state.x_cj;
    p_cj_ = state.p_cj;
    log_mu_ = state.log_mu;
    last_step_ = ImmStepInfo<T>();
    Fuse();
  }

  // Per-model estimates (model-conditioned, after the last update).
  const CvState<T>& cv_state() const { return x_cv_; }
  const CvCovariance<T>& cv_covariance() const { return p_cv_; }
  const CjState<T>& cj_state() const { return x_cj_; }
  const CjCovariance<T>& cj_covariance() const { return p_cj_; }

 private:
  static T NegativeInfinity() { return T(-std::numeric_limits<double>::infinity()); }

  static bool IsFinite(const T& value) {
    using std::isfinite;
    return isfinite(value);
  }

  struct NormalisedLogWeights {
    T log_sum;                // log(exp(t_0) + exp(t_1))
    T weight[kNumModels];     // exp(t_i - log_sum), summing to one
  };

  // For two log-weights t with m = max t, r = exp(min t - m) in [0, 1]:
  //   log_sum = m + log1p(r),  weight of the larger = 1 / (1 + r), of the smaller r / (1 + r):
  // one exp and one log1p, no overflow or underflow. When both are -inf, log_sum = -inf and
  // the weights are not used (the callers test IsFinite(log_sum)).
  static NormalisedLogWeights Normalise(const T (&terms)[kNumModels]) {
    static_assert(kNumModels == 2, "the closed form is for two models");
    using std::exp;
    using std::log1p;
    const int larger = terms[1] > terms[0] ? 1 : 0;
    const int smaller = 1 - larger;
    NormalisedLogWeights out;
    if (!IsFinite(terms[larger])) {
      out.log_sum = terms[larger];
      out.weight[larger] = T(1.0);
      out.weight[smaller] = T(0.0);
      return out;
    }
    const T ratio = exp(terms[smaller] - terms[larger]);
    const T larger_weight = T(1.0) / (T(1.0) + ratio);
    out.log_sum = terms[larger] + log1p(ratio);
    out.weight[larger] = larger_weight;
    out.weight[smaller] = ratio * larger_weight;
    return out;
  }

  // ImmPredictedObservation from the predicted x-_j, P-_j (after step 2's prediction);
  // cbar_j = exp(log cbar_j), a model no model can switch into weighing nothing.
  void PredictObservation(const Eigen::Matrix<T, kNumModels, 1>& log_cbar,
                          const ObsVector<T>& r_sigma, ImmPredictedObservation<T>* out) const {
    using std::exp;
    const T w_cv = exp(log_cbar(kCvModel));
    const T w_cj = exp(log_cbar(kCjModel));
    const ObsVector<T> z_cj = x_cj_.template head<kObsDim>();
    out->z = w_cv * x_cv_ + w_cj * z_cj;
    const ObsVector<T> d_cv = x_cv_ - out->z;
    const ObsVector<T> d_cj = z_cj - out->z;
    out->s = w_cv * (p_cv_ + d_cv * d_cv.transpose()) +
             w_cj * (p_cj_.template topLeftCorner<kObsDim, kObsDim>() + d_cj * d_cj.transpose());
    out->s.diagonal() += r_sigma.cwiseProduct(r_sigma);
  }

  // Step 2b: the bits of the rejected components, their sigmas in `r_sigma` raised to
  // kRejectedComponentSigma. A component is rejected only when it is an outlier under every
  // model's own prediction (z_j = H x-_j, S = (H P-_j H^T)_jj + r_j^2): the onset of a
  // manoeuvre, which the CV model does not expect but the CJ model does, is fused. The test is
  // on values (a Jet's derivative does not decide it).
  // An unobserved component (bit set in `unobserved`) is not tested.
  unsigned OutlierComponents(const ObsVector<T>& obs, unsigned unobserved,
                             ObsVector<T>* r_sigma) const {
    const double eps = settings_.outlier_probability;
    const double log_inlier_prior = std::log1p(-eps);
    unsigned rejected = 0;
    for (int j = 0; j < kObsDim; ++j) {
      if ((unobserved >> j & 1u) != 0) continue;
      const double width = j < 3 ? settings_.outlier_width_m : settings_.outlier_width_mps;
      const double log_outlier = std::log(eps / width);
      const double r2 = ScalarValue((*r_sigma)(j)) * ScalarValue((*r_sigma)(j));
      const double predictions[kNumModels][2] = {
          {ScalarValue(x_cv_(j)), ScalarValue(p_cv_(j, j)) + r2},
          {ScalarValue(x_cj_(j)), ScalarValue(p_cj_(j, j)) + r2}};
      bool inlier = false;
      for (const auto& [z, variance] : predictions) {
        const double e = ScalarValue(obs(j)) - z;
        inlier = inlier || LogInlierDensity(e, variance, log_inlier_prior) >= log_outlier;
      }
      // A component rejected at the previous step is fused now: a run of outliers says the
      // filter, not the data, has gone astray (persistent disagreement is the noise fit's to
      // weigh, core/noise/track_noise_estimate.h).
      const bool rejected_before = (last_step_.rejected_components >> j & 1u) != 0;
      if (!inlier && !rejected_before) {
        rejected |= 1u << j;
        (*r_sigma)(j) = T(kRejectedComponentSigma);
      }
    }
    return rejected;
  }

  // Step 2c: the bits of the gross components, their sigmas in `r_sigma` raised to
  // kRejectedComponentSigma. The test is per field of the message, as the receiver decodes
  // them: the horizontal position (x, y), the altitude (z), the horizontal velocity
  // (vx, vy) and the vertical rate (vz). Field g, its components observed and not in `skip`,
  // is gross when e_g^T S_g^-1 e_g > max_nis under both models i, with S_g the field's block
  // of H P-_i H^T + R (a horizontal fix is one measurement: its error is not split between
  // the grid's axes). Not for a field with a component rejected at the previous step (the
  // run rule of step 2b: a run of outliers says the filter has gone astray, and the
  // whole-message gate and the divergence restart deal with it), and not when every field
  // is gross (then the message is gated whole).
  // `*remaining`: the components left to fuse (observed, not in `skip`, not gross).
  unsigned GrossComponents(const ObsVector<T>& obs, unsigned skip, double max_nis,
                           ObsVector<T>* r_sigma, int* remaining) const {
    constexpr unsigned kFields[] = {0b000011u, 0b000100u, 0b011000u, 0b100000u};
    unsigned gross = 0;
    int fused = 0;
    for (const unsigned field : kFields) {
      if ((field & skip) != 0) {
        fused += __builtin_popcount(field & ~skip);
        continue;
      }
      const bool beyond = FieldNis(obs, *r_sigma, field, x_cv_, p_cv_) > max_nis &&
                          FieldNis(obs, *r_sigma, field, x_cj_, p_cj_) > max_nis;
      const bool rejected_before = (last_step_.rejected_components & field) != 0;
      if (beyond && !rejected_before) {
        gross |= field;
      } else {
        fused += __builtin_popcount(field);
      }
    }
    *remaining = fused;
    if (fused == 0) return 0;
    for (int j = 0; j < kObsDim; ++j) {
      if ((gross >> j & 1u) != 0) (*r_sigma)(j) = T(kRejectedComponentSigma);
    }
    return gross;
  }

  // e_g^T S_g^-1 e_g for the one or two components of `field` (consecutive bits) under the
  // model with prediction x, covariance p: e = o - x, S_g = P_gg + diag(r^2)_gg.
  template <class State, class Covariance>
  static double FieldNis(const ObsVector<T>& obs, const ObsVector<T>& r_sigma, unsigned field,
                         const State& x, const Covariance& p) {
    const int a = __builtin_ctz(field);
    const auto r2 = [&](int j) { return ScalarValue(r_sigma(j)) * ScalarValue(r_sigma(j)); };
    const double e_a = ScalarValue(obs(a)) - ScalarValue(x(a));
    const double s_aa = ScalarValue(p(a, a)) + r2(a);
    if (__builtin_popcount(field) == 1) return e_a * e_a / s_aa;
    const int b = a + 1;
    const double e_b = ScalarValue(obs(b)) - ScalarValue(x(b));
    const double s_bb = ScalarValue(p(b, b)) + r2(b);
    const double s_ab = ScalarValue(p(a, b));
    const double det = s_aa * s_bb - s_ab * s_ab;  // > 0: P PSD plus r^2 > 0 on the diagonal
    if (!(det > 0.0)) return 0.0;                   // not a gross field: left to the gate
    return (s_bb * e_a * e_a - 2.0 * s_ab * e_a * e_b + s_aa * e_b * e_b) / det;
  }

  // The horizontal fix's NIS against the prediction (x, p) once up to kFixStampToleranceS of
  // the predicted motion is forgiven along the track: the innovation e = o - x's component
  // along the predicted velocity v is shrunk towards zero by at most |v| kFixStampToleranceS,
  //   e_along' = e_along - clamp(e_along, -|v| tau, |v| tau),
  // and the NIS is FieldNis's of the shifted fix. A real fix whose stamp is off by up to tau
  // (OpenSky's whole-second `lastposupdate`, a receiver's integer seconds, the B737 sample's
  // +-0.5 s jitter: 73 m at 146 m/s) is consistent; a stale first fix that moved as little as
  // the next (Switzerland: 60 % of the reported speed over 10 s) or one beside the track is
  // not. Below 1 m/s nothing is forgiven.
  template <class State, class Covariance>
  static double StampTolerantFixNis(const ObsVector<T>& obs, const ObsVector<T>& r_sigma,
                                    const State& x, const Covariance& p) {
    const double vx = ScalarValue(x(3)), vy = ScalarValue(x(4));
    const double speed = std::hypot(vx, vy);
    ObsVector<T> shifted = obs;
    if (speed > 1.0) {
      const double ex = ScalarValue(obs(0)) - ScalarValue(x(0));
      const double ey = ScalarValue(obs(1)) - ScalarValue(x(1));
      const double ux = vx / speed, uy = vy / speed;
      const double along = ex * ux + ey * uy;
      const double allowed = speed * kFixStampToleranceS;
      const double cut = std::clamp(along, -allowed, allowed);
      shifted(0) = obs(0) - T(cut * ux);
      shifted(1) = obs(1) - T(cut * uy);
    }
    return FieldNis(shifted, r_sigma, 0b000011u, x, p);
  }

  // The chi-square 99.9 % point with `dof` degrees of freedom (1 to 6; the quantile
  // function of the chi-square distribution, to 4 digits): the NIS that the components of
  // a message left after step 2c may have and still be fused.
  static double ConsistentNis(int dof) {
    constexpr double kChiSquare999[kObsDim] = {10.828, 13.816, 16.266, 18.467, 20.515, 22.458};
    return kChiSquare999[std::clamp(dof, 1, kObsDim) - 1];
  }

  // mu from log mu, then the combination.
  void Fuse() {
    using std::exp;
    for (int j = 0; j < kNumModels; ++j) mu_(j) = exp(log_mu_(j));
    Combine();
  }

  // x = sum_j mu_j x_j, the CV estimate zero-padded.
  void Combine() {
    x_fused_ = mu_(kCjModel) * x_cj_;
    x_fused_.template head<ConstantVelocity::kDim>() += mu_(kCvModel) * x_cv_;
  }

  ImmSettings settings_;
  CvState<T> x_cv_ = CvState<T>::Zero();
  CvCovariance<T> p_cv_ = CvCovariance<T>::Identity();
  CjState<T> x_cj_ = CjState<T>::Zero();
  CjCovariance<T> p_cj_ = CjCovariance<T>::Identity();
  Eigen::Matrix<T, kNumModels, 1> log_mu_ = Eigen::Matrix<T, kNumModels, 1>::Zero();
  Eigen::Matrix<T, kNumModels, 1> mu_ = Eigen::Matrix<T, kNumModels, 1>::Constant(T(0.5));
  CjState<T> x_fused_ = CjState<T>::Zero();
  ImmStepInfo<T> last_step_;
};

}  // namespace adsbtrack
