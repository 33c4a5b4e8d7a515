#include "tuning/rnn_trainer.h"

#include <ceres/jet.h>
#include <glog/logging.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <optional>
#include <numeric>
#include <random>
#include <stdexcept>
#include <string>
#include <thread>

#include "core/io/params_json.h"
#include "core/track/metrics.h"
#include "core/noise/track_noise_estimate.h"
#include "tuning/adam.h"
#include "tuning/filter_pass.h"

namespace adsbtrack {
namespace {

using Jet = ceres::Jet<double, kThetaSize>;

double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// ComputeFeatures (core/rnn/rnn_noise_provider.h) of the filter after step k, normalised.
template <typename T>
Eigen::VectorXd NormalisedFeatures(rnn::FeatureSet features, const Vector6d& obs, double dt_s,
                                   const ImmFilter<T>& filter,
                                   const rnn::InputNormalisation& normalisation) {
  // Inline storage (at most kMaxFeatureDimension features): with the Jet-inlining flags GCC
  // otherwise warns that the heap pointer of a VectorXd could be null when it is written.
  Eigen::Matrix<double, Eigen::Dynamic, 1, 0, rnn::kMaxFeatureDimension, 1> feature(
      rnn::FeatureDimension(features));
  rnn::ComputeFeatures(features, obs, dt_s, filter, &feature);
  return normalisation.Apply(feature);
}

// Runs `body(i)` for i in [0, count) with item i on thread i mod threads; the first
// exception (in item order) is rethrown after all threads joined.
template <class Body>
void ForEachFlight(int count, int threads, const Body& body) {
  std::vector<std::exception_ptr> errors(static_cast<size_t>(count));
  auto run = [&](int thread) {
    for (int i = thread; i < count; i += threads) {
      try {
        body(i);
      } catch (...) {
        errors[static_cast<size_t>(i)] = std::current_exception();
      }
    }
  };
  if (threads <= 1 || count <= 1) {
    run(0);
    for (int t = 1; t < threads; ++t) run(t);
  } else {
    std::vector<std::thread> pool;
    for (int t = 0; t < std::min(threads, count); ++t) pool.emplace_back(run, t);
    for (std::thread& thread : pool) thread.join();
  }
  for (const std::exception_ptr& error : errors) {
    if (error) std::rethrow_exception(error);
  }
}

// Pooled validation figures of the RNN-enhanced filter (the inference provider).
struct Validation {
  double mae_3d_m = kNaN;
  double rmse_total_m = kNaN;
};

Validation Validate(const std::vector<CartesianTrack>& val, const rnn::RnnModel& model,
                    rnn::FeatureSet features, const ImmSettings& settings,
                    const RunOptions& options, int threads) {
  Validation result;
  if (val.empty()) return result;
  std::vector<FilterRun> runs(val.size());
  ForEachFlight(static_cast<int>(val.size()), threads, [&](int i) {
    runs[static_cast<size_t>(i)] =
        rnn::RunRnnFilter(val[static_cast<size_t>(i)], model, features, settings, options);
  });
  CartesianTrack pooled;
  FilterRun pooled_run;
  for (size_t i = 0; i < val.size(); ++i) {
    pooled.samples.insert(pooled.samples.end(), val[i].samples.begin(), val[i].samples.end());
    pooled_run.rows.insert(pooled_run.rows.end(), runs[i].rows.begin(), runs[i].rows.end());
  }
  const ErrorMetrics metrics = ComputeErrorMetrics(pooled, pooled_run);
  result.mae_3d_m = metrics.mae_3d_m;
  result.rmse_total_m = metrics.rmse_total_m;
  return result;
}

// The flights' shuffle: its own generator (one per random source), seeded from the weights'
// seed with this salt.
constexpr std::uint64_t kShuffleSeedSalt = 0x5eedf1195ULL;

// Fisher-Yates with j = rng() mod (i + 1) (a bias below 2^-50 for any flight count), written
// out so that the order does not depend on the standard library's shuffle.
void ShuffleFlights(std::vector<int>* order, std::mt19937_64* rng) {
  for (size_t i = order->size(); i-- > 1;) {
    const size_t j = static_cast<size_t>((*rng)() % static_cast<std::uint64_t>(i + 1));
    std::swap((*order)[i], (*order)[j]);
  }
}

// Runs compute(i, buffer) for i in [0, count) on `threads` threads, i taken in increasing
// order, each into a zeroed buffer of `size` entries from a pool of 2 * threads, and
// reduce(i, buffer) in the order i = 0, 1, ... (under a lock, by the thread that completes
// the sequence). So at most 2 * threads buffers exist whatever `count`, and the reduction is
// the same sequence of operations for every thread count and timing. The first exception
// (in item order) is rethrown after all threads joined, and nothing is reduced after it.
// No deadlock: the lowest unreduced item has been taken (items are taken in order) and is
// still running, so it frees a buffer.
template <class Compute, class Reduce>
void ForEachReducedInOrder(int count, int threads, Eigen::Index size, const Compute& compute,
                           const Reduce& reduce) {
  if (count <= 0) return;
  threads = std::max(1, std::min(threads, count));
  std::vector<Eigen::VectorXd> pool(static_cast<size_t>(2 * threads));
  std::vector<int> free_buffers;
  for (int b = static_cast<int>(pool.size()); b-- > 0;) free_buffers.push_back(b);
  std::vector<int> done(static_cast<size_t>(count), -1);  // buffer of a finished item
  std::vector<std::exception_ptr> errors(static_cast<size_t>(count));
  std::mutex mutex;
  std::condition_variable buffer_freed;
  int next_item = 0;
  int next_reduce = 0;
  bool failed = false;
  auto worker = [&] {
    while (true) {
      int item = 0;
      int buffer = 0;
      {
        std::unique_lock<std::mutex> lock(mutex);
        buffer_freed.wait(lock, [&] { return next_item >= count || failed || !free_buffers.empty(); });
        if (next_item >= count || failed) return;
        item = next_item++;
        buffer = free_buffers.back();
        free_buffers.pop_back();
      }
      Eigen::VectorXd& values = pool[static_cast<size_t>(buffer)];
      std::exception_ptr error;
      try {
        if (values.size() != size) values.resize(size);
        values.setZero();
        compute(item, &values);
      } catch (...) {
        error = std::current_exception();
      }
      std::lock_guard<std::mutex> lock(mutex);
      done[static_cast<size_t>(item)] = buffer;
      if (error) {
        errors[static_cast<size_t>(item)] = error;
        failed = true;
      }
      while (!failed && next_reduce < count && done[static_cast<size_t>(next_reduce)] >= 0) {
        const int reduced = done[static_cast<size_t>(next_reduce)];
        reduce(next_reduce, pool[static_cast<size_t>(reduced)]);
        free_buffers.push_back(reduced);
        ++next_reduce;
      }
      if (failed) free_buffers.push_back(buffer);
      buffer_freed.notify_all();
    }
  };
  if (threads == 1) {
    worker();
  } else {
    std::vector<std::thread> pool_threads;
    for (int t = 0; t < threads; ++t) pool_threads.emplace_back(worker);
    for (std::thread& thread : pool_threads) thread.join();
  }
  for (const std::exception_ptr& error : errors) {
    if (error) std::rethrow_exception(error);
  }
}

// Per training flight: where it is in the epoch, and its losses in the current chunk.
struct FlightProgress {
  TrainingCursor cursor;
  bool in_segment = false;    // a window of the current segment has run
  ImmFilterState<double> filter_state;
  rnn::WindowCache previous;  // forward pass of the last window processed
  double loss_sum = 0.0;
  int loss_count = 0;
  long steps = 0;             // samples run through the Jet filter as a training window
  std::vector<Vector6d>* estimates = nullptr;  // when set, every sample's fused estimate
};

// RunImm's provider for the normalisation: the constant empirical sigmas, and the sums of
// the features (ComputeFeatures, with dt as RnnNoiseProvider forms it) after every step.
class FeatureRecorder {
 public:
  static constexpr bool kReportsSigmas = false;

  // Each feature is divided by `scale` (rnn::FeatureScale; ones for a model-based base).
  FeatureRecorder(const NoiseParameters<double>& noise, rnn::FeatureSet features,
                  const Eigen::VectorXd& scale, Eigen::VectorXd* sum, Eigen::VectorXd* sum_sq,
                  double* n)
      : noise_(noise), features_(features), inverse_scale_(scale.cwiseInverse()), sum_(sum),
        sum_sq_(sum_sq), n_(n), feature_(rnn::FeatureDimension(features)) {}

  const NoiseParameters<double>& NoiseFor(size_t, const CartesianSample&) const { return noise_; }
  void Observe(size_t, const CartesianSample& sample, const ImmFilter<double>& filter) {
    const double dt_s = steps_ == 0 ? 0.0 : sample.t_s - previous_t_s_;
    previous_t_s_ = sample.t_s;
    ++steps_;
    rnn::ComputeFeatures(features_, sample.obs, dt_s, filter, &feature_);
    feature_ = feature_.cwiseProduct(inverse_scale_);
    *sum_ += feature_;
    *sum_sq_ += feature_.cwiseProduct(feature_);
    *n_ += 1.0;
  }
  void Reset() { steps_ = 0; }

 private:
  NoiseParameters<double> noise_;
  rnn::FeatureSet features_;
  Eigen::VectorXd inverse_scale_;
  Eigen::VectorXd* sum_;
  Eigen::VectorXd* sum_sq_;
  double* n_;
  Eigen::VectorXd feature_;
  int steps_ = 0;
  double previous_t_s_ = 0.0;
};

void ValidateOptions(const RnnTrainerOptions& options) {
  if (options.window < 1) throw std::invalid_argument("rnn trainer: window must be >= 1");
  if (options.epochs < 1) throw std::invalid_argument("rnn trainer: epochs must be >= 1");
  if (!(options.learning_rate > 0.0) || !std::isfinite(options.learning_rate)) {
    throw std::invalid_argument("rnn trainer: learning rate must be finite and > 0");
  }
  if (!(options.l1_lambda >= 0.0) || !std::isfinite(options.l1_lambda)) {
    throw std::invalid_argument("rnn trainer: L1 lambda must be finite and >= 0");
  }
  if (!(options.sigma_factor >= 1.0) || !std::isfinite(options.sigma_factor)) {
    throw std::invalid_argument("rnn trainer: sigma factor must be finite and >= 1");
  }
  if (options.chunk_windows < 1) throw std::invalid_argument("rnn trainer: chunk must be >= 1");
  if (options.batch_flights < 0) {
    throw std::invalid_argument("rnn trainer: batch_flights must be >= 0 (0: all flights)");
  }
  if (options.features.empty()) throw std::invalid_argument("rnn trainer: no feature group");
  if (options.threads < 1) throw std::invalid_argument("rnn trainer: threads must be >= 1");
  if (options.horizon_windows < 1) {
    throw std::invalid_argument("rnn trainer: horizon_windows must be >= 1");
  }
  if (!std::isfinite(options.max_gradient_norm)) {
    throw std::invalid_argument("rnn trainer: max gradient norm must be finite");
  }
}

// Processes the next `count` windows of one flight (fewer at its end), continuing from *p:
// the previous window's forward pass is first recomputed with `weights`. Accumulates the
// window losses into p->loss_sum / loss_count and, when `gradient` is set, the gradients.
void AdvanceFlight(const CartesianTrack& track, const rnn::NetworkWeights& weights,
                   const rnn::TrackScaling& scaling, const ImmSettings& settings,
                   rnn::FeatureSet features, int window, const RunOptions& options,
                   size_t count, FlightProgress* p, Eigen::VectorXd* gradient,
                   const GradientOptions& gradient_options) {
  const size_t n = track.samples.size();
  if (p->cursor.next >= n) return;
  if (p->in_segment) {
    p->previous = rnn::ForwardWindow(weights, p->previous.initial_state, p->previous.inputs);
  }
  for (size_t w = 0; w < count && p->cursor.next < n; ++w) {
    if (!p->in_segment ||
        RestartsAt(track, p->cursor.next, p->cursor.consecutive_gated, options)) {
      WindowResult first = RunFirstWindow(track, window, settings, scaling.base,
                                          scaling.normalisation, features, options, &p->cursor);
      p->filter_state = first.end_state;
      if (p->estimates != nullptr) {
        p->estimates->insert(p->estimates->end(), first.estimates.begin(), first.estimates.end());
      }
      p->previous =
          rnn::ForwardWindow(weights, rnn::InitialState<double>(weights.shape), first.inputs);
      p->in_segment = true;
      continue;
    }
    WindowResult step = RunTrainingWindow(weights, scaling.mapping, settings, p->previous,
                                          p->filter_state, track, window, scaling.normalisation,
                                          features, options, &p->cursor, gradient,
                                          gradient_options);
    if (step.truth_rows > 0) {
      p->loss_sum += step.loss_m;
      ++p->loss_count;
    }
    p->steps += static_cast<long>(step.end - step.begin);
    if (p->estimates != nullptr) {
      p->estimates->insert(p->estimates->end(), step.estimates.begin(), step.estimates.end());
    }
    p->filter_state = step.end_state;
    p->previous = step.forward.has_value()
                      ? std::move(*step.forward)
                      : rnn::ForwardWindow(weights, p->previous.final_state(), step.inputs);
  }
}

}  // namespace

bool RestartsAt(const CartesianTrack& track, size_t k, int consecutive_gated,
                const RunOptions& options) {
  return RestartAt(track, k, consecutive_gated, options) != Restart::kNone;
}

rnn::InputNormalisation ComputeNormalisation(const std::vector<CartesianTrack>& tracks,
                                             const ImmParameters& empirical,
                                             rnn::FeatureSet features,
                                             const RunOptions& options,
                                             rnn::SigmaBase sigma_base) {
  const int dim = rnn::FeatureDimension(features);
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(dim);
  Eigen::VectorXd sum_sq = Eigen::VectorXd::Zero(dim);
  double n = 0.0;
  for (const CartesianTrack& track : tracks) {
    const bool own_base = sigma_base == rnn::SigmaBase::kTrack;
    const NoiseParameters<double> base = own_base ? EstimateTrackNoise(track).noise
                                                  : empirical.noise;
    FeatureRecorder recorder(base, features,
                             own_base ? rnn::FeatureScale(features, base.r_sigma)
                                      : Eigen::VectorXd::Ones(dim),
                             &sum, &sum_sq, &n);
    RunImm(track, empirical.settings, options, &recorder);
  }
  rnn::InputNormalisation normalisation;
  normalisation.mean = Eigen::VectorXd::Zero(dim);
  normalisation.std = Eigen::VectorXd::Ones(dim);
  if (n < 1.0) return normalisation;
  normalisation.mean = sum / n;
  for (int i = 0; i < dim; ++i) {
    const double variance = std::max(0.0, sum_sq(i) / n - normalisation.mean(i) * normalisation.mean(i));
    const double sd = std::sqrt(variance);
    normalisation.std(i) = sd < 1e-9 ? 1.0 : sd;
  }
  return normalisation;
}

WindowResult RunFirstWindow(const CartesianTrack& track, int window, const ImmSettings& settings,
                            const NoiseParameters<double>& base,
                            const rnn::InputNormalisation& normalisation,
                            rnn::FeatureSet features, const RunOptions& options,
                            TrainingCursor* cursor) {
  WindowResult result;
  result.begin = cursor->next;
  if (!RestartsAt(track, result.begin, cursor->consecutive_gated, options)) {
    throw std::invalid_argument("RunFirstWindow: the sample does not start a segment");
  }
  ImmFilter<double> filter(settings);
  double abs_sum = 0.0;
  size_t k = result.begin;
  for (; k < track.samples.size() && k < result.begin + static_cast<size_t>(window); ++k) {
    const CartesianSample& sample = track.samples[k];
    if (k == result.begin) {
      filter.Initialize(sample.obs, base);
      cursor->consecutive_gated = 0;
    } else {
      if (RestartsAt(track, k, cursor->consecutive_gated, options)) break;
      const ImmStepInfo<double> info =
          filter.Step(sample.t_s - track.samples[k - 1].t_s, sample.obs, base);
      cursor->consecutive_gated = info.partly_gated() ? cursor->consecutive_gated + 1 : 0;
    }
    const Vector6d fused = filter.state().head<6>();
    if (sample.has_truth) {
      abs_sum += (fused.head<3>() - sample.truth.head<3>()).cwiseAbs().sum();
      ++result.truth_rows;
    }
    const double dt_s = k == result.begin ? 0.0 : sample.t_s - track.samples[k - 1].t_s;
    result.inputs.push_back(NormalisedFeatures(features, sample.obs, dt_s, filter, normalisation));
    result.estimates.push_back(fused);
  }
  result.end = k;
  cursor->next = k;
  if (result.truth_rows > 0) result.loss_m = abs_sum / (3.0 * result.truth_rows);
  result.end_state = filter.filter_state();
  return result;
}

namespace {

// One window of the Jet filter from cursor->next (which must not restart): at most `window`
// samples, ending before the next restart. Returns the window loss of kind `loss` as a Jet
// (zero without truth); *mae_sum / *truth_rows receive the MAE sum and the truth count,
// `inputs` (when not null) the normalised features of the value part and `estimates` (when
// not null) its fused position-velocity estimates.
Jet RunJetWindow(const CartesianTrack& track, int window, const NoiseParameters<Jet>& noise,
                 WindowLoss loss, const rnn::InputNormalisation& normalisation,
                 rnn::FeatureSet features, const RunOptions& options, ImmFilter<Jet>* filter,
                 TrainingCursor* cursor, double* mae_sum, int* truth_rows,
                 std::vector<Eigen::VectorXd>* inputs, std::vector<Vector6d>* estimates) {
  Jet loss_sum(0.0);
  *mae_sum = 0.0;
  *truth_rows = 0;
  const size_t begin = cursor->next;
  size_t k = begin;
  for (; k < track.samples.size() && k < begin + static_cast<size_t>(window); ++k) {
    if (k > begin && RestartsAt(track, k, cursor->consecutive_gated, options)) break;
    const CartesianSample& sample = track.samples[k];
    const double dt_s = sample.t_s - track.samples[k - 1].t_s;
    const ImmStepInfo<Jet> info = filter->Step(Jet(dt_s), sample.obs.cast<Jet>(), noise);
    cursor->consecutive_gated = info.partly_gated() ? cursor->consecutive_gated + 1 : 0;
    if (sample.has_truth) {
      for (int a = 0; a < 3; ++a) {
        const Jet error = filter->state()(a) - sample.truth(a);
        loss_sum += loss == WindowLoss::kMeanSquared ? error * error : ceres::abs(error);
        *mae_sum += std::abs(error.a);
      }
      ++*truth_rows;
    }
    if (inputs != nullptr) {
      inputs->push_back(NormalisedFeatures(features, sample.obs, dt_s, *filter, normalisation));
    }
    if (estimates != nullptr) {
      Vector6d fused;
      for (int i = 0; i < 6; ++i) fused(i) = filter->state()(i).a;
      estimates->push_back(fused);
    }
  }
  cursor->next = k;
  if (*truth_rows == 0) return Jet(0.0);
  return loss_sum / (3.0 * *truth_rows);
}

}  // namespace

WindowResult RunTrainingWindow(const rnn::NetworkWeights& weights,
                               const rnn::SigmaMapping& mapping, const ImmSettings& settings,
                               const rnn::WindowCache& previous,
                               const ImmFilterState<double>& start, const CartesianTrack& track,
                               int window, const rnn::InputNormalisation& normalisation,
                               rnn::FeatureSet features, const RunOptions& options,
                               TrainingCursor* cursor, Eigen::VectorXd* gradient,
                               const GradientOptions& gradient_options) {
  WindowResult result;
  result.begin = cursor->next;
  if (result.begin >= track.samples.size() ||
      RestartsAt(track, result.begin, cursor->consecutive_gated, options)) {
    throw std::invalid_argument("RunTrainingWindow: the sample starts a segment (the first "
                                "window has no network-driven sigmas: RunFirstWindow)");
  }
  if (gradient_options.horizon_windows < 1) {
    throw std::invalid_argument("RunTrainingWindow: horizon_windows must be >= 1");
  }
  const rnn::OutputVector<double> sigma = mapping.Sigmas(previous.u);
  Eigen::Matrix<Jet, kThetaSize, 1> sigma_jet;
  for (int i = 0; i < kThetaSize; ++i) sigma_jet(i) = Jet(sigma(i), i);
  const NoiseParameters<Jet> noise = NoiseParameters<Jet>::FromFlat(sigma_jet);

  ImmFilter<Jet> filter(settings);
  filter.set_filter_state(start.Cast<Jet>());
  double mae_sum = 0.0;
  Jet objective = RunJetWindow(track, window, noise, gradient_options.loss, normalisation,
                               features, options, &filter, cursor, &mae_sum,
                               &result.truth_rows, &result.inputs, &result.estimates);
  result.end = cursor->next;
  result.end_state = filter.filter_state().Cast<double>();
  if (result.truth_rows == 0) return result;
  result.loss_m = mae_sum / (3.0 * result.truth_rows);

  // The horizon: windows w+1..w+H-1 continue the Jet run (derivatives still w.r.t. sigma_w)
  // with their own sigmas as constants.
  const std::vector<rnn::OutputVector<double>>* fixed = gradient_options.fixed_later_sigmas;
  TrainingCursor look = *cursor;
  rnn::LstmState lstm = previous.final_state();
  std::vector<Eigen::VectorXd> last_inputs = result.inputs;
  for (int j = 1; j < gradient_options.horizon_windows; ++j) {
    if (look.next >= track.samples.size() ||
        RestartsAt(track, look.next, look.consecutive_gated, options)) {
      break;
    }
    rnn::OutputVector<double> later;
    if (fixed != nullptr) {
      if (static_cast<size_t>(j) > fixed->size()) break;
      later = (*fixed)[static_cast<size_t>(j - 1)];
    } else {
      rnn::WindowCache cache = rnn::ForwardWindow(weights, lstm, last_inputs);
      later = mapping.Sigmas(cache.u);
      lstm = cache.final_state();
      if (j == 1) result.forward = std::move(cache);  // window w's own forward pass
    }
    result.later_sigmas.push_back(later);
    const Eigen::Matrix<Jet, kThetaSize, 1> later_jet = later.cast<Jet>();
    const NoiseParameters<Jet> later_noise = NoiseParameters<Jet>::FromFlat(later_jet);
    std::vector<Eigen::VectorXd> inputs;
    double later_mae = 0.0;
    int later_rows = 0;
    objective += RunJetWindow(track, window, later_noise, gradient_options.loss,
                              normalisation, features, options, &filter, &look, &later_mae,
                              &later_rows, fixed != nullptr ? nullptr : &inputs, nullptr);
    last_inputs = std::move(inputs);
  }

  result.objective = objective.a;
  const rnn::OutputVector<double> dobjective_dsigma = objective.v;
  if (!std::isfinite(objective.a) || !dobjective_dsigma.allFinite()) {
    result.truth_rows = 0;  // a diverged window contributes nothing
    return result;
  }
  if (gradient != nullptr) {
    rnn::BackwardWindow(weights, previous, mapping.ChainToU(previous.u, dobjective_dsigma),
                        gradient);
  }
  return result;
}

namespace {

int TruthRowCount(const std::vector<CartesianTrack>& tracks) {
  int truth_rows = 0;
  for (const CartesianTrack& track : tracks) {
    for (const CartesianSample& sample : track.samples) truth_rows += sample.has_truth ? 1 : 0;
  }
  return truth_rows;
}

// The untrained model: the features' normalisation over the training flights, the sigma
// mapping around the empirical sigmas, weights from options.seed, and the start of its
// training record.
void InitialiseModel(const std::vector<CartesianTrack>& train, const ImmParameters& empirical,
                     const RnnTrainerOptions& options, const rnn::NetworkShape& shape,
                     rnn::RnnModel* model) {
  model->window = options.window;
  model->normalisation = ComputeNormalisation(train, empirical, options.features, options.run,
                                              options.sigma_base);
  model->sigma_mapping =
      rnn::SigmaMapping::WithFactor(empirical.noise.Flat(), options.sigma_factor);
  model->weights = rnn::InitialiseWeights(shape, options.seed);
  model->training = Json::Object();
  model->training.Set("features", Json(rnn::FeatureSetName(options.features)));
  model->training.Set("sigma_base", Json(rnn::SigmaBaseName(options.sigma_base)));
  model->training.Set("imm_settings", ImmParametersToJson(empirical));
}

// Each training flight's base, mapping and normalisation (the model's own, or centred on
// the flight's noise estimate: core/rnn/track_scaling.h).
std::vector<rnn::TrackScaling> TrackScalings(const std::vector<CartesianTrack>& train,
                                             const rnn::RnnModel& model,
                                             const RnnTrainerOptions& options) {
  std::vector<rnn::TrackScaling> scalings;
  scalings.reserve(train.size());
  for (const CartesianTrack& track : train) {
    scalings.push_back(
        rnn::ScalingForTrack(model, options.features, options.sigma_base, track));
  }
  return scalings;
}

void RecordValidation(const std::vector<CartesianTrack>& val, const rnn::RnnModel& model,
                      const ImmSettings& settings, const RnnTrainerOptions& options,
                      EpochRecord* record) {
  const Validation v = Validate(val, model, options.features, settings, options.run,
                                options.threads);
  record->val_mae_3d_m = v.mae_3d_m;
  record->val_rmse_total_m = v.rmse_total_m;
}

// What one epoch's training steps produced: the sum and count of the window losses (m) and
// the training steps.
struct EpochTotals {
  double loss_sum = 0.0;
  int loss_count = 0;
  long steps = 0;
};

// The optimisation of the network's weights: per epoch the flights in batches of
// batch_flights (their order shuffled each epoch when there are several batches), each
// batch advanced chunk_windows windows per flight per Adam step, the gradient the mean over
// the batch's window losses plus the L1 term.
class EpochTrainer {
 public:
  EpochTrainer(const std::vector<CartesianTrack>& train,
               const std::vector<rnn::TrackScaling>& scalings, const ImmSettings& settings,
               const RnnTrainerOptions& options, const rnn::NetworkShape& shape,
               const rnn::NetworkWeights& initial)
      : train_(train),
        scalings_(scalings),
        settings_(settings),
        options_(options),
        parameter_count_(rnn::ParameterCount(shape)),
        flights_(static_cast<int>(train.size())),
        batch_(options.batch_flights <= 0 ? flights_
                                          : std::min(options.batch_flights, flights_)),
        chunk_(static_cast<size_t>(options.chunk_windows)),
        adam_(parameter_count_, AdamConfig(options)),
        parameters_(rnn::PackParameters(initial)),
        order_(static_cast<size_t>(flights_)),
        shuffle_rng_(options.seed ^ kShuffleSeedSalt) {
    gradient_options_.horizon_windows = options.horizon_windows;
    gradient_options_.loss = options.loss;
    // One batch (the default) keeps the flight order.
    std::iota(order_.begin(), order_.end(), 0);
  }

  // One epoch over every training flight; updates model->weights.
  EpochTotals RunEpoch(rnn::RnnModel* model) {
    EpochTotals totals;
    if (batch_ < flights_) ShuffleFlights(&order_, &shuffle_rng_);
    for (int first = 0; first < flights_; first += batch_) {
      const std::vector<int> members(order_.begin() + first,
                                     order_.begin() + std::min(first + batch_, flights_));
      RunBatch(members, model, &totals);
    }
    return totals;
  }

 private:
  static AdamOptions AdamConfig(const RnnTrainerOptions& options) {
    AdamOptions adam_options;
    adam_options.learning_rate = options.learning_rate;
    adam_options.max_gradient_norm = options.max_gradient_norm;
    return adam_options;
  }

  // Until every member flight is done: each advances one chunk (in parallel, the gradients
  // reduced in member order so the sum does not depend on the threads), then one Adam step
  // on the mean gradient.
  void RunBatch(const std::vector<int>& members, rnn::RnnModel* model, EpochTotals* totals) {
    const int size = static_cast<int>(members.size());
    std::vector<FlightProgress> progress(members.size());
    auto any_left = [&] {
      for (int m = 0; m < size; ++m) {
        const size_t f = static_cast<size_t>(members[static_cast<size_t>(m)]);
        if (progress[static_cast<size_t>(m)].cursor.next < train_[f].samples.size()) return true;
      }
      return false;
    };
    while (any_left()) {
      const rnn::NetworkWeights& weights = model->weights;
      Eigen::VectorXd gradient = Eigen::VectorXd::Zero(parameter_count_);
      int count = 0;
      ForEachReducedInOrder(
          size, options_.threads, parameter_count_,
          [&](int m, Eigen::VectorXd* flight_gradient) {
            FlightProgress& p = progress[static_cast<size_t>(m)];
            p.loss_sum = 0.0;
            p.loss_count = 0;
            const size_t f = static_cast<size_t>(members[static_cast<size_t>(m)]);
            AdvanceFlight(train_[f], weights, scalings_[f], settings_, options_.features,
                          options_.window, options_.run, chunk_, &p, flight_gradient,
                          gradient_options_);
          },
          [&](int m, const Eigen::VectorXd& flight_gradient) {
            const FlightProgress& p = progress[static_cast<size_t>(m)];
            gradient += flight_gradient;
            count += p.loss_count;
            totals->loss_sum += p.loss_sum;
          });
      totals->loss_count += count;
      if (count == 0) continue;
      gradient /= static_cast<double>(count);
      rnn::AddL1Regularisation(model->weights, options_.l1_lambda, &gradient);
      adam_.Step(gradient, &parameters_);
      rnn::UnpackParameters(parameters_, &model->weights);
    }
    for (const FlightProgress& p : progress) totals->steps += p.steps;
  }

  const std::vector<CartesianTrack>& train_;
  const std::vector<rnn::TrackScaling>& scalings_;
  const ImmSettings& settings_;
  const RnnTrainerOptions& options_;
  const int parameter_count_;
  const int flights_;
  const int batch_;
  const size_t chunk_;
  GradientOptions gradient_options_;
  Adam adam_;
  Eigen::VectorXd parameters_;
  std::vector<int> order_;
  std::mt19937_64 shuffle_rng_;
};

void LogEpoch(const EpochRecord& record, const RnnTrainerOptions& options,
              std::chrono::steady_clock::time_point start_time) {
  const int epoch = record.epoch;
  const double elapsed = SecondsSince(start_time);
  const double eta = elapsed / epoch * (options.epochs - epoch);
  LOG(INFO) << "train: epoch " << epoch << "/" << options.epochs << " train loss "
            << record.train_loss_m << " m, val MAE " << record.val_mae_3d_m
            << " m, val RMSE total " << record.val_rmse_total_m << " m, "
            << std::lround(record.steps / std::max(record.step_seconds, 1e-9))
            << " training steps/s, " << std::lround(record.seconds * 10.0) / 10.0
            << " s, ETA " << std::lround(eta) << " s";
}

Json OptionalNumber(double value) { return std::isfinite(value) ? Json(value) : Json(); }

// The losses per epoch (null where not finite).
Json PerEpochJson(const std::vector<EpochRecord>& epochs) {
  Json losses = Json::Array();
  for (const EpochRecord& record : epochs) {
    Json entry = Json::Object();
    entry.Set("epoch", Json(record.epoch));
    entry.Set("train_loss_m", OptionalNumber(record.train_loss_m));
    entry.Set("val_mae_3d_m", OptionalNumber(record.val_mae_3d_m));
    entry.Set("val_rmse_total_m", OptionalNumber(record.val_rmse_total_m));
    losses.Append(entry);
  }
  return losses;
}

// The rest of the model's training record: the options, the run's size and time, the
// losses per epoch and the selection.
void FinishTrainingRecord(const RnnTrainerOptions& options, size_t train_tracks,
                          size_t val_tracks, RnnTrainingResult* result) {
  Json& training = result->model.training;
  training.Set("seconds", Json(result->seconds));
  training.Set("epochs", Json(options.epochs));
  training.Set("lr", Json(options.learning_rate));
  training.Set("l1", Json(options.l1_lambda));
  training.Set("seed", Json(static_cast<unsigned long>(options.seed)));
  training.Set("sigma_factor", Json(options.sigma_factor));
  training.Set("chunk_windows", Json(options.chunk_windows));
  training.Set("batch_flights", Json(options.batch_flights));
  training.Set("training_steps", Json(static_cast<double>(result->steps)));
  training.Set("horizon_windows", Json(options.horizon_windows));
  training.Set("max_gradient_norm", Json(options.max_gradient_norm));
  training.Set("window_loss", Json(options.loss == WindowLoss::kMeanSquared ? "mse" : "mae"));
  training.Set("threads", Json(options.threads));
  training.Set("gap_s", Json(options.run.gap_s));
  training.Set("train_tracks", Json(static_cast<int>(train_tracks)));
  training.Set("val_tracks", Json(static_cast<int>(val_tracks)));
  training.Set("loss", Json(std::string(options.loss == WindowLoss::kMeanSquared
                                              ? "mean (p_hat - p_true)^2 per axis"
                                              : "mean |p_hat - p_true| per axis") +
                            " over each window, summed over horizon_windows windows + L1"));
  training.Set("selection", Json("lowest validation rmse_total_m, epoch 0 = untrained"));
  training.Set("per_epoch", PerEpochJson(result->epochs));
  training.Set("best_epoch", Json(result->best_epoch));
}

}  // namespace

RnnTrainingResult TrainRnn(const std::vector<CartesianTrack>& train,
                           const std::vector<CartesianTrack>& val,
                           const ImmParameters& empirical, const RnnTrainerOptions& options) {
  ValidateOptions(options);
  const auto start_time = std::chrono::steady_clock::now();
  if (TruthRowCount(train) == 0) {
    throw std::invalid_argument("rnn trainer: no training flight with truth");
  }
  rnn::NetworkShape shape = options.shape;
  shape.input_dim = rnn::FeatureDimension(options.features);
  rnn::ValidateShape(shape);

  RnnTrainingResult result;
  rnn::RnnModel& model = result.model;
  InitialiseModel(train, empirical, options, shape, &model);
  const ImmSettings& settings = empirical.settings;
  const std::vector<rnn::TrackScaling> scalings = TrackScalings(train, model, options);
  EpochTrainer trainer(train, scalings, settings, options, shape, model.weights);

  EpochRecord initial;
  initial.epoch = 0;
  RecordValidation(val, model, settings, options, &initial);
  initial.seconds = SecondsSince(start_time);
  result.epochs.push_back(initial);
  rnn::NetworkWeights best_weights = model.weights;
  double best_val = initial.val_rmse_total_m;
  result.best_epoch = 0;
  if (options.progress) {
    LOG(INFO) << "train: epoch 0 (untrained) val MAE " << initial.val_mae_3d_m
              << " m, val RMSE total " << initial.val_rmse_total_m << " m";
  }

  long total_steps = 0;
  double total_step_seconds = 0.0;
  for (int epoch = 1; epoch <= options.epochs; ++epoch) {
    const auto epoch_start = std::chrono::steady_clock::now();
    const EpochTotals totals = trainer.RunEpoch(&model);
    const double step_seconds = SecondsSince(epoch_start);
    total_steps += totals.steps;
    total_step_seconds += step_seconds;

    EpochRecord record;
    record.epoch = epoch;
    record.train_loss_m = totals.loss_count > 0 ? totals.loss_sum / totals.loss_count : kNaN;
    record.steps = totals.steps;
    record.step_seconds = step_seconds;
    RecordValidation(val, model, settings, options, &record);
    record.seconds = SecondsSince(epoch_start);
    result.epochs.push_back(record);
    // Selection: the lowest validation RMSE; without validation flights, the last epoch.
    if (!val.empty() && record.val_rmse_total_m < best_val) {
      best_val = record.val_rmse_total_m;
      best_weights = model.weights;
      result.best_epoch = epoch;
    } else if (val.empty()) {
      best_weights = model.weights;
      result.best_epoch = epoch;
    }
    if (options.progress) LogEpoch(record, options, start_time);
  }

  model.weights = best_weights;
  result.seconds = SecondsSince(start_time);
  result.steps = total_steps;
  result.steps_per_second = total_step_seconds > 0.0 ? total_steps / total_step_seconds : 0.0;
  FinishTrainingRecord(options, train.size(), val.size(), &result);
  return result;
}

}  // namespace adsbtrack

namespace adsbtrack {

std::vector<Vector6d> TrainingForwardEstimates(const CartesianTrack& track,
                                               const rnn::RnnModel& model,
                                               const ImmParameters& empirical,
                                               rnn::FeatureSet features,
                                               const RunOptions& options) {
  std::vector<Vector6d> estimates;
  FlightProgress p;
  p.estimates = &estimates;
  const rnn::TrackScaling scaling =
      rnn::ScalingForTrack(model, features, rnn::ModelSigmaBase(model, "model"), track);
  AdvanceFlight(track, model.weights, scaling, empirical.settings, features, model.window,
                options, track.samples.size(), &p, nullptr, GradientOptions());
  return estimates;
}

double MeanWindowLoss(const std::vector<CartesianTrack>& tracks, const rnn::RnnModel& model,
                      const ImmParameters& empirical, rnn::FeatureSet features,
                      const RunOptions& options) {
  double sum = 0.0;
  int count = 0;
  const rnn::SigmaBase sigma_base = rnn::ModelSigmaBase(model, "model");
  for (const CartesianTrack& track : tracks) {
    FlightProgress p;
    const rnn::TrackScaling scaling = rnn::ScalingForTrack(model, features, sigma_base, track);
    AdvanceFlight(track, model.weights, scaling, empirical.settings, features, model.window,
                  options, track.samples.size(), &p, nullptr, GradientOptions());
    sum += p.loss_sum;
    count += p.loss_count;
  }
  return count > 0 ? sum / count : kNaN;
}

}  // namespace adsbtrack
