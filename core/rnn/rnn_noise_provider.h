// The RNN-enhanced IMM-KF's noise-parameter provider (paper, section III.C; core/track/run_imm.h's
// Provider concept): the network of core/rnn/network.h run online beside the filter, over a
// sliding window of tau = RnnModel::window measurements.
//
//   window 0 (steps 0 .. tau-1 after a (re)start)  sigma = base_sigma (the empirical Theta)
//   after step k:  delta_k = o_k - H x_hat_k       (observation minus the fused estimate after
//                  the update at k; position m, velocity m/s)
//                  x_k = (features(delta_k, ...) - mean) / std      (InputNormalisation)
//                  (h, c) <- LSTM step(h, c, x_k)                   (state carried across windows)
//   when k + 1 is a multiple of tau (k counted from the (re)start):
//                  u = Heads(h);  sigma for the next tau steps = SigmaMapping::Sigmas(u)
// So the sigmas in force at step k depend only on the messages before k (no look-ahead), and
// a track re-initialisation (Reset) restarts at window 0 with h = c = 0.
//
// Features (FeatureSet, recorded in the model's "training" object under "features"; absent
// means "paper"). A set is one or more groups joined by '+' ("paper+innov+nis+mu+dt+speed");
// the entries of x_k follow the groups in this order, whatever the order of the name:
//   paper  delta_k = o_k - H x_hat_k (6): the observation minus the fused estimate after the
//          update (position m, velocity m/s); the paper's input
//   innov  y_k = o_k - sum_j cbar_j H x_j,k^- (6): the fused pre-update innovation, each
//          model's prediction weighted by its predicted mode probability (m, m/s;
//          ImmStepInfo::innovation)
//   nis    log1p(NIS_cv,k), log1p(NIS_cj,k) (2): each model's normalised innovation squared
//          y_j^T S_j^-1 y_j (dimensionless, chi-square with 6 degrees of freedom when
//          consistent, heavy-tailed under manoeuvres: hence log1p)
//   mu     mu_cj,k, the CJ mode probability after the update (1)
//   dt     dt_k = t_k - t_{k-1} (1, s)
//   speed  |v_hat_k|, the norm of the fused velocity after the update (1, m/s)
// At the first message of a segment (Initialize) innov, nis and dt are 0. The range to the
// ground station is deliberately not a feature: the simulator's noise is a function of it.
// Every entry is then standardised with the training statistics (InputNormalisation).
// The trainer (tuning/rnn_trainer.h) computes the very same features with ComputeFeatures,
// on the value part of its Jet filter.
//
// Inference runs in float (NetworkWeightsF, converted once); Observe allocates nothing per
// step (the heads, once per window, allocate three small vectors: network.h).
//
// WARNING 1: the IMM settings (trans, mu0, p0) the network was trained with are part of the
//            model (training.imm_settings, TrainedImmSettings); running it with others is
//            possible but not what was trained.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <memory>
#include <string>

#include "core/track/flight.h"
#include "core/estimation/imm_filter.h"
#include "core/estimation/noise_parameters.h"
#include "core/estimation/scalar_value.h"
#include "core/rnn/model_file.h"
#include "core/rnn/network.h"
#include "core/rnn/sigma_mapping.h"
#include "core/track/run_imm.h"

namespace adsbtrack::rnn {

// The feature groups, in input order (see above), with their entry counts.
enum class FeatureGroup { kPaper, kInnovation, kNis, kMu, kDt, kSpeed };
constexpr int kNumFeatureGroups = 6;
constexpr const char* kFeatureGroupNames[kNumFeatureGroups] = {"paper", "innov", "nis",
                                                                "mu",    "dt",    "speed"};
constexpr int kFeatureGroupSizes[kNumFeatureGroups] = {6, 6, 2, 1, 1, 1};
constexpr int kMaxFeatureDimension = 17;

// A set of feature groups (a bit per FeatureGroup). FeatureSet::kPaper and kPaperPlusMu are
// the two sets of models written before the other groups existed.
class FeatureSet {
 public:
  static const FeatureSet kPaper;
  static const FeatureSet kPaperPlusMu;

  constexpr FeatureSet() = default;  // empty; ParseFeatureSet never returns it
  constexpr FeatureSet With(FeatureGroup group) const {
    return FeatureSet(bits_ | (1u << static_cast<unsigned>(group)));
  }
  constexpr bool Has(FeatureGroup group) const {
    return (bits_ >> static_cast<unsigned>(group)) & 1u;
  }
  constexpr bool empty() const { return bits_ == 0; }
  friend constexpr bool operator==(FeatureSet a, FeatureSet b) { return a.bits_ == b.bits_; }
  friend constexpr bool operator!=(FeatureSet a, FeatureSet b) { return a.bits_ != b.bits_; }

 private:
  constexpr explicit FeatureSet(unsigned bits) : bits_(bits) {}
  unsigned bits_ = 0;
};
inline constexpr FeatureSet FeatureSet::kPaper = FeatureSet().With(FeatureGroup::kPaper);
inline constexpr FeatureSet FeatureSet::kPaperPlusMu =
    FeatureSet::kPaper.With(FeatureGroup::kMu);

// The canonical name: the groups in input order joined by '+' ("paper", "paper+mu", ...).
std::string FeatureSetName(FeatureSet features);
// Groups joined by '+' in any order, each at most once; throws std::invalid_argument
// (naming the groups) for anything else.
FeatureSet ParseFeatureSet(const std::string& name);
int FeatureDimension(FeatureSet features);

// Unnormalised features after the update at step k (see above) from the observation o_k,
// dt_k (0 at a segment's first message) and the filter after that update, for the filter
// of either scalar (the trainer's Jets contribute their value parts: the features are
// constants of the gradient). `out` has FeatureDimension(features) entries.
template <typename T, typename Derived>
void ComputeFeatures(FeatureSet features, const Vector6d& obs, double dt_s,
                     const ImmFilter<T>& filter, Eigen::MatrixBase<Derived>* out) {
  Derived& x = out->derived();
  int i = 0;
  if (features.Has(FeatureGroup::kPaper)) {
    // An unobserved (NaN) component has no residual: 0.
    for (int a = 0; a < 6; ++a) {
      x(i++) = std::isfinite(obs(a)) ? obs(a) - ScalarValue(filter.state()(a)) : 0.0;
    }
  }
  const ImmStepInfo<T>& step = filter.last_step();
  if (features.Has(FeatureGroup::kInnovation)) {
    for (int a = 0; a < 6; ++a) x(i++) = ScalarValue(step.innovation(a));
  }
  if (features.Has(FeatureGroup::kNis)) {
    for (int j = 0; j < kNumModels; ++j) {
      const double nis = ScalarValue(step.nis[j]);
      x(i++) = nis > 0.0 ? std::log1p(std::min(nis, 1e300)) : 0.0;
    }
  }
  if (features.Has(FeatureGroup::kMu)) x(i++) = ScalarValue(filter.mode_probabilities()(kCjModel));
  if (features.Has(FeatureGroup::kDt)) x(i++) = dt_s;
  if (features.Has(FeatureGroup::kSpeed)) {
    double speed_sq = 0.0;
    for (int a = 3; a < 6; ++a) {
      const double v = ScalarValue(filter.state()(a));
      speed_sq += v * v;
    }
    x(i++) = std::sqrt(speed_sq);
  }
}

// The model's feature set (training.features) and IMM settings (training.imm_settings, the
// parameters-JSON form); defaults when absent. Throw InputError (model source) when present
// but invalid, or when the feature dimension differs from the network's input_dim.
FeatureSet ModelFeatureSet(const RnnModel& model, const std::string& source);
ImmSettings TrainedImmSettings(const RnnModel& model, const std::string& source);

class RnnNoiseProvider {
 public:
  static constexpr bool kReportsSigmas = true;

  // Throws std::invalid_argument when the features do not match the network's input_dim.
  RnnNoiseProvider(const RnnModel& model, FeatureSet features);
  // The same with float weights converted once (CastToFloat(model.weights)) and shared by
  // many providers: the live tracker's one per aircraft holds only its own LSTM state.
  RnnNoiseProvider(const RnnModel& model, FeatureSet features,
                   std::shared_ptr<const NetworkWeightsF> weights);
  // The same centred on one track's base and normalisation (track_scaling.h) instead of the
  // model's own: what a model with training.sigma_base "track" runs with.
  RnnNoiseProvider(const RnnModel& model, FeatureSet features,
                   std::shared_ptr<const NetworkWeightsF> weights,
                   const NoiseParameters<double>& base, const SigmaMapping& mapping,
                   const InputNormalisation& normalisation);

  const NoiseParameters<double>& NoiseFor(size_t, const CartesianSample&) const {
    return noise_;
  }
  void Observe(size_t k, const CartesianSample& sample, const ImmFilter<double>& filter);
  void Reset();

  // Steps observed since the last (re)start.
  int steps_since_reset() const { return steps_; }

 private:
  std::shared_ptr<const NetworkWeightsF> weights_;  // immutable, shared
  SigmaMapping mapping_;
  int window_;
  FeatureSet features_;
  Eigen::VectorXd mean_;
  Eigen::VectorXd inverse_std_;
  NoiseParameters<double> base_noise_;
  NoiseParameters<double> noise_;
  LstmStateF state_;
  LstmWorkspaceF workspace_;
  Eigen::VectorXd feature_;   // unnormalised, input_dim
  Eigen::VectorXf input_;     // normalised, input_dim
  int steps_ = 0;
  double previous_t_s_ = 0.0;  // of the last message observed (dt)
};

// The RNN-enhanced IMM-KF over one track (filter --method=rnn); `run` and `progress` as
// RunImm's (core/track/run_imm.h). A model whose training.sigma_base is "track" is centred on
// the track's own noise estimate (core/rnn/track_scaling.h).
void RunRnnFilter(const CartesianTrack& track, const RnnModel& model, FeatureSet features,
                  const ImmSettings& settings, const RunOptions& options, FilterRun* run,
                  RowProgress* progress = nullptr);
FilterRun RunRnnFilter(const CartesianTrack& track, const RnnModel& model, FeatureSet features,
                       const ImmSettings& settings, const RunOptions& options);

struct TrackScaling;  // core/rnn/track_scaling.h
// The same centred on `scaling` (ScalingFor) instead of the track's own estimate.
void RunRnnFilter(const CartesianTrack& track, const RnnModel& model, FeatureSet features,
                  const TrackScaling& scaling, const ImmSettings& settings,
                  const RunOptions& options, FilterRun* run, RowProgress* progress = nullptr);

}  // namespace adsbtrack::rnn
