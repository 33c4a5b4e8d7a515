// adsbtrack train: the RNN-enhanced IMM-KF trained end to end on a dataset's train split,
// selected on its val split (tuning/rnn_trainer.h), written as a model file
// (core/rnn/model_file.h) with the training configuration and data under "training".
// The empirical parameters (the first window's sigmas and the sigma mapping's base) come
// from --params, or else from the joint fit over the train split (tuning/oracle.h).
#include <gflags/gflags.h>
#include <glog/logging.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli/cli_flags.h"
#include "core/util/git_revision.h"
#include "core/util/errors.h"
#include "core/io/atomic_file.h"
#include "core/io/file_guard.h"
#include "core/io/dataset_manifest.h"
#include "core/io/json.h"
#include "core/io/params_json.h"
#include "core/rnn/model_file.h"
#include "core/rnn/rnn_noise_provider.h"
#include "core/rnn/track_scaling.h"
#include "core/noise/track_noise_estimate.h"
#include "tuning/oracle.h"
#include "tuning/rnn_trainer.h"


DEFINE_double(lr, 3e-4, "train: Adam learning rate");
DEFINE_double(l1, 1e-6, "train: L1 regularisation weight on the weight matrices");
DEFINE_string(features, "paper",
              "train: network inputs, groups joined by '+': paper (delta_k = o_k - H x_k), "
              "innov (pre-update innovation), nis (log1p of each model's NIS), mu (mu_cj), "
              "dt, speed (|v_hat|); e.g. paper+innov+nis+mu+dt+speed (docs/rnn.md)");
DEFINE_int32(hidden, 128, "train: LSTM hidden size");
DEFINE_int32(window, 3, "train: sliding window tau (measurements per sigma update)");
DEFINE_double(sigma_factor, 10.0, "train: each sigma ranges over base/factor .. base*factor");
DEFINE_string(sigma_base, "model",
              "train: where each flight's sigmas are centred: model (the empirical parameters, "
              "the paper) | track (each track's own noise estimate, as filter's default, with "
              "scale-free inputs; no joint fit, --params gives only the IMM settings; "
              "core/rnn/track_scaling.h)");
DEFINE_int32(chunk_windows, 8,
             "train: windows per Adam step (the mini-batch's flights in lockstep)");
DEFINE_int32(batch_flights, 0,
             "train: flights per mini-batch, in a new order every epoch from --seed; one Adam "
             "step per batch_flights flights x chunk_windows windows (0: all training flights, "
             "in order)");
DEFINE_int32(horizon_windows, 2,
             "train: windows of loss differentiated w.r.t. each window's sigmas, the filter "
             "state carried as Jets across them (1 = the paper's one-window truncation)");
DEFINE_double(max_gradient_norm, 1.0,
              "train: clip each Adam step's gradient to this Euclidean norm (<= 0: no clipping)");
DEFINE_string(window_loss, "mae",
              "train: window loss minimised: mae (paper) | mse (mean squared position error)");
// --dataset and --epochs are shared (cli/cli_flags.h).
DECLARE_uint64(seed);    // cli_simulate.cc: initial weights derive from it
DECLARE_int32(threads);  // cli_tune.cc: flights run on this many threads

namespace adsbtrack {
namespace {

void ValidateFlags() {
  if (FLAGS_dataset.empty()) throw UsageError("--dataset is required (DIR/dataset.json)");
  if (FLAGS_output.empty()) throw UsageError("--output is required (the model file)");
  RequireFlagInRange("epochs", FLAGS_epochs, 1, 100000);
  if (!(FLAGS_lr > 0.0)) throw UsageError("--lr must be > 0");
  RequireFlagInRange("lr", FLAGS_lr, 0.0, 1.0);
  RequireFlagInRange("l1", FLAGS_l1, 0.0, 1.0);
  try {
    rnn::ParseFeatureSet(FLAGS_features);
  } catch (const std::invalid_argument& error) {
    throw UsageError(std::string("--features: ") + error.what());
  }
  RequireFlagInRange("batch_flights", FLAGS_batch_flights, 0, 1000000);
  RequireFlagInRange("hidden", FLAGS_hidden, 1, 4096);
  RequireFlagInRange("window", FLAGS_window, 1, 1000);
  RequireFlagInRange("sigma_factor", FLAGS_sigma_factor, 1.0, 1e6);
  try {
    rnn::ParseSigmaBase(FLAGS_sigma_base);
  } catch (const std::invalid_argument& error) {
    throw UsageError(std::string("--sigma_base: ") + error.what());
  }
  RequireFlagInRange("chunk_windows", FLAGS_chunk_windows, 1, 100000);
  RequireFlagInRange("horizon_windows", FLAGS_horizon_windows, 1, 10000);
  RequireFlagInRange("max_gradient_norm", FLAGS_max_gradient_norm, -1e300, 1e300);
  if (FLAGS_window_loss != "mae" && FLAGS_window_loss != "mse") {
    throw UsageError("--window_loss must be mae or mse (got '" + FLAGS_window_loss + "')");
  }
  RequireFlagInRange("threads", FLAGS_threads, 1, 1024);
  ValidateIterationFlags();
  ValidateGridAndGapFlags();
}

Json Names(const std::vector<DatasetFlight>& flights) {
  Json names = Json::Array();
  for (const DatasetFlight& flight : flights) names.Append(Json(flight.file));
  return names;
}

}  // namespace

int RunTrainCommand() {
  ValidateFlags();
  const DatasetManifest manifest = ReadDatasetManifest(FLAGS_dataset);
  {
    std::vector<std::string> inputs = {FLAGS_params};
    for (const DatasetFlight& flight : manifest.flights) inputs.push_back(flight.path);
    CheckCommandFiles(inputs, {OutputFileOf(FLAGS_output)});
  }
  const std::vector<DatasetFlight> train_flights = manifest.Split("train");
  const std::vector<DatasetFlight> val_flights = manifest.Split("val");
  if (train_flights.empty()) {
    throw InputError(FLAGS_dataset, 0, "flights", "no flight with split \"train\"");
  }
  LoadOptions load_options;
  load_options.csv.strict = FLAGS_strict;
  load_options.gap_s = FLAGS_gap_s;
  std::vector<CartesianTrack> train, val;
  for (const DatasetFlight& flight : train_flights) {
    train.push_back(LoadDatasetTrack(manifest, flight, load_options));
  }
  for (const DatasetFlight& flight : val_flights) {
    val.push_back(LoadDatasetTrack(manifest, flight, load_options));
  }
  for (size_t i = 0; i < train.size(); ++i) {
    bool truth = false;
    for (const CartesianSample& sample : train[i].samples) truth = truth || sample.has_truth;
    if (!truth) {
      throw InputError(train_flights[i].path, 0, "",
                       "a training flight needs truth columns (true_lon_deg/true_lat_deg/"
                       "true_alt_m or tx/ty/tz)");
    }
  }

  RunOptions run;
  run.gap_s = FLAGS_gap_s;
  const rnn::SigmaBase sigma_base = rnn::ParseSigmaBase(FLAGS_sigma_base);
  ImmParameters empirical;
  Json empirical_source;
  if (!FLAGS_params.empty()) {
    empirical = ReadImmParameters(FLAGS_params);
    empirical_source = Json(FLAGS_params);
  } else if (sigma_base == rnn::SigmaBase::kTrack) {
    // Every flight is centred on its own noise estimate: no joint fit is needed, and the
    // defaults' sigmas are only the nominal base written to the model.
    empirical_source = Json("defaults (--sigma_base=track: each track's own noise estimate)");
  } else {
    LOG(INFO) << "train: no --params; joint fit of the empirical parameters over the "
              << train.size() << " training flight(s)";
    TuneOptions tune_options;
    tune_options.threads = FLAGS_threads;
    ApplySearchFlags(&tune_options);
    tune_options.run = run;
    const TuneResult fit = TuneOracle(train, ImmParameters(), tune_options);
    empirical = fit.parameters;
    empirical_source = Json("joint fit over the train split (tuning/oracle.h)");
    LOG(INFO) << "train: empirical parameters: train RMSE total " << fit.rmse_after_m << " m";
  }

  RnnTrainerOptions options;
  options.shape.hidden = FLAGS_hidden;
  options.features = rnn::ParseFeatureSet(FLAGS_features);
  options.window = FLAGS_window;
  options.epochs = FLAGS_epochs;
  options.learning_rate = FLAGS_lr;
  options.l1_lambda = FLAGS_l1;
  options.sigma_factor = FLAGS_sigma_factor;
  options.sigma_base = sigma_base;
  options.chunk_windows = FLAGS_chunk_windows;
  options.batch_flights = FLAGS_batch_flights;
  options.horizon_windows = FLAGS_horizon_windows;
  options.max_gradient_norm = FLAGS_max_gradient_norm;
  options.loss = FLAGS_window_loss == "mse" ? WindowLoss::kMeanSquared : WindowLoss::kMeanAbsolute;
  options.threads = FLAGS_threads;
  options.seed = FLAGS_seed;
  options.run = run;
  LOG(INFO) << "train: " << train.size() << " train / " << val.size() << " val flight(s), "
            << options.epochs << " epochs, lr " << options.learning_rate << ", l1 "
            << options.l1_lambda << ", seed " << options.seed << ", hidden "
            << options.shape.hidden << ", features " << rnn::FeatureSetName(options.features)
            << ", sigma base " << rnn::SigmaBaseName(options.sigma_base)
            << ", batch " << (options.batch_flights > 0 ? std::to_string(options.batch_flights)
                                                        : std::string("all"))
            << " flight(s), horizon "
            << options.horizon_windows << " window(s), clip " << options.max_gradient_norm
            << ", loss " << FLAGS_window_loss << ", "
            << options.threads << " thread(s)";
  RnnTrainingResult result = TrainRnn(train, val, empirical, options);

  rnn::RnnModel& model = result.model;
  model.training.Set("command", Json("train"));
  model.training.Set("dataset", Json(FLAGS_dataset));
  model.training.Set("dataset_name", Json(manifest.name));
  model.training.Set("train_flights", Names(train_flights));
  model.training.Set("val_flights", Names(val_flights));
  model.training.Set("empirical_params", empirical_source);
  const std::filesystem::path dataset_dir =
      std::filesystem::absolute(FLAGS_dataset).parent_path();
  model.git_revision = GitRevision(dataset_dir.string());
  rnn::SaveModel(FLAGS_output, model);
  const EpochRecord& best = result.epochs[static_cast<size_t>(result.best_epoch)];
  LOG(INFO) << "train: best epoch " << result.best_epoch << " (val RMSE total "
            << best.val_rmse_total_m << " m, untrained " << result.epochs.front().val_rmse_total_m
            << " m), " << result.seconds << " s, " << result.steps << " training steps at "
            << std::lround(result.steps_per_second) << " /s; wrote " << FLAGS_output;
  return 0;
}

}  // namespace adsbtrack
