// Fixed-interval IMM smoother of CV (6) and CJ (12), Rauch-Tung-Striebel form, templated
// on the scalar like imm_filter.h (whose per-step mode-conditioned output it consumes).
//
// The jump-linear system the IMM filter approximates (imm_filter.h, model_embedding.h):
// the state is the CJ state x_k in R^12; the mode m_k in {CV, CJ} is a Markov chain,
// P(m_k = j | m_{k-1} = i) = lambda_ij (ImmSettings::trans, row-stochastic), and the mode
// at k governs the transition into k:
//   m_k = CJ:  x_k = F_cj(dt_k) x_{k-1} + w,             w ~ N(0, Q_cj(dt_k))
//   m_k = CV:  x_k = [F_cv(dt_k) x_{k-1}[0:6]; 0; 0] + w, w ~ N(0, blkdiag(Q_cv(dt_k), 0))
// (the CV model asserts a = j = 0 exactly: EmbedCvInCj's zero padding; mixing into CV is
// TruncateCjToCv's marginalisation). The filter gives, per step and mode, the filtered
// N(x_i,k, P_i,k) ~ p(x_k | m_k = i, Z_1:k) and mu_i,k = P(m_k = i | Z_1:k).
//
// Backward recursion (Kim 1994, "Dynamic linear models with Markov-switching", J.
// Econometrics 60, 1-22, section 2.2, the RTS-form smoother of switching linear systems;
// the IMM-smoother papers, e.g. Nadarajah, Tharmarasa, McDonald & Kirubarajan 2012, "IMM
// forward filtering and backward smoothing for maneuvering target tracking", IEEE TAES
// 48(3), build on it), with Barber's expectation correction of the backward mode
// probabilities (Barber 2006, "Expectation correction for smoothed inference in switching
// linear dynamical systems", JMLR 7, 2515-2540, section 4.1, its mean approximation).
// From x^s_j,N = x_j,N, P^s_j,N = P_j,N, mu^s_j,N = mu_j,N, for k = N-1 .. 0:
//   1. one RTS step per model pair (i at k, j at k+1). Kim writes it for models of one
//      state space; the derivation for this embedding (not in the papers): with L_ji the
//      map of model i's space into model j's (EmbedCvInCj = [I6; 0], TruncateCjToCv =
//      [I6 0], identity for i = j; Eigen's rectangular Identity is exactly these),
//      conditioned on (m_k = i, m_k+1 = j, Z_1:k) the pair (x_k, x_k+1) in model i's and
//      model j's coordinates is jointly Gaussian with
//        x-_ij = F_j L_ji x_i,k,   P-_ij = F_j L_ji P_i,k L_ji^T F_j^T + Q_j,
//        C_ij = Cov(x_k, x_k+1) = P_i,k L_ji^T F_j^T   (n_i x n_j),
//      so conditioning on x_k+1 ~ N(x^s_j,k+1, P^s_j,k+1) (Kim's approximation: the
//      smoothed density given m_k+1 = j stands for the one given (m_k, m_k+1)) gives
//        G_ij = C_ij (P-_ij)^-1   (P-_ij = L D L^T, small_ldlt.h; two triangular sweeps),
//        x^s_ij = x_i,k + G_ij (x^s_j,k+1 - x-_ij),
//        P^s_ij = P_i,k + G_ij (P^s_j,k+1 - P-_ij) G_ij^T   (symmetrised).
//      For i = CV the rows of a and j of x_k are zero with zero variance, so the CV
//      model's own 6-state form is exact; for j = CV the CJ acceleration and jerk are
//      smoothed through C's cross-covariance with the next position and velocity only;
//   2. backward mode probabilities. Exactly, P(m_k = i | m_k+1 = j, Z_1:N) is the average
//      over x_k+1 ~ p(x_k+1 | m_k+1 = j, Z_1:N) of
//        P(m_k = i | m_k+1 = j, x_k+1, Z_1:k) ∝ lambda_ij mu_i,k N(x_k+1; x-_ij, P-_ij);
//      Kim drops the density (P(m_k = i | m_k+1 = j, Z_1:k) = lambda_ij mu_i,k / cbar_j),
//      Barber's mean approximation evaluates it at x^s_j,k+1:
//        beta_ij = lambda_ij mu_i,k N(x^s_j,k+1; x-_ij, P-_ij) / sum_l (same for l),
//        w_ij = P(m_k = i, m_k+1 = j | Z_1:N) ~ beta_ij mu^s_j,k+1,  mu^s_i,k = sum_j w_ij
//      (log densities from the factorisation of step 1, normalised by log-sum-exp per j).
//      Why: a CV step asserts a = 0, so a CJ estimate at k+1 that is accelerating cannot
//      follow a CV one at k; Kim's weights ignore this and let the pair (CV, CJ) pull x_k
//      by G (a - 0) with P-'s tiny acceleration variance. On the brute-force cases of
//      tests/core/estimation/imm_smoother_test.cc the correction lowers the worst error from 1.0-1.4 to
//      0.4-0.5 exact posterior standard deviations;
//   3. mode-conditioned smoothed estimates, moment-matched:
//        x^s_i,k = sum_j (w_ij / mu^s_i,k) x^s_ij,
//        P^s_i,k = sum_j (w_ij / mu^s_i,k) (P^s_ij + (x^s_ij - x^s_i,k)(.)^T);
//   4. fused x^s_k = sum_i mu^s_i,k x^s_i,k (CV zero-padded) and
//      P^s_k = sum_i mu^s_i,k (P^s_i,k + (x^s_i,k - x^s_k)(.)^T).
// A pair with lambda_ij mu_i,k = 0 is skipped; a model with mu^s_i,k = 0 keeps its filtered
// estimate (its value is never weighted); a pair whose P-_ij is not positive definite
// (dt = 0 and a singular P_i,k) contributes x_i,k, P_i,k (G = 0), and then the weights
// into that j are Kim's (no density to evaluate).
// WARNING 1: the smoother trusts the models more than the filter does. With a jerk noise
// far too small for the manoeuvres (the documented defaults on data/uav10's racetracks),
// the smoothed track cuts the turns that the filter follows by switching modes; with
// `filter`'s default, each track's own noise estimate, it is below the filter on every uav10
// flight (docs/design.md, IMM smoother).
// With one mode (lambda = I, mu0 = (1, 0)) this is the RTS smoother of that model, and
// x^s_N = x_N (tests/core/estimation/imm_smoother_test.cc checks both, and the smoothed mean against
// the exact posterior over every mode sequence of short tracks).
//
// Inputs per step k = 0 .. N: the filter's state after step k (ImmFilter::filter_state())
// and the dt_s, noise of the step into k (unused for k = 0). One segment: the caller splits
// a run at its restarts. ImmSmoothLast (k = N) and ImmSmoothBack (k < N, from the smoothed
// state at k + 1) are the recursion; ImmSmooth runs it over a vector of inputs.
//
// Arithmetic per backward step: F_j L_ji x, C_ij and F_j L_ji C_ij use F = A (x) I3 with A
// unit upper triangular (column-block updates, not dense products), F_j and Q_j are formed
// once per model and step, and P-_ij is factored by small_ldlt.h (fixed-size loops; Eigen's
// LLT dispatches to dynamic-size kernels that cost more than the arithmetic at 6 and 12),
// whose right solve gives G_ij by two sweeps over C's columns.
// Memory invariant of the whole-track driver (core/track/run_imm_smoother.h): per message
// it keeps the packed forward step of core/track/imm_smoother_store.h, at most
// ImmSmootherStore::kMaxBytesPerStep = 1,728 bytes (960 with symmetric covariances and
// constant noise, which is what the filter and ConstantNoise give), and per track two
// smoothed states; the smoothed rows are written as the recursion reaches them.
// WARNING 2: the results depend on the order of the floating-point operations. The driver
// and ImmSmooth run this same code, so they agree bit for bit
// (tests/core/track/run_imm_smoother_test.cc); a rearranged product agrees to rounding only.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <vector>

#include "core/estimation/imm_filter.h"
#include "core/estimation/model_embedding.h"
#include "core/estimation/noise_parameters.h"
#include "core/estimation/small_ldlt.h"

namespace adsbtrack {

template <typename T>
struct ImmSmootherInput {
  ImmFilterState<T> filtered;       // mode-conditioned estimates after step k
  T dt_s = T(0.0);                  // t_k - t_{k-1}, seconds (unused for k = 0)
  NoiseParameters<T> noise;         // sigmas in force for the step into k
};

template <typename T>
struct ImmSmoothedState {
  CvState<T> x_cv = CvState<T>::Zero();
  CvCovariance<T> p_cv = CvCovariance<T>::Zero();
  CjState<T> x_cj = CjState<T>::Zero();
  CjCovariance<T> p_cj = CjCovariance<T>::Zero();
  Eigen::Matrix<T, kNumModels, 1> mu = Eigen::Matrix<T, kNumModels, 1>::Zero();
  CjState<T> x = CjState<T>::Zero();       // fused [p, v, a, j]
  CjCovariance<T> p = CjCovariance<T>::Zero();  // fused, with the spread term
};

namespace imm_smoother_detail {

template <class Model, typename T>
using State = typename Model::template State<T>;
template <class Model, typename T>
using Cov = typename Model::template Covariance<T>;

template <class Model, typename T>
Eigen::Matrix<T, 3, 1> ProcessSigma(const NoiseParameters<T>& noise) {
  if constexpr (Model::kDim == ConstantVelocity::kDim) {
    return noise.sigma_vw;
  } else {
    return noise.sigma_jw;
  }
}

// What step 1 gives for the pair (ModelI at k, ModelJ at k+1): x^s_ij, P^s_ij in ModelI's
// space and log N(x^s_j,k+1; x-_ij, P-_ij) (false: P-_ij not positive definite).
template <class ModelI, typename T>
struct PairResult {
  State<ModelI, T> x;
  Cov<ModelI, T> p;
  T log_density = T(0.0);
  bool ok = false;
};

// M <- (M + M^T) / 2 over one triangle: entry (i, j) and (j, i) both get
// 0.5 * (M_ij + M_ji), the same bits as the expression (addition commutes).
template <typename T, int n>
void SymmetriseInPlace(Eigen::Matrix<T, n, n>* m) {
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i <= j; ++i) {
      const T mean = T(0.5) * ((*m)(i, j) + (*m)(j, i));
      (*m)(i, j) = mean;
      (*m)(j, i) = mean;
    }
  }
}

// F_j = A_j (x) I3 and Q_j of model j over the step into k + 1, shared by both pairs into j.
template <class Model, typename T>
struct StepModel {
  StepModel(const T& dt_s, const NoiseParameters<T>& noise)
      : a(Model::TransitionBlock(dt_s)), q(Model::ProcessNoise(dt_s, ProcessSigma<Model>(noise))) {}
  typename Model::template Block<T> a;
  Cov<Model, T> q;
};

// X <- X F^T for any number of rows, F = A (x) I3 with A upper triangular (unit diagonal):
// column block i (width 3) becomes sum_{j >= i} a_ij X_{:,j}, in increasing i so that every
// source block is still unmodified (the models' PredictCovariance does the same on P).
template <class Model, typename T, int kRows>
void MultiplyByTransitionTranspose(const typename Model::template Block<T>& a,
                                   Eigen::Matrix<T, kRows, Model::kDim>* x) {
  for (int i = 0; i < Model::kNumQuantities; ++i) {
    for (int j = i + 1; j < Model::kNumQuantities; ++j) {
      x->template middleCols<kNumAxes>(kNumAxes * i) +=
          a(i, j) * x->template middleCols<kNumAxes>(kNumAxes * j);
    }
  }
}

// Step 1 for the pair (ModelI at k, ModelJ at k+1), with L_ji x = the first min(ni, nj)
// entries of x zero-padded to nj: F_j L_ji and C_ij = P_i L_ji^T F_j^T by F's structure,
// P-_ij = F_j L_ji C_ij + Q_j (symmetrised).
template <class ModelI, class ModelJ, typename T>
PairResult<ModelI, T> PairRts(const State<ModelI, T>& x_i, const Cov<ModelI, T>& p_i,
                              const State<ModelJ, T>& xs_j, const Cov<ModelJ, T>& ps_j,
                              const StepModel<ModelJ, T>& model_j) {
  using std::log;
  constexpr int ni = ModelI::kDim;
  constexpr int nj = ModelJ::kDim;
  constexpr int shared = ni < nj ? ni : nj;
  PairResult<ModelI, T> out;
  State<ModelJ, T> x_pred = State<ModelJ, T>::Zero();
  x_pred.template head<shared>() = x_i.template head<shared>();
  ModelJ::PredictState(model_j.a, &x_pred);
  Eigen::Matrix<T, ni, nj> cross = Eigen::Matrix<T, ni, nj>::Zero();
  cross.template leftCols<shared>() = p_i.template leftCols<shared>();
  MultiplyByTransitionTranspose<ModelJ>(model_j.a, &cross);
  Cov<ModelJ, T> p_pred_t = Cov<ModelJ, T>::Zero();  // (F_j L_ji C_ij)^T = C_ij^T L_ji^T F_j^T
  p_pred_t.template leftCols<shared>() = cross.template topRows<shared>().transpose();
  MultiplyByTransitionTranspose<ModelJ>(model_j.a, &p_pred_t);
  Cov<ModelJ, T> p_pred = p_pred_t.transpose() + model_j.q;
  SymmetriseInPlace(&p_pred);
  SmallLdlt<T, nj> ldlt;  // P-_ij = L D L^T
  if (!ldlt.Factor(p_pred)) {
    out.x = x_i;
    out.p = p_i;
    return out;
  }
  const State<ModelJ, T> residual = xs_j - x_pred;
  T log_det = T(0.0);  // sum of logs: a product of 12 pivots could leave double's range
  for (int r = 0; r < nj; ++r) log_det += log(ldlt.vector_d()(r));
  out.log_density =
      T(-0.5) * (ldlt.QuadraticForm(residual) + log_det + T(nj * kLog2Pi));
  Eigen::Matrix<T, ni, nj> gain = cross;  // G = C (P-)^-1
  ldlt.RightSolveInPlace(&gain);
  out.x = x_i + gain.lazyProduct(residual);
  const Eigen::Matrix<T, ni, nj> gain_d = gain.lazyProduct(ps_j - p_pred);
  out.p = p_i + gain_d.lazyProduct(gain.transpose());
  SymmetriseInPlace(&out.p);
  out.ok = true;
  return out;
}

// Step 3 for model i: the moment match of its pairs with weights w_i. (mu^s_i = sum w_ij.)
template <class ModelI, typename T>
void MomentMatch(const State<ModelI, T>& x_i, const Cov<ModelI, T>& p_i,
                 const PairResult<ModelI, T> (&pairs)[kNumModels], const T (&weight)[kNumModels],
                 State<ModelI, T>* xs_i, Cov<ModelI, T>* ps_i) {
  const T mu_s_i = weight[kCvModel] + weight[kCjModel];
  if (!(mu_s_i > T(0.0))) {
    *xs_i = x_i;
    *ps_i = p_i;
    return;
  }
  xs_i->setZero();
  for (int j = 0; j < kNumModels; ++j) {
    if (weight[j] > T(0.0)) *xs_i += (weight[j] / mu_s_i) * pairs[j].x;
  }
  ps_i->setZero();
  for (int j = 0; j < kNumModels; ++j) {
    if (!(weight[j] > T(0.0))) continue;
    const State<ModelI, T> d = pairs[j].x - *xs_i;
    *ps_i += (weight[j] / mu_s_i) * (pairs[j].p + d * d.transpose());
  }
}

template <typename T>
void Fuse(ImmSmoothedState<T>* s) {
  CjState<T> x_cv_padded;
  CjCovariance<T> p_cv_padded;
  EmbedCvInCj(s->x_cv, s->p_cv, &x_cv_padded, &p_cv_padded);
  s->x = s->mu(kCvModel) * x_cv_padded + s->mu(kCjModel) * s->x_cj;
  const CjState<T> d_cv = x_cv_padded - s->x;
  const CjState<T> d_cj = s->x_cj - s->x;
  s->p = s->mu(kCvModel) * (p_cv_padded + d_cv * d_cv.transpose()) +
         s->mu(kCjModel) * (s->p_cj + d_cj * d_cj.transpose());
}

}  // namespace imm_smoother_detail

// Step k = N of a segment: the filtered state itself, fused.
template <typename T>
void ImmSmoothLast(const ImmFilterState<T>& filtered, ImmSmoothedState<T>* out) {
  using std::exp;
  out->x_cv = filtered.x_cv;
  out->p_cv = filtered.p_cv;
  out->x_cj = filtered.x_cj;
  out->p_cj = filtered.p_cj;
  for (int j = 0; j < kNumModels; ++j) out->mu(j) = exp(filtered.log_mu(j));
  imm_smoother_detail::Fuse(out);
}

// One backward step k < N: from the filtered state after step k, the interval dt_s and
// noise of the step into k + 1, and the smoothed state at k + 1 (`next`), the smoothed
// state at k (`out`, not `next`). lambda = settings.trans.
template <typename T>
void ImmSmoothBack(const ImmSettings& settings, const ImmFilterState<T>& f, const T& dt_s,
                   const NoiseParameters<T>& noise, const ImmSmoothedState<T>& next,
                   ImmSmoothedState<T>* out) {
  using std::exp;
  using std::log;
  namespace d = imm_smoother_detail;
  ImmSmoothedState<T>& s = *out;
  T mu[kNumModels];
  for (int i = 0; i < kNumModels; ++i) mu[i] = exp(f.log_mu(i));
  // Step 1, every pair that the prior allows (lambda_ij mu_i > 0).
  T prior[kNumModels][kNumModels];
  d::PairResult<ConstantVelocity, T> from_cv[kNumModels];
  d::PairResult<ConstantJerk, T> from_cj[kNumModels];
  for (int i = 0; i < kNumModels; ++i) {
    for (int j = 0; j < kNumModels; ++j) prior[i][j] = T(settings.trans(i, j)) * mu[i];
  }
  const d::StepModel<ConstantVelocity, T> cv(dt_s, noise);
  const d::StepModel<ConstantJerk, T> cj(dt_s, noise);
  if (prior[kCvModel][kCvModel] > T(0.0)) {
    from_cv[kCvModel] = d::PairRts<ConstantVelocity, ConstantVelocity>(
        f.x_cv, f.p_cv, next.x_cv, next.p_cv, cv);
  }
  if (prior[kCvModel][kCjModel] > T(0.0)) {
    from_cv[kCjModel] = d::PairRts<ConstantVelocity, ConstantJerk>(
        f.x_cv, f.p_cv, next.x_cj, next.p_cj, cj);
  }
  if (prior[kCjModel][kCvModel] > T(0.0)) {
    from_cj[kCvModel] = d::PairRts<ConstantJerk, ConstantVelocity>(
        f.x_cj, f.p_cj, next.x_cv, next.p_cv, cv);
  }
  if (prior[kCjModel][kCjModel] > T(0.0)) {
    from_cj[kCjModel] = d::PairRts<ConstantJerk, ConstantJerk>(f.x_cj, f.p_cj, next.x_cj,
                                                               next.p_cj, cj);
  }
  // Step 2 with the correction: per j, P(m_k = i | m_k+1 = j, Z_1:N) proportional to
  // lambda_ij mu_i N(x^s_j; x-_ij, P-_ij), normalised over i in log space.
  T weight[kNumModels][kNumModels];
  for (int j = 0; j < kNumModels; ++j) {
    const bool allowed[kNumModels] = {prior[kCvModel][j] > T(0.0), prior[kCjModel][j] > T(0.0)};
    const bool ok[kNumModels] = {from_cv[j].ok, from_cj[j].ok};
    const T log_density[kNumModels] = {from_cv[j].log_density, from_cj[j].log_density};
    const bool corrected = (!allowed[0] || ok[0]) && (!allowed[1] || ok[1]);
    T log_term[kNumModels] = {T(0.0), T(0.0)};
    T log_max = T(-std::numeric_limits<double>::infinity());
    for (int i = 0; i < kNumModels; ++i) {
      if (!allowed[i]) continue;
      log_term[i] = log(prior[i][j]) + (corrected ? log_density[i] : T(0.0));
      if (log_term[i] > log_max) log_max = log_term[i];
    }
    T sum = T(0.0);
    T term[kNumModels];
    for (int i = 0; i < kNumModels; ++i) {
      term[i] = allowed[i] ? T(exp(log_term[i] - log_max)) : T(0.0);
      sum += term[i];
    }
    for (int i = 0; i < kNumModels; ++i) {
      weight[i][j] = sum > T(0.0) ? T(term[i] / sum * next.mu(j)) : T(0.0);
    }
  }
  for (int i = 0; i < kNumModels; ++i) s.mu(i) = weight[i][kCvModel] + weight[i][kCjModel];
  // The weights sum to sum_j mu^s_j = 1 up to rounding; renormalised.
  const T total = s.mu.sum();
  if (total > T(0.0)) s.mu /= total;
  d::MomentMatch<ConstantVelocity>(f.x_cv, f.p_cv, from_cv, weight[kCvModel], &s.x_cv, &s.p_cv);
  d::MomentMatch<ConstantJerk>(f.x_cj, f.p_cj, from_cj, weight[kCjModel], &s.x_cj, &s.p_cj);
  d::Fuse(&s);
}

// Smooths one segment: `steps` k = 0 .. N of one filter run without restarts; `out` gets
// N + 1 smoothed states (resized here). lambda = settings.trans. (The whole-track driver,
// core/track/run_imm_smoother.h, runs the same two steps over an ImmSmootherStore and keeps
// only the state at k + 1.)
template <typename T>
void ImmSmooth(const ImmSettings& settings, const std::vector<ImmSmootherInput<T>>& steps,
               std::vector<ImmSmoothedState<T>>* out) {
  const size_t n = steps.size();
  out->assign(n, ImmSmoothedState<T>());
  if (n == 0) return;
  ImmSmoothLast(steps[n - 1].filtered, &(*out)[n - 1]);
  for (size_t k = n - 1; k-- > 0;) {
    ImmSmoothBack(settings, steps[k].filtered, steps[k + 1].dt_s, steps[k + 1].noise,
                  (*out)[k + 1], &(*out)[k]);
  }
}

}  // namespace adsbtrack
