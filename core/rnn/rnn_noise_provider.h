// The RNN-enhanced IMM-KF's noise-parameter provider (paper, section III.C; core/track_filter.h's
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
// means kPaper):
//   kPaper        delta_k (6): the paper's input
//   kPaperPlusMu  delta_k and mu_cj,k, the CJ mode probability after the update (7)
// The trainer (tuning/rnn_trainer.h) computes the very same features with ComputeFeatures.
//
// Inference runs in float (NetworkWeightsF, converted once); Observe allocates nothing per
// step (the heads, once per window, allocate three small vectors: network.h).
//
// WARNING 1: the IMM settings (trans, mu0, p0) the network was trained with are part of the
//            model (training.imm_settings, TrainedImmSettings); running it with others is
//            possible but not what was trained.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <memory>
#include <string>

#include "core/flight.h"
#include "core/imm_filter.h"
#include "core/noise_parameters.h"
#include "core/rnn/model_file.h"
#include "core/rnn/network.h"
#include "core/rnn/sigma_mapping.h"
#include "core/track_filter.h"

namespace adsbtrack::rnn {

enum class FeatureSet { kPaper, kPaperPlusMu };

// "paper" | "paper+mu"; ParseFeatureSet throws std::invalid_argument for anything else.
const char* FeatureSetName(FeatureSet features);
FeatureSet ParseFeatureSet(const std::string& name);
int FeatureDimension(FeatureSet features);

// Unnormalised features after the update at step k: obs o_k, fused position-velocity
// estimate H x_hat_k, CJ mode probability. `out` has FeatureDimension(features) entries.
template <typename Derived>
void ComputeFeatures(FeatureSet features, const Vector6d& obs, const Vector6d& fused_pv,
                     double mu_cj, Eigen::MatrixBase<Derived>* out) {
  out->derived().template head<6>() = obs - fused_pv;
  if (features == FeatureSet::kPaperPlusMu) out->derived()(6) = mu_cj;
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
};

// The RNN-enhanced IMM-KF over one track (filter --method=rnn); `run` and `progress` as
// RunImm's (core/track_filter.h).
void RunRnnFilter(const CartesianTrack& track, const RnnModel& model, FeatureSet features,
                  const ImmSettings& settings, const RunOptions& options, FilterRun* run,
                  RowProgress* progress = nullptr);
FilterRun RunRnnFilter(const CartesianTrack& track, const RnnModel& model, FeatureSet features,
                       const ImmSettings& settings, const RunOptions& options);

}  // namespace adsbtrack::rnn
