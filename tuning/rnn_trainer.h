// End-to-end training of the RNN-enhanced IMM-KF (paper, section III.C "Training Algorithm"):
// supervised against the truth, through the IMM-KF, truncated back-propagation over one
// window, MAE + L1 loss, Adam, the model kept is the best on the validation flights.
//
// Windows. A flight is cut into segments at the filter's restarts (RunImm's rule: a gap, or
// divergence_steps consecutive fully gated messages, the latter found while running) and
// each segment into windows of tau consecutive samples (the last one may be shorter);
// window w covers samples [w tau, (w+1) tau) of its segment. Exactly as the inference provider (core/rnn/rnn_noise_provider.h) runs:
//   sigma_0 = base_sigma (empirical);  sigma_w = SigmaMapping(u_{w-1}),  w >= 1,
//   u_{w-1} = Heads(h at the end of window w-1), the LSTM run over window w-1's inputs
//   x_k = normalised features after the update at k (core/rnn/rnn_noise_provider.h).
//
// Window loss (w >= 1, over the n_w samples of the window that carry truth):
//   L_w = 1/(3 n_w) sum_k sum_{a in x,y,z} |p_hat_{k,a} - p_true_{k,a}|       (metres)
// i.e. the mean absolute position error per axis; windows without truth have no loss.
//
// Exact truncated gradient of L_w. The filter state at the window start and the LSTM state at
// the start of window w-1 are constants; so are window w-1's inputs (they were computed from
// the filter before sigma_w acted). Then
//   dL_w/dsigma_w   by ceres::Jet<double,12> through the same ImmFilter<T> over window w,
//                   started from the value state (ImmFilterState::Cast); the Jet run's values
//                   advance the filter (no second double run);
//   dL_w/du_{w-1}   = SigmaMapping::ChainToU;
//   dL_w/dtheta     = BackwardWindow through window w-1's cached forward pass.
//
// Gradient horizon (RnnTrainerOptions::horizon_windows = H >= 1; H = 1 is the paper's
// truncation above). The loss attributed to the sigmas of window w is
//   O_w = L_w + L_{w+1} + ... + L_{w+H-1}
// over the windows of the same segment (a restart ends the horizon: the filter is
// re-initialised there, so later windows do not depend on sigma_w). The filter state is
// carried as ceres::Jet<double,12> across those H windows, the derivative parts seeded on
// sigma_w only: window w+j (j >= 1) runs with its own sigmas
//   sigma_{w+j} = SigmaMapping(u_{w+j-1}),  u_{w+j-1} = Heads(LSTM over window w+j-1's inputs)
// evaluated with the current weights on the value part of the run and then held constant.
// So dO_w/dsigma_w is exact for O_w as a function of sigma_w with the later sigmas fixed; it
// includes the effect of sigma_w on the covariances, mode probabilities and state that later
// windows start from (which H = 1 ignores). Then, as above,
//   dO_w/du_{w-1} = SigmaMapping::ChainToU,  dO_w/dtheta = BackwardWindow(window w-1).
// The omitted terms are the paths through the later sigmas (d sigma_{w+j}/dtheta via the
// LSTM and via the filter features). The lookahead is recomputed for every w (H times the
// Jet work of H = 1); the filter advances by window w's values only. Windows w without
// truth contribute no gradient.
//
// Window loss kind (RnnTrainerOptions::loss): kMeanAbsolute is L_w above (the paper's MAE);
// kMeanSquared uses L_w = 1/(3 n_w) sum_k sum_a (p_hat_{k,a} - p_true_{k,a})^2 (m^2), which
// matches the validation criterion (RMSE). The reported losses (train_loss_m,
// WindowResult::loss_m, MeanWindowLoss) are always the MAE of window w.
//
// Optimisation. The training flights are taken in mini-batches of `batch_flights` flights
// (0, the default: all of them, in flight order; otherwise a new order every epoch from the
// seed, cut into consecutive batches, the last one smaller). The flights of a batch advance
// in lockstep over chunks of `chunk_windows` windows (default 8) until the batch's flights
// end; then the next batch starts. So a step's mini-batch is batch_flights flights x
// chunk_windows windows. Per step the objective is
//   J = (1/M) sum over the M (flight, window) pairs with a loss of L_w  +  lambda sum |W|
// (L1 over the weight matrices, rnn_backward.h), L_w replaced by O_w when H > 1; the
// per-flight gradient sums are reduced in the batch's flight order, and Adam takes one step,
// its gradient's Euclidean norm first clipped to max_gradient_norm when that is > 0
// (tuning/adam.h). Before each chunk, every flight's cached
// forward pass of its last window is recomputed with the current weights from its stored
// initial state and inputs, so each chunk's gradient is exact for the weights it updates.
//
// Parallelism, memory and determinism. The flights of a step are handed to `threads` threads
// in batch order as threads become free; each flight's gradient goes into one of 2 x threads
// buffers, which is added to the step's sum as soon as every earlier flight's has been
// (ForEachReducedInOrder). Each flight's arithmetic is independent of the thread that runs
// it and the reduction order is fixed, so the result depends on the seed only, never on the
// thread count or timing. Memory: the tracks (doubles), per flight of the current batch its
// cursor, filter state and last window's forward pass (~20 kB at hidden 128), and 2 x
// threads gradient vectors; the Jet filters exist only while a window runs.
// Initial weights: InitialiseWeights(shape, seed).
//
// Normalisation: mean and standard deviation of the features over all samples of the
// training flights filtered with the empirical parameters (std < 1e-9 is replaced by 1).
//
// Sigma base (RnnTrainerOptions::sigma_base, core/rnn/track_scaling.h): with kTrack every
// flight's base sigmas are its own noise estimate instead of `empirical`'s noise (which then
// only gives the IMM settings), and its features are divided by its observation sigmas, in
// the normalisation statistics, the windows and validation alike.
//
// Validation after each epoch (and before the first, epoch 0 = the untrained network): the
// inference provider itself (RunRnnFilter) over the validation flights; pooled total RMSE
// (the paper's figure, core/track/metrics.h) and 3-D MAE. The model kept is the one with the
// lowest validation total RMSE (epoch 0 included); without validation flights, the last.
//
// Defaults (not tuned on any test flight): lr 3e-4, lambda 1e-6, 15 epochs, sigma factor
// 10 (each sigma within base/10 .. base*10), window 3, hidden 128, FC 64, chunk 8 windows,
// horizon 2, gradient norm clipped to 1, MAE loss. Horizon, lr and clipping were chosen on uav10's
// validation flights only (08, 09) (docs/design.md, "Evidence: tuning and speed"). The paper's
// behaviour: horizon_windows 1, lr 1e-3, no clip.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "core/track/flight.h"
#include "core/estimation/imm_filter.h"
#include "core/estimation/noise_parameters.h"
#include "core/rnn/model_file.h"
#include "core/rnn/network.h"
#include "core/rnn/rnn_noise_provider.h"
#include "core/rnn/sigma_mapping.h"
#include "core/rnn/track_scaling.h"
#include "core/track/run_imm.h"
#include "tuning/rnn_backward.h"

namespace adsbtrack {

// The window loss minimised (see above).
enum class WindowLoss { kMeanAbsolute, kMeanSquared };

struct RnnTrainerOptions {
  rnn::NetworkShape shape;        // input_dim is set from `features`
  rnn::FeatureSet features = rnn::FeatureSet::kPaper;
  int window = 3;                 // tau
  int epochs = 15;
  double learning_rate = 3e-4;
  double l1_lambda = 1e-6;
  double sigma_factor = rnn::kDefaultSigmaFactor;
  // kModel: every flight centred on `empirical` (the paper); kTrack: each flight on its own
  // noise estimate, with scale-free inputs (core/rnn/track_scaling.h).
  rnn::SigmaBase sigma_base = rnn::SigmaBase::kModel;
  int chunk_windows = 8;          // windows per Adam step
  int batch_flights = 0;          // flights per mini-batch; 0: all training flights
  int horizon_windows = 2;        // H: windows of loss per sigma_w (1 = paper's truncation)
  double max_gradient_norm = 1.0; // Adam clipping of the chunk gradient; <= 0: none
  WindowLoss loss = WindowLoss::kMeanAbsolute;
  int threads = 2;
  std::uint64_t seed = 1;
  RunOptions run;                 // gap_s: the restart rule
  bool progress = true;           // one LOG(INFO) line per epoch
};

struct EpochRecord {
  int epoch = 0;                  // 0: before training
  double train_loss_m = kNaN;     // mean L_w over the epoch's windows (no L1 term)
  double val_mae_3d_m = kNaN;
  double val_rmse_total_m = kNaN;
  double seconds = 0.0;           // the whole epoch, validation included
  long steps = 0;                 // training steps: samples run through the Jet filter as
                                  // window w >= 1 (forward, horizon, backward)
  double step_seconds = 0.0;      // the epoch without its validation
};

struct RnnTrainingResult {
  rnn::RnnModel model;            // best on validation; training record filled in
  std::vector<EpochRecord> epochs;
  int best_epoch = 0;
  double seconds = 0.0;
  long steps = 0;                 // training steps over all epochs (EpochRecord::steps)
  double steps_per_second = 0.0;  // steps / the epochs' time without validation
};

// Throws std::invalid_argument for bad options or no training flight with truth.
RnnTrainingResult TrainRnn(const std::vector<CartesianTrack>& train,
                           const std::vector<CartesianTrack>& val,
                           const ImmParameters& empirical, const RnnTrainerOptions& options);

// The training objective's data term at fixed weights: mean L_w over every window w >= 1 of
// `tracks` with truth (what an epoch's train_loss_m averages while the weights move).
// The base sigmas are the model's; `empirical` gives the IMM settings.
double MeanWindowLoss(const std::vector<CartesianTrack>& tracks, const rnn::RnnModel& model,
                      const ImmParameters& empirical, rnn::FeatureSet features,
                      const RunOptions& options);

// The trainer's forward pass over one track at the model's weights: every sample's fused
// position-velocity estimate as training computes it (the first window of a segment on the
// base sigmas in double, later windows on the network's sigmas from double weights, the Jet
// filter's value part). The inference provider runs float weights: its estimates agree to
// the float rounding of the sigmas (tests/tuning/rnn_trainer_features_test.cc).
std::vector<Vector6d> TrainingForwardEstimates(const CartesianTrack& track,
                                               const rnn::RnnModel& model,
                                               const ImmParameters& empirical,
                                               rnn::FeatureSet features,
                                               const RunOptions& options);

// Feature statistics of `tracks` filtered with `empirical` (see above); with kTrack, each
// track filtered with its own noise estimate and its features divided by rnn::FeatureScale.
rnn::InputNormalisation ComputeNormalisation(const std::vector<CartesianTrack>& tracks,
                                             const ImmParameters& empirical,
                                             rnn::FeatureSet features,
                                             const RunOptions& options,
                                             rnn::SigmaBase sigma_base = rnn::SigmaBase::kModel);

// Where a flight's run stands between windows: the next sample, and the count of
// consecutive fully gated messages (RunImm's divergence rule).
struct TrainingCursor {
  size_t next = 0;
  int consecutive_gated = 0;
};

// RunImm's restart rule at sample k (RestartAt, core/track/run_imm.h) as a yes / no.
bool RestartsAt(const CartesianTrack& track, size_t k, int consecutive_gated,
                const RunOptions& options);

// The first window of a segment, filtered with the constant base sigmas from
// cursor->next (which must restart): at most `window` samples, ending before the next
// restart. Advances the cursor.
struct WindowResult {
  size_t begin = 0, end = 0;            // samples [begin, end)
  ImmFilterState<double> end_state;
  std::vector<Eigen::VectorXd> inputs;  // normalised features, one per sample
  std::vector<Vector6d> estimates;      // fused position-velocity estimate, one per sample
  double loss_m = 0.0;                  // L_w as defined above (0 without truth)
  int truth_rows = 0;
  // RunTrainingWindow only: the objective O_w differentiated (sum of the horizon's window
  // losses of kind GradientOptions::loss), and the sigmas used for windows w+1..w+H-1
  // (fewer when the horizon ends at a restart or the end of the track).
  double objective = 0.0;
  std::vector<rnn::OutputVector<double>> later_sigmas;
  // Window w's forward pass (the LSTM over `inputs` from previous.final_state()), when the
  // horizon computed it for window w+1's sigmas; the caller reuses it for window w+1.
  std::optional<rnn::WindowCache> forward;
};

// How RunTrainingWindow forms its objective. `fixed_later_sigmas`, when not null, replaces
// the network-derived sigmas of windows w+1.. (entry j-1 for window w+j; the horizon ends
// early when it has fewer entries): the finite-difference tests hold them constant this way.
struct GradientOptions {
  int horizon_windows = 1;
  WindowLoss loss = WindowLoss::kMeanAbsolute;
  const std::vector<rnn::OutputVector<double>>* fixed_later_sigmas = nullptr;
};
WindowResult RunFirstWindow(const CartesianTrack& track, int window, const ImmSettings& settings,
                            const NoiseParameters<double>& base,
                            const rnn::InputNormalisation& normalisation,
                            rnn::FeatureSet features, const RunOptions& options,
                            TrainingCursor* cursor);

// One window w >= 1 from cursor->next (which must not restart): sigma_w from previous.u, the
// Jet run from `start`, at most `window` samples ending before the next restart, L_w and,
// when `gradient` is not null, gradient += dO_w/dtheta (truncated as above; nothing is
// added without truth rows in window w or for a non-finite objective, and truth_rows is then
// 0). The cursor, end_state and inputs are window w's: the horizon's lookahead (when
// horizon_windows > 1) runs on copies.
WindowResult RunTrainingWindow(const rnn::NetworkWeights& weights,
                               const rnn::SigmaMapping& mapping, const ImmSettings& settings,
                               const rnn::WindowCache& previous,
                               const ImmFilterState<double>& start, const CartesianTrack& track,
                               int window, const rnn::InputNormalisation& normalisation,
                               rnn::FeatureSet features, const RunOptions& options,
                               TrainingCursor* cursor, Eigen::VectorXd* gradient,
                               const GradientOptions& gradient_options = GradientOptions());

}  // namespace adsbtrack
