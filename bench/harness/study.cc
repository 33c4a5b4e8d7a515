#include "bench/harness/study.h"

#include <glog/logging.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>

#include "bench/harness/methods.h"
#include "bench/harness/study_report.h"
#include "core/util/errors.h"
#include "core/io/atomic_file.h"
#include "core/io/dataset_manifest.h"
#include "core/io/params_json.h"
#include "core/io/metrics_json.h"
#include "core/track/metrics.h"
#include "core/rnn/model_file.h"
#include "core/rnn/rnn_noise_provider.h"
#include "data/traffic_preset.h"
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
  config.Set("epochs", Json(QuickEpochs(o.quick, o.epochs)));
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
    if (!preset.empty() && !TrafficPresetFromName(preset)) {
      throw UsageError("--preset and --test_preset must be " + TrafficPresetList() + ", not '" +
                       preset + "'");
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
  if (o.quick) CutToQuickBudget(&tune);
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
  for (const std::string& method : StudyFlightMethods()) {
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
  trainer.epochs = QuickEpochs(o.quick, o.epochs);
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
  for (const std::string& method : StudySizedMethods()) {
    const Clock::time_point start = Clock::now();
    const FilterRun run = RunMethod(method, track, inputs, run_options, nullptr);
    methods.Set(method, MethodRecord(track, run, Seconds(start)));
  }
  Json out = Json::Object();
  out.Set("flight", Json(name));
  out.Set("methods", methods);
  WriteFileAtomically(path.string(), out.Dump());
}

// Where a regime's task outputs are (relative to out_dir) and what each flight is called.
struct RegimeLayout {
  double scale = 1.0;
  std::string dir;  // "regime-<key>", relative to out_dir
  std::string test_set, val_set, train_set;  // dataset.json of each simulated set
  std::vector<std::string> test_names;       // "flight01", ... (data/dataset.h's file names)
};

RegimeLayout Layout(const StudyOptions& o, double scale) {
  RegimeLayout layout;
  layout.scale = scale;
  layout.dir = "regime-" + RegimeKey(scale);
  layout.test_set = layout.dir + "/data/test/dataset.json";
  layout.val_set = layout.dir + "/data/val/dataset.json";
  // The training set of the largest size; a study resumed with a larger size simulates it
  // again (the first flights are the same: flight i depends on the seed and i only).
  layout.train_set =
      layout.dir + "/data/train-" + std::to_string(SortedTrainSizes(o).back()) + "/dataset.json";
  layout.test_names = StudyTestFlightNames(o);
  return layout;
}

std::string SizeDirectory(const RegimeLayout& layout, int n) {
  return layout.dir + "/n" + std::to_string(n);
}

// What the tasks read, loaded once per process: a local study runs many tasks, a task run
// on its own (--task) loads only what it needs. Thread-safe; loading holds the lock.
class TaskInputs {
 public:
  explicit TaskInputs(const StudyOptions& o) : o_(o) {}

  const LoadedSet& Set(const std::string& id) {
    std::lock_guard<std::mutex> lock(mutex_);
    auto& slot = sets_[id];
    if (!slot) slot = std::make_unique<LoadedSet>(LoadSet(id));
    return *slot;
  }
  const ImmParameters& Parameters(const std::string& id) {
    std::lock_guard<std::mutex> lock(mutex_);
    auto& slot = parameters_[id];
    if (!slot) {
      const std::string path = Path(id);
      slot = std::make_unique<ImmParameters>(
          ParseImmParameters(*Json::ParseFile(path).Find("parameters"), path));
    }
    return *slot;
  }
  // The model of `rnn_json_id` (n<N>/rnn.json, written after n<N>/rnn.model).
  const rnn::RnnModel& Model(const std::string& rnn_json_id) {
    std::lock_guard<std::mutex> lock(mutex_);
    auto& slot = models_[rnn_json_id];
    if (!slot) {
      const fs::path model = fs::path(Path(rnn_json_id)).parent_path() / "rnn.model";
      slot = std::make_unique<rnn::RnnModel>(rnn::LoadModel(model.string()));
    }
    return *slot;
  }
  std::string Path(const std::string& id) const { return (fs::path(o_.out_dir) / id).string(); }

 private:
  LoadedSet LoadSet(const std::string& id) const {
    const std::string path = Path(id);
    const DatasetManifest manifest = ReadDatasetManifest(path);
    LoadedSet set;
    for (const DatasetFlight& flight : manifest.flights) {
      set.names.push_back(flight.name);
      set.tracks.push_back(LoadDatasetTrack(manifest, flight));
    }
    return set;
  }

  const StudyOptions& o_;
  std::mutex mutex_;
  std::map<std::string, std::unique_ptr<LoadedSet>> sets_;
  std::map<std::string, std::unique_ptr<ImmParameters>> parameters_;
  std::map<std::string, std::unique_ptr<rnn::RnnModel>> models_;
};

// A task with how to run it.
struct PlannedTask {
  StudyTask task;
  std::function<void(TaskInputs&)> run;
};

// The tasks of one regime in the order a local study runs them (every task after those it
// reads): the three simulated sets, the per-flight oracles, then per training size the two
// joint fits, the training and the per-flight scoring.
void PlanRegime(const StudyOptions& o, double scale, std::vector<PlannedTask>* plan) {
  const RegimeLayout layout = Layout(o, scale);
  const std::string test_preset = o.test_preset.empty() ? o.preset : o.test_preset;
  const int max_size = SortedTrainSizes(o).back();
  auto add = [&](std::string id, std::string kind, std::vector<std::string> after, int cores,
                 std::function<void(TaskInputs&)> run) {
    plan->push_back({StudyTask{std::move(id), std::move(kind), std::move(after), cores},
                     std::move(run)});
  };
  auto simulate = [&](const std::string& id, std::uint64_t seed, int count,
                      const std::string& preset) {
    add(id, "simulate", {}, 1, [=](TaskInputs& in) {
      SimulatedSet(fs::path(in.Path(id)).parent_path(), seed, count, preset, scale);
    });
  };
  simulate(layout.test_set, o.test_seed, o.test_count, test_preset);
  simulate(layout.val_set, o.seed + 1, o.val_count, o.preset);
  simulate(layout.train_set, o.seed, max_size, o.preset);

  const TuneOptions tune = BaseTune(o);
  for (size_t i = 0; i < layout.test_names.size(); ++i) {
    const std::string id = layout.dir + "/test/" + layout.test_names[i] + ".json";
    add(id, "oracle", {layout.test_set}, 1, [=](TaskInputs& in) {
      const LoadedSet& test = in.Set(layout.test_set);
      TestFlightTask(in.Path(id), test.names[i], test.tracks[i], tune);
    });
  }

  std::string previous_fit, previous_cv;
  for (int n : SortedTrainSizes(o)) {
    const std::string size_dir = SizeDirectory(layout, n);
    const std::string fit_id = size_dir + "/fit.json";
    const std::string cv_id = size_dir + "/cv_fit.json";
    const std::string rnn_id = size_dir + "/rnn.json";
    const TuneOptions joint = JointTune(o, n);
    auto fit = [&](const std::string& id, const std::string& previous, bool cv) {
      std::vector<std::string> after = {layout.train_set};
      if (!previous.empty()) after.push_back(previous);
      add(id, cv ? "cv_fit" : "fit", after, o.threads, [=](TaskInputs& in) {
        const LoadedSet& train = in.Set(layout.train_set);
        const std::vector<CartesianTrack> subset(train.tracks.begin(), train.tracks.begin() + n);
        std::optional<ImmParameters> start;
        if (!previous.empty()) start = in.Parameters(previous);
        FitTask(in.Path(id), subset, cv ? CvOnlyParameters() : ImmParameters(), start, joint,
                cv ? "cv" : "empirical");
      });
    };
    fit(fit_id, previous_fit, false);
    fit(cv_id, previous_cv, true);
    previous_fit = fit_id;
    previous_cv = cv_id;
    add(rnn_id, "train", {layout.train_set, layout.val_set, fit_id}, o.threads,
        [=, &o](TaskInputs& in) {
          const LoadedSet& train = in.Set(layout.train_set);
          const std::vector<CartesianTrack> subset(train.tracks.begin(),
                                                   train.tracks.begin() + n);
          TrainTask(fs::path(in.Path(rnn_id)).parent_path(), subset, in.Set(layout.val_set).tracks,
                    in.Parameters(fit_id), o);
        });
    for (size_t i = 0; i < layout.test_names.size(); ++i) {
      const std::string id = size_dir + "/test/" + layout.test_names[i] + ".json";
      add(id, "score", {layout.test_set, fit_id, cv_id, rnn_id}, 1, [=](TaskInputs& in) {
        MethodInputs inputs;
        inputs.empirical = &in.Parameters(fit_id);
        inputs.cv = &in.Parameters(cv_id);
        inputs.model = &in.Model(rnn_id);
        const LoadedSet& test = in.Set(layout.test_set);
        SizedFlightTask(in.Path(id), test.names[i], test.tracks[i], inputs, tune.run);
      });
    }
  }
}

std::vector<PlannedTask> Plan(const StudyOptions& o) {
  std::vector<PlannedTask> plan;
  for (double scale : o.noise_scales) PlanRegime(o, scale, &plan);
  return plan;
}

bool Done(const StudyOptions& o, const StudyTask& task) {
  return fs::exists(fs::path(o.out_dir) / task.id);
}

// Runs one planned task once every task it reads is done (UsageError naming the first that
// is not); a done task is skipped.
void RunPlanned(const StudyOptions& o, const PlannedTask& planned, TaskInputs& inputs) {
  if (Done(o, planned.task)) return;
  for (const std::string& before : planned.task.after) {
    if (!fs::exists(fs::path(o.out_dir) / before)) {
      throw UsageError("study: task " + planned.task.id + " reads " + before +
                       ", which is not done yet (run that task first)");
    }
  }
  fs::create_directories((fs::path(o.out_dir) / planned.task.id).parent_path());
  planned.run(inputs);
  if (!Done(o, planned.task)) {
    throw std::logic_error("study: task " + planned.task.id + " did not write its output");
  }
}

// Whether consecutive tasks of this kind run side by side, a flight a core.
bool RunsSideBySide(const StudyTask& task) { return task.kind == "oracle" || task.kind == "score"; }

// Every missing task in plan order; runs of per-flight tasks of one kind on `threads`
// cores side by side (they read only earlier tasks' outputs).
void RunAll(const StudyOptions& o, const std::vector<PlannedTask>& plan) {
  TaskInputs inputs(o);
  size_t i = 0;
  while (i < plan.size()) {
    if (!RunsSideBySide(plan[i].task)) {
      RunPlanned(o, plan[i], inputs);
      ++i;
      continue;
    }
    size_t end = i;
    std::vector<size_t> missing;
    while (end < plan.size() && plan[end].task.kind == plan[i].task.kind &&
           fs::path(plan[end].task.id).parent_path() == fs::path(plan[i].task.id).parent_path()) {
      if (!Done(o, plan[end].task)) missing.push_back(end);
      ++end;
    }
    if (!missing.empty()) {
      LOG(INFO) << "study: " << missing.size() << " " << plan[i].task.kind << " tasks in "
                << fs::path(plan[i].task.id).parent_path().string();
    }
    RunParallel(static_cast<int>(missing.size()), o.threads, [&](int k) {
      RunPlanned(o, plan[missing[static_cast<size_t>(k)]], inputs);
    });
    i = end;
  }
}

}  // namespace

const std::vector<std::string>& StudyMethodNames() {
  static const std::vector<std::string> kMethods = {
      "raw", "kf6d", "cv", "empirical", "adaptive", "rnn", "oracle", "oracle-tv"};
  return kMethods;
}

const std::vector<std::string>& StudyFlightMethods() {
  static const std::vector<std::string> kMethods = {"raw", "kf6d", "oracle", "oracle-tv"};
  return kMethods;
}

const std::vector<std::string>& StudySizedMethods() {
  static const std::vector<std::string> kMethods = {"empirical", "cv", "adaptive", "rnn"};
  return kMethods;
}

std::vector<std::string> StudyTestFlightNames(const StudyOptions& options) {
  std::vector<std::string> names;
  for (int i = 0; i < options.test_count; ++i) {
    names.push_back(fs::path(FlightFileName(i, options.test_count)).stem().string());
  }
  return names;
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
  RunAll(options, Plan(options));
  const Json study = MergeStudyOutputs(options);
  LOG(INFO) << "study: done in " << Seconds(start) << " s (this run)";
  return study;
}

std::vector<StudyTask> StudyTasks(const StudyOptions& options) {
  Validate(options);
  std::vector<StudyTask> tasks;
  for (const PlannedTask& planned : Plan(options)) tasks.push_back(planned.task);
  return tasks;
}

bool StudyTaskDone(const StudyOptions& options, const StudyTask& task) {
  return Done(options, task);
}

Json StudyTasksJson(const StudyOptions& options) {
  Validate(options);
  fs::create_directories(options.out_dir);
  CheckConfig(options);
  Json tasks = Json::Array();
  for (const StudyTask& task : StudyTasks(options)) {
    Json entry = Json::Object();
    entry.Set("id", Json(task.id));
    entry.Set("kind", Json(task.kind));
    entry.Set("after", Json::ArrayOf(task.after));
    entry.Set("cores", Json(task.cores));
    entry.Set("done", Json(Done(options, task)));
    tasks.Append(entry);
  }
  Json out = Json::Object();
  out.Set("out", Json(fs::absolute(options.out_dir).lexically_normal().string()));
  out.Set("tasks", tasks);
  return out;
}

void RunStudyTask(const StudyOptions& options, const std::string& id) {
  Validate(options);
  fs::create_directories(options.out_dir);
  CheckConfig(options);
  const std::vector<PlannedTask> plan = Plan(options);
  for (const PlannedTask& planned : plan) {
    if (planned.task.id != id) continue;
    TaskInputs inputs(options);
    RunPlanned(options, planned, inputs);
    return;
  }
  throw UsageError("--task: '" + id + "' is not a task of this study (--list_tasks lists them)");
}

Json MergeStudyOutputs(const StudyOptions& options) {
  Validate(options);
  if (!fs::exists(fs::path(options.out_dir) / "study-config.json")) {
    throw UsageError("study merge: " + options.out_dir +
                     " holds no study-config.json: no task of this study has run there");
  }
  CheckConfig(options);
  std::vector<std::string> missing;
  for (const StudyTask& task : StudyTasks(options)) {
    if (!Done(options, task)) missing.push_back(task.id);
  }
  if (!missing.empty()) {
    std::string list;
    for (size_t i = 0; i < missing.size() && i < 10; ++i) list += (i ? ", " : "") + missing[i];
    if (missing.size() > 10) list += ", ... (" + std::to_string(missing.size() - 10) + " more)";
    throw UsageError("study merge: " + std::to_string(missing.size()) +
                     " task outputs are missing under " + options.out_dir + ": " + list);
  }
  const StudyMerge merged = MergeStudy(options);  // every task output checked first
  const std::string study_text = merged.study.Dump();
  AtomicFile json((fs::path(options.out_dir) / "study.json").string());
  json.stream() << study_text;
  AtomicFile times((fs::path(options.out_dir) / "study-times.json").string());
  times.stream() << merged.times.Dump();
  AtomicFile md((fs::path(options.out_dir) / "study.md").string());
  md.stream() << StudyMarkdown(merged.study);
  // The figures from the text study.json will hold (their messages name its lines), before
  // the documents are committed: a failure there leaves the previous study as it was.
  if (options.figures) {
    WriteAllFiguresFromTextWithPlugin(study_text, options.out_dir, options.out_dir, "study.json");
  }
  CommitAll({&json, &times, &md});
  LOG(INFO) << "study: every task's own time: " << merged.times.Find("task_seconds")->number()
            << " s (study-times.json)";
  return merged.study;
}

}  // namespace adsbtrack
