#include "bench/harness/study.h"

#include <glog/logging.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <optional>

#include "bench/harness/methods.h"
#include "bench/harness/study_report.h"
#include "core/errors.h"
#include "core/io/atomic_file.h"
#include "core/io/dataset_manifest.h"
#include "core/io/params_json.h"
#include "core/metrics.h"
#include "core/rnn/model_file.h"
#include "core/rnn/rnn_noise_provider.h"
#include "data/adsb_observation.h"
#include "data/dataset.h"
#include "plots/figures_loader.h"
#include "tuning/multi_start.h"
#include "tuning/oracle.h"
#include "tuning/rnn_trainer.h"

namespace adsbtrack {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point since) {
  return std::chrono::duration<double>(Clock::now() - since).count();
}

// The options every task output depends on (the sizes and regimes only add tasks).
Json ConfigJson(const StudyOptions& o) {
  Json config = Json::Object();
  config.Set("seed", Json(static_cast<double>(o.seed)));
  config.Set("train_seed", Json(static_cast<double>(o.seed)));
  config.Set("val_seed", Json(static_cast<double>(o.seed + 1)));
  config.Set("test_seed", Json(static_cast<double>(o.test_seed)));
  config.Set("test_count", Json(o.test_count));
  config.Set("val_count", Json(o.val_count));
  config.Set("preset", Json(o.preset));
  config.Set("test_preset", Json(o.test_preset.empty() ? o.preset : o.test_preset));
  config.Set("epochs", Json(o.quick ? std::min(o.epochs, 3) : o.epochs));
  config.Set("features", Json(o.features));
  // Recorded only when set, so that studies made before the option existed still resume.
  if (o.batch_flights != 0) config.Set("batch_flights", Json(o.batch_flights));
  config.Set("quick", Json(o.quick));
  config.Set("bootstrap_resamples", Json(o.bootstrap_resamples));
  return config;
}

void Validate(const StudyOptions& o) {
  if (o.out_dir.empty()) throw UsageError("--out is required");
  if (o.test_count < 2) throw UsageError("--test_count must be at least 2 (an interval needs two)");
  if (o.test_count > 999 || o.val_count > 999) {
    throw UsageError("--test_count and --val_count must be at most 999");
  }
  if (o.val_count < 1) throw UsageError("--val_count must be at least 1");
  if (o.train_sizes.empty()) throw UsageError("--train_sizes must name at least one size");
  for (int n : o.train_sizes) {
    if (n < 1 || n > 999) throw UsageError("--train_sizes: each size must be in [1, 999]");
  }
  if (o.noise_scales.empty()) throw UsageError("--noise_scales must name at least one scale");
  for (double s : o.noise_scales) {
    if (!(s > 0.0 && s <= 1000.0)) throw UsageError("--noise_scales: each must be in (0, 1000]");
  }
  if (o.test_seed == o.seed || o.test_seed == o.seed + 1) {
    throw UsageError("--test_seed must differ from --seed and --seed + 1 (the training and "
                     "validation sets' seeds): the test flights would be training flights");
  }
  for (const std::string& preset : {o.preset, o.test_preset}) {
    if (!preset.empty() && !AdsbNoiseModel::FromPreset(preset)) {
      throw UsageError("--preset and --test_preset must be paper or harsh, not '" + preset + "'");
    }
  }
  if (o.epochs < 1) throw UsageError("--epochs must be at least 1");
  if (o.threads < 1) throw UsageError("--threads must be at least 1");
  if (o.bootstrap_resamples < 100) throw UsageError("--bootstrap_resamples must be at least 100");
  try {
    rnn::ParseFeatureSet(o.features);
  } catch (const std::invalid_argument& error) {
    throw UsageError(std::string("--features: ") + error.what());
  }
  if (o.batch_flights < 0) throw UsageError("--batch_flights must be at least 0 (0: all)");
}

// Writes out_dir/study-config.json, or checks an existing one against the options.
void CheckConfig(const StudyOptions& o) {
  const fs::path path = fs::path(o.out_dir) / "study-config.json";
  const std::string wanted = ConfigJson(o).Dump();
  if (fs::exists(path)) {
    const std::string found = Json::ParseFile(path.string()).Dump();
    if (found != wanted) {
      throw UsageError(path.string() + ": this folder holds a study made with other options (" +
                       found + "); use another --out, or the same options to resume it");
    }
    return;
  }
  WriteFileAtomically(path.string(), wanted);
}

TuneOptions BaseTune(const StudyOptions& o) {
  TuneOptions tune;
  tune.progress = false;
  tune.threads = 1;
  if (o.quick) {
    tune.starts = 1;
    tune.max_iterations = 15;
    tune.polish_max_iterations = 20;
    tune.perturbation_rounds = 0;
  }
  return tune;
}

// The joint fit's budget: tune's defaults up to 10 flights (as bench); beyond, the pooled
// objective over many flights is smoother and each pass costs N flights, so 2 starts (plus
// the previous size's fit as a start), a 100-iteration polish and one perturbation round.
TuneOptions JointTune(const StudyOptions& o, int flights) {
  TuneOptions tune = BaseTune(o);
  tune.threads = o.threads;
  if (!o.quick && flights > 10) {
    tune.starts = 2;
    tune.polish_max_iterations = 100;
    tune.perturbation_rounds = 1;
  }
  return tune;
}

struct LoadedSet {
  std::vector<std::string> names;
  std::vector<CartesianTrack> tracks;
};

// Simulates the set unless its dataset.json exists, then loads it.
LoadedSet SimulatedSet(const fs::path& dir, std::uint64_t seed, int count,
                       const std::string& preset, double scale) {
  if (!fs::exists(dir / "dataset.json")) {
    LOG(INFO) << "study: simulating " << count << " flights into " << dir.string();
    SimulationOptions simulation;
    simulation.out_dir = dir.string();
    simulation.seed = seed;
    simulation.count = count;
    simulation.preset = preset;
    simulation.noise_scale = scale;
    SimulateDataset(simulation);
  }
  const DatasetManifest manifest = ReadDatasetManifest((dir / "dataset.json").string());
  if (static_cast<int>(manifest.flights.size()) != count) {
    throw std::runtime_error((dir / "dataset.json").string() + ": holds " +
                             std::to_string(manifest.flights.size()) + " flights, not " +
                             std::to_string(count));
  }
  LoadedSet set;
  for (const DatasetFlight& flight : manifest.flights) {
    set.names.push_back(flight.name);
    set.tracks.push_back(LoadDatasetTrack(manifest, flight));
  }
  return set;
}

Json MethodRecord(const CartesianTrack& track, const FilterRun& run, double seconds) {
  Json record = ErrorMetricsToJson(ComputeErrorMetrics(track, run));
  record.Set("divergence_resets", Json(run.events.divergence_resets));
  record.Set("gated_messages", Json(run.events.gated_messages));
  record.Set("run_time_s", Json(seconds));
  return record;
}

// raw, kf6d, oracle and oracle-tv on one test flight.
void TestFlightTask(const fs::path& path, const std::string& name, const CartesianTrack& track,
                    const TuneOptions& tune) {
  const Clock::time_point start = Clock::now();
  const TuneResult oracle = TuneOracle({track}, ImmParameters(), tune);
  const double oracle_s = Seconds(start);
  Json methods = Json::Object();
  MethodInputs inputs;
  inputs.oracle = &oracle.parameters;
  std::optional<TuneResult> tv;
  double tv_s = 0.0;
  if (HasTrueNoiseColumns(track)) {
    const Clock::time_point tv_start = Clock::now();
    tv = FitOracleTv(track, oracle.parameters, tune);
    tv_s = Seconds(tv_start);
    inputs.oracle_tv = &tv->parameters;
  }
  for (const std::string method : {"raw", "kf6d", "oracle", "oracle-tv"}) {
    if (method == "oracle-tv" && !tv) continue;
    const Clock::time_point method_start = Clock::now();
    const FilterRun run = RunMethod(method, track, inputs, tune.run, nullptr);
    const double extra = method == "oracle" ? oracle_s : method == "oracle-tv" ? tv_s : 0.0;
    methods.Set(method, MethodRecord(track, run, Seconds(method_start) + extra));
  }
  Json out = Json::Object();
  out.Set("flight", Json(name));
  out.Set("methods", methods);
  out.Set("oracle", ImmParametersToJson(oracle.parameters));
  out.Set("oracle_fit", TuneResultToJson(oracle));
  if (tv) out.Set("oracle_tv", ImmParametersToJson(tv->parameters));
  WriteFileAtomically(path.string(), out.Dump());
}

// A joint fit over `train`, started also from `previous` (the next smaller size's fit).
ImmParameters FitTask(const fs::path& path, const std::vector<CartesianTrack>& train,
                      const ImmParameters& initial, const std::optional<ImmParameters>& previous,
                      const TuneOptions& tune, const std::string& what) {
  if (fs::exists(path)) {
    return ParseImmParameters(*Json::ParseFile(path.string()).Find("parameters"), path.string());
  }
  LOG(INFO) << "study: " << what << " joint fit on " << train.size() << " flights";
  TuneOptions options = tune;
  if (previous) options.init = previous->noise;
  const Clock::time_point start = Clock::now();
  const TuneResult fit = TuneOracle(train, initial, options);
  Json out = Json::Object();
  out.Set("flights", Json(static_cast<int>(train.size())));
  out.Set("parameters", ImmParametersToJson(fit.parameters));
  out.Set("fit", TuneResultToJson(fit));
  out.Set("seconds", Json(Seconds(start)));
  WriteFileAtomically(path.string(), out.Dump());
  LOG(INFO) << "study: " << what << " RMSE on its training flights " << fit.rmse_after_m
            << " m in " << Seconds(start) << " s";
  return fit.parameters;
}

rnn::RnnModel TrainTask(const fs::path& dir, const std::vector<CartesianTrack>& train,
                        const std::vector<CartesianTrack>& val, const ImmParameters& empirical,
                        const StudyOptions& o) {
  const fs::path model_path = dir / "rnn.model";
  if (fs::exists(dir / "rnn.json")) return rnn::LoadModel(model_path.string());
  LOG(INFO) << "study: training the RNN on " << train.size() << " flights";
  RnnTrainerOptions trainer;
  trainer.epochs = o.quick ? std::min(o.epochs, 3) : o.epochs;
  trainer.seed = o.seed;
  trainer.threads = o.threads;
  trainer.features = rnn::ParseFeatureSet(o.features);
  trainer.batch_flights = o.batch_flights;
  const RnnTrainingResult trained = TrainRnn(train, val, empirical, trainer);
  rnn::SaveModel(model_path.string(), trained.model);
  Json epochs = Json::Array();
  for (const EpochRecord& e : trained.epochs) {
    Json epoch = Json::Object();
    epoch.Set("epoch", Json(e.epoch));
    epoch.Set("train_loss_m", Json(e.train_loss_m));
    epoch.Set("val_rmse_total_m", Json(e.val_rmse_total_m));
    epoch.Set("seconds", Json(e.seconds));
    epochs.Append(epoch);
  }
  Json out = Json::Object();
  out.Set("flights", Json(static_cast<int>(train.size())));
  out.Set("best_epoch", Json(trained.best_epoch));
  out.Set("epochs", epochs);
  out.Set("seconds", Json(trained.seconds));
  WriteFileAtomically((dir / "rnn.json").string(), out.Dump());
  LOG(INFO) << "study: RNN trained in " << trained.seconds << " s, best epoch "
            << trained.best_epoch;
  return trained.model;
}

// empirical, cv, adaptive and rnn on one test flight.
void SizedFlightTask(const fs::path& path, const std::string& name, const CartesianTrack& track,
                     const MethodInputs& inputs, const RunOptions& run_options) {
  Json methods = Json::Object();
  for (const std::string method : {"empirical", "cv", "adaptive", "rnn"}) {
    const Clock::time_point start = Clock::now();
    const FilterRun run = RunMethod(method, track, inputs, run_options, nullptr);
    methods.Set(method, MethodRecord(track, run, Seconds(start)));
  }
  Json out = Json::Object();
  out.Set("flight", Json(name));
  out.Set("methods", methods);
  WriteFileAtomically(path.string(), out.Dump());
}

// Runs task(i) for every i whose output is missing, on `threads` cores.
void RunMissing(const std::vector<fs::path>& outputs, int threads,
                const std::function<void(size_t)>& task) {
  std::vector<size_t> missing;
  for (size_t i = 0; i < outputs.size(); ++i) {
    if (!fs::exists(outputs[i])) missing.push_back(i);
  }
  RunParallel(static_cast<int>(missing.size()), threads,
              [&](int k) { task(missing[static_cast<size_t>(k)]); });
}

void RunRegime(const StudyOptions& o, double scale) {
  const fs::path dir = RegimeDirectory(o, scale);
  const std::string test_preset = o.test_preset.empty() ? o.preset : o.test_preset;
  const int max_size = SortedTrainSizes(o).back();
  const LoadedSet test = SimulatedSet(dir / "data" / "test", o.test_seed, o.test_count,
                                      test_preset, scale);
  const LoadedSet val = SimulatedSet(dir / "data" / "val", o.seed + 1, o.val_count, o.preset,
                                     scale);
  // The training set of the largest size; a study resumed with a larger size simulates it
  // again (the first flights are the same: flight i depends on the seed and i only).
  fs::path train_dir = dir / "data" / ("train-" + std::to_string(max_size));
  const LoadedSet train = SimulatedSet(train_dir, o.seed, max_size, o.preset, scale);

  const TuneOptions tune = BaseTune(o);
  fs::create_directories(dir / "test");
  std::vector<fs::path> test_outputs;
  for (const std::string& name : test.names) test_outputs.push_back(dir / "test" / (name + ".json"));
  LOG(INFO) << "study: regime x" << RegimeKey(scale) << ": per-flight oracles";
  RunMissing(test_outputs, o.threads, [&](size_t i) {
    TestFlightTask(test_outputs[i], test.names[i], test.tracks[i], tune);
  });

  std::optional<ImmParameters> previous_empirical, previous_cv;
  for (int n : SortedTrainSizes(o)) {
    const fs::path size_dir = dir / ("n" + std::to_string(n));
    fs::create_directories(size_dir / "test");
    const std::vector<CartesianTrack> subset(train.tracks.begin(), train.tracks.begin() + n);
    const ImmParameters empirical = FitTask(size_dir / "fit.json", subset, ImmParameters(),
                                            previous_empirical, JointTune(o, n), "empirical");
    ImmParameters cv_start = CvOnlyParameters();
    const ImmParameters cv = FitTask(size_dir / "cv_fit.json", subset, cv_start, previous_cv,
                                     JointTune(o, n), "cv");
    previous_empirical = empirical;
    previous_cv = cv;
    const rnn::RnnModel model = TrainTask(size_dir, subset, val.tracks, empirical, o);
    MethodInputs inputs;
    inputs.empirical = &empirical;
    inputs.cv = &cv;
    inputs.model = &model;
    std::vector<fs::path> outputs;
    for (const std::string& name : test.names) {
      outputs.push_back(size_dir / "test" / (name + ".json"));
    }
    RunMissing(outputs, o.threads, [&](size_t i) {
      SizedFlightTask(outputs[i], test.names[i], test.tracks[i], inputs, tune.run);
    });
  }
}

}  // namespace

const std::vector<std::string>& StudyMethodNames() {
  static const std::vector<std::string> kMethods = {
      "raw", "kf6d", "cv", "empirical", "adaptive", "rnn", "oracle", "oracle-tv"};
  return kMethods;
}

std::string RegimeKey(double noise_scale) { return JsonNumber(noise_scale); }

std::string RegimeDirectory(const StudyOptions& options, double noise_scale) {
  return (fs::path(options.out_dir) / ("regime-" + RegimeKey(noise_scale))).string();
}

std::vector<int> SortedTrainSizes(const StudyOptions& options) {
  std::vector<int> sizes = options.train_sizes;
  std::sort(sizes.begin(), sizes.end());
  sizes.erase(std::unique(sizes.begin(), sizes.end()), sizes.end());
  return sizes;
}

Json RunStudy(const StudyOptions& options) {
  Validate(options);
  const Clock::time_point start = Clock::now();
  fs::create_directories(options.out_dir);
  CheckConfig(options);
  for (double scale : options.noise_scales) RunRegime(options, scale);
  const Json study = MergeStudy(options);
  {
    AtomicFile json((fs::path(options.out_dir) / "study.json").string());
    json.stream() << study.Dump();
    AtomicFile md((fs::path(options.out_dir) / "study.md").string());
    md.stream() << StudyMarkdown(study);
    CommitAll({&json, &md});
  }
  if (options.figures) {
    WriteAllFiguresWithPlugin(study, options.out_dir, options.out_dir, "study.json");
  }
  LOG(INFO) << "study: done in " << Seconds(start) << " s (this run); every task's time: "
            << study.Find("task_seconds")->number() << " s";
  return study;
}

}  // namespace adsbtrack
