#include "bench/harness/harness.h"

#include "core/util/git_revision.h"

#include <glog/logging.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <sstream>

#include "core/util/errors.h"
#include "core/io/atomic_file.h"
#include "core/io/dataset_manifest.h"
#include "core/io/estimate_csv.h"
#include "core/io/params_json.h"
#include "core/io/metrics_json.h"
#include "core/track/metrics.h"
#include "bench/harness/methods.h"
#include "core/track/run_imm.h"
#include "plots/figures_loader.h"
#include "tuning/multi_start.h"
#include "tuning/oracle.h"
#include "tuning/rnn_trainer.h"


namespace adsbtrack {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

const std::vector<std::string>& MethodNames() {
  // The smoothers after the filters: offline methods (every message for every estimate).
  static const std::vector<std::string> kMethods = {
      "raw",      "kf6d", "empirical",     "oracle",
      "oracle-tv", "adaptive", "rnn", "kf6d-smoother", "empirical-smoother", "oracle-smoother"};
  return kMethods;
}

double Seconds(Clock::time_point since) {
  return std::chrono::duration<double>(Clock::now() - since).count();
}

struct FlightData {
  DatasetFlight flight;
  CartesianTrack track;
  std::optional<GaussKrugerGrid> grid;
};

struct Fold {
  std::vector<size_t> train, val, test;
};

std::vector<Fold> MakeFolds(const std::vector<FlightData>& flights, const std::string& protocol) {
  std::vector<Fold> folds;
  if (protocol == "paper") {
    Fold fold;
    for (size_t i = 0; i < flights.size(); ++i) {
      const std::string& split = flights[i].flight.split;
      (split == "train" ? fold.train : split == "val" ? fold.val : fold.test).push_back(i);
    }
    if (fold.train.empty() || fold.test.empty()) {
      throw UsageError("protocol paper needs train and test flights in the dataset");
    }
    folds.push_back(fold);
    return folds;
  }
  const size_t n = flights.size();
  if (n < 3) throw UsageError("protocol loo needs at least 3 flights");
  for (size_t i = 0; i < n; ++i) {
    Fold fold;
    fold.test.push_back(i);
    const size_t val_count = n >= 5 ? 2 : 1;
    for (size_t k = 1; k < n; ++k) {
      const size_t j = (i + k) % n;
      (k <= val_count ? fold.val : fold.train).push_back(j);
    }
    folds.push_back(fold);
  }
  return folds;
}

std::vector<CartesianTrack> Tracks(const std::vector<FlightData>& flights,
                                   const std::vector<size_t>& indices) {
  std::vector<CartesianTrack> tracks;
  for (size_t i : indices) tracks.push_back(flights[i].track);
  return tracks;
}

struct MethodResult {
  std::string method;
  FilterRun run;
  ErrorMetrics metrics;
  Json params;
  double run_time_s = 0.0;
  std::string estimate_csv;
};

Json MethodJson(const MethodResult& result) {
  Json json = Json::Object();
  Json metrics = ErrorMetricsToJson(result.metrics);
  json.Set("metrics", metrics);
  json.Set("estimate_csv", Json(result.estimate_csv));
  json.Set("run_time_s", Json(result.run_time_s));
  if (!result.params.is_null()) json.Set("params", result.params);
  Json events = Json::Object();
  events.Set("gap_reinitialisations", Json(result.run.events.reinitialisations));
  events.Set("divergence_resets", Json(result.run.events.divergence_resets));
  events.Set("gated_messages", Json(result.run.events.gated_messages));
  events.Set("failed_updates", Json(result.run.events.failed_updates));
  json.Set("events", events);
  json.Set("error_3d_m", Json::ArrayOf(result.metrics.error_3d_m));
  return json;
}

double Reduction(double value, double reference) {
  return 100.0 * (1.0 - value / reference);
}

// The manifest's flights with their tracks; bench scores against truth, so every flight
// needs truth columns.
std::vector<FlightData> LoadFlights(const DatasetManifest& manifest) {
  std::vector<FlightData> flights;
  for (const DatasetFlight& flight : manifest.flights) {
    FlightData data;
    data.flight = flight;
    data.track = LoadDatasetTrack(manifest, flight, LoadOptions(), &data.grid);
    bool has_truth = false;
    for (const CartesianSample& s : data.track.samples) has_truth = has_truth || s.has_truth;
    if (!has_truth) throw InputError(flight.path, 0, "", "bench needs truth columns");
    flights.push_back(std::move(data));
  }
  return flights;
}

// tune's defaults, or with --quick a cut-down fit (one start, short LM and polish, no
// perturbation rounds).
TuneOptions BenchTuneOptions(const BenchOptions& options) {
  TuneOptions tune;
  tune.threads = options.threads;
  tune.progress = false;
  if (options.quick) CutToQuickBudget(&tune);
  return tune;
}

int RnnEpochs(const BenchOptions& options) { return QuickEpochs(options.quick, options.epochs); }

// What a fold fits on its training split: the empirical (joint) parameters and the RNN.
struct FoldFit {
  TuneResult empirical;
  double empirical_s = 0.0;
  RnnTrainingResult trained;
  double train_s = 0.0;
};

FoldFit FitFold(const std::vector<CartesianTrack>& train, const std::vector<CartesianTrack>& val,
                const TuneOptions& tune, const BenchOptions& options,
                const RunOptions& run_options) {
  FoldFit fit;
  Clock::time_point stage = Clock::now();
  // The joint fit is `tune` on the training split with tune's own defaults (8 starts,
  // BFGS polish up to 200 iterations), as a user reproduces the empirical baseline; a
  // cut-down fit (2 starts, 40-iteration polish) lands in different local optima of the
  // pooled objective after last-bit changes to the filter
  // (docs/design.md, "Evidence: tuning and speed").
  fit.empirical = TuneOracle(train, ImmParameters(), tune);
  fit.empirical_s = Seconds(stage);
  LOG(INFO) << "bench: empirical RMSE on train " << fit.empirical.rmse_after_m << " m in "
            << fit.empirical_s << " s; training the RNN";

  stage = Clock::now();
  RnnTrainerOptions trainer;
  trainer.epochs = RnnEpochs(options);
  trainer.seed = options.seed;
  trainer.threads = options.threads;
  trainer.run = run_options;
  fit.trained = TrainRnn(train, val, fit.empirical.parameters, trainer);
  fit.train_s = Seconds(stage);
  LOG(INFO) << "bench: RNN trained in " << fit.train_s << " s (best epoch "
            << fit.trained.best_epoch << ")";
  return fit;
}

std::vector<std::string> FlightNames(const std::vector<FlightData>& flights,
                                     const std::vector<size_t>& indices) {
  std::vector<std::string> names;
  for (size_t i : indices) names.push_back(flights[i].flight.name);
  return names;
}

Json FoldJson(const Fold& fold, const std::vector<FlightData>& flights, const FoldFit& fit) {
  Json fold_json = Json::Object();
  fold_json.Set("train", Json::ArrayOf(FlightNames(flights, fold.train)));
  fold_json.Set("val", Json::ArrayOf(FlightNames(flights, fold.val)));
  fold_json.Set("empirical", ImmParametersToJson(fit.empirical.parameters));
  fold_json.Set("empirical_fit", TuneResultToJson(fit.empirical));
  fold_json.Set("empirical_seconds", Json(fit.empirical_s));
  fold_json.Set("rnn_training_seconds", Json(fit.train_s));
  fold_json.Set("rnn_best_epoch", Json(fit.trained.best_epoch));
  return fold_json;
}

// The estimate files of every method, committed together at the end (CommitAll); the test
// flights' workers add theirs concurrently.
struct Outputs {
  std::mutex mutex;
  std::vector<std::unique_ptr<AtomicFile>> files;

  void Add(std::unique_ptr<AtomicFile> file) {
    const std::lock_guard<std::mutex> lock(mutex);
    files.push_back(std::move(file));
  }
};

// One test flight: its oracle fit, then every method (oracle-tv only with true-noise
// columns), each scored and its estimates written to estimates/FLIGHT_METHOD.csv.
std::vector<MethodResult> RunTestFlight(const FlightData& data, const FoldFit& fit,
                                        const TuneOptions& oracle_tune,
                                        const RunOptions& run_options, const std::string& out_dir,
                                        Outputs* outputs) {
  LOG(INFO) << "bench: " << data.flight.name << ": oracle fit";
  Clock::time_point oracle_start = Clock::now();
  // The same multi-start as `tune --init=EMPIRICAL` (starts around the defaults plus the
  // empirical parameters): starting only around the empirical parameters finds a worse
  // local minimum (docs/design.md, "Evidence: tuning and speed").
  const TuneResult oracle = TuneOracle({data.track}, ImmParameters(), oracle_tune);
  const double oracle_s = Seconds(oracle_start);
  std::vector<MethodResult> out;
  for (const std::string& method : MethodNames()) {
    MethodResult r;
    r.method = method;
    const Clock::time_point method_start = Clock::now();
    MethodInputs inputs;
    inputs.empirical = &fit.empirical.parameters;
    inputs.oracle = &oracle.parameters;
    inputs.model = &fit.trained.model;
    std::optional<TuneResult> tv;
    if (method == "oracle-tv") {
      if (!HasTrueNoiseColumns(data.track)) continue;  // a dataset without them
      tv = FitOracleTv(data.track, oracle.parameters, oracle_tune);
      inputs.oracle_tv = &tv->parameters;
    }
    r.run = RunMethod(method, data.track, inputs, run_options, &r.params);
    if (method == "oracle") r.params.Set("fit", TuneResultToJson(oracle));
    if (tv) r.params.Set("fit", TuneResultToJson(*tv));
    r.run_time_s = Seconds(method_start) + (method == "oracle" ? oracle_s : 0.0);
    r.metrics = ComputeErrorMetrics(data.track, r.run);
    r.estimate_csv = "estimates/" + data.flight.name + "_" + method + ".csv";
    auto csv = std::make_unique<AtomicFile>((fs::path(out_dir) / r.estimate_csv).string());
    WriteEstimateCsv(csv->stream(),
                     {{&data.track, &r.run, data.grid ? &*data.grid : nullptr}}, false);
    csv->Finish();
    outputs->Add(std::move(csv));
    out.push_back(std::move(r));
  }
  LOG(INFO) << "bench: " << data.flight.name << ": done";
  return out;
}

// A test flight's entry of results.json: every method with its reductions (%) against raw
// and the oracle on this flight.
Json FlightJson(const FlightData& data, size_t fold_index, const std::vector<MethodResult>& results) {
  Json flight_json = Json::Object();
  flight_json.Set("name", Json(data.flight.name));
  flight_json.Set("file", Json(data.flight.file));
  flight_json.Set("split", Json("test"));
  flight_json.Set("fold", Json(static_cast<int>(fold_index)));
  Json methods = Json::Object();
  double raw_total = kNaN, oracle_total = kNaN;
  for (const MethodResult& r : results) {
    if (r.method == "raw") raw_total = r.metrics.rmse_total_m;
    if (r.method == "oracle") oracle_total = r.metrics.rmse_total_m;
  }
  for (const MethodResult& r : results) {
    Json method_json = MethodJson(r);
    method_json.Set("reduction_vs_raw_pct", Json(Reduction(r.metrics.rmse_total_m, raw_total)));
    method_json.Set("reduction_vs_oracle_pct",
                    Json(Reduction(r.metrics.rmse_total_m, oracle_total)));
    methods.Set(r.method, method_json);
  }
  flight_json.Set("methods", methods);
  return flight_json;
}

// Mean and sample standard deviation (n - 1; 0 for one value) of value(i), i < count, from
// the running sums (the variance clamped at 0 against rounding).
template <typename Value>
std::pair<double, double> MeanStd(size_t count, const Value& value) {
  double sum = 0.0, sum2 = 0.0;
  for (size_t i = 0; i < count; ++i) {
    const double v = value(i);
    sum += v;
    sum2 += v * v;
  }
  const double n = static_cast<double>(count);
  const double mean = sum / n;
  const double var = count > 1 ? std::max(0.0, (sum2 - n * mean * mean) / (n - 1.0)) : 0.0;
  return std::make_pair(mean, std::sqrt(var));
}

using PerMethod = std::map<std::string, std::vector<MethodResult>>;

// A method's summary over the test flights: mean metrics, and for the total RMSE and the
// reductions also the standard deviation (over the folds for loo). The reductions pair
// flight i of `method` with flight i of the reference.
Json MethodSummaryJson(const std::vector<MethodResult>& rs, const PerMethod& per_method) {
  auto mean_std = [&](auto value) { return MeanStd(rs.size(), value); };
  Json m = Json::Object();
  m.Set("rmse_x_m", Json(mean_std([&](size_t i) { return rs[i].metrics.rmse_x_m; }).first));
  m.Set("rmse_y_m", Json(mean_std([&](size_t i) { return rs[i].metrics.rmse_y_m; }).first));
  m.Set("rmse_z_m", Json(mean_std([&](size_t i) { return rs[i].metrics.rmse_z_m; }).first));
  const auto total = mean_std([&](size_t i) { return rs[i].metrics.rmse_total_m; });
  m.Set("rmse_total_m", Json(total.first));
  m.Set("rmse_total_std_m", Json(total.second));
  m.Set("mae_3d_m", Json(mean_std([&](size_t i) { return rs[i].metrics.mae_3d_m; }).first));
  m.Set("nees_mean", Json(mean_std([&](size_t i) { return rs[i].metrics.nees_mean; }).first));
  m.Set("nis_mean", Json(mean_std([&](size_t i) { return rs[i].metrics.nis_mean; }).first));
  auto reduction = [&](const std::string& reference) {
    const std::vector<MethodResult>& ref = per_method.at(reference);
    return mean_std([&](size_t i) {
      return Reduction(rs[i].metrics.rmse_total_m, ref[i].metrics.rmse_total_m);
    });
  };
  const auto vs_raw = reduction("raw");
  const auto vs_oracle = reduction("oracle");
  m.Set("reduction_vs_raw_pct", Json(vs_raw.first));
  m.Set("reduction_vs_raw_std_pct", Json(vs_raw.second));
  m.Set("reduction_vs_oracle_pct", Json(vs_oracle.first));
  m.Set("reduction_vs_oracle_std_pct", Json(vs_oracle.second));
  m.Set("test_flights", Json(static_cast<int>(rs.size())));
  return m;
}

// results.json's description of the run: protocol, sizes, revision, dataset and seeds.
void SetRunDescription(const BenchOptions& options, const DatasetManifest& manifest,
                       Json* results) {
  results->Set("protocol", Json(options.protocol));
  results->Set("quick", Json(options.quick));
  results->Set("seed", Json(static_cast<double>(options.seed)));
  results->Set("rnn_epochs", Json(RnnEpochs(options)));
  results->Set("git_revision",
               Json(GitRevision(fs::path(options.dataset_path).parent_path().string())));
  results->Set("dataset", Json(options.dataset_path));
  results->Set("dataset_name", Json(manifest.name));
  results->Set("dataset_flights", Json(static_cast<int>(manifest.flights.size())));
  Json splits = Json::Object();
  for (const char* split : {"train", "val", "test"}) {
    splits.Set(split, Json(static_cast<int>(manifest.Split(split).size())));
  }
  results->Set("dataset_splits", splits);
  // What each seed seeds: the data's simulation seed (from dataset.json's generator, null
  // for a user's own flights) is not the bench's --seed, which seeds the RNN's weights.
  results->Set("dataset_generator", manifest.generator);
  Json seeds = Json::Object();
  const Json* simulation =
      manifest.generator.is_object() ? manifest.generator.Find("seed") : nullptr;
  seeds.Set("simulation", simulation != nullptr ? *simulation : Json());
  seeds.Set("rnn_weights", Json(static_cast<double>(options.seed)));
  results->Set("seeds", seeds);
}

// The estimates, results.json and results.md are committed together (CommitAll): a failed
// run leaves none of them.
void CommitResults(const Json& results, const std::string& out_dir, Outputs* outputs) {
  std::vector<std::unique_ptr<AtomicFile>>& files = outputs->files;
  files.push_back(std::make_unique<AtomicFile>((fs::path(out_dir) / "results.json").string()));
  files.back()->stream() << results.Dump();
  files.push_back(std::make_unique<AtomicFile>((fs::path(out_dir) / "results.md").string()));
  files.back()->stream() << ResultsMarkdown(results);
  std::vector<AtomicFile*> pointers;
  for (const std::unique_ptr<AtomicFile>& output : files) pointers.push_back(output.get());
  CommitAll(pointers);
}

}  // namespace

Json RunBenchmark(const BenchOptions& options) {
  const Clock::time_point start = Clock::now();
  Outputs outputs;
  if (options.protocol != "paper" && options.protocol != "loo") {
    throw UsageError("--protocol must be paper or loo (got '" + options.protocol + "')");
  }
  const DatasetManifest manifest = ReadDatasetManifest(options.dataset_path);
  const std::vector<FlightData> flights = LoadFlights(manifest);
  const std::vector<Fold> folds = MakeFolds(flights, options.protocol);
  fs::create_directories(fs::path(options.out_dir) / "estimates");
  const RunOptions run_options;
  const TuneOptions tune = BenchTuneOptions(options);

  Json flights_json = Json::Array();
  PerMethod per_method;  // test results
  Json folds_json = Json::Array();
  for (size_t f = 0; f < folds.size(); ++f) {
    const Fold& fold = folds[f];
    const std::vector<CartesianTrack> train = Tracks(flights, fold.train);
    LOG(INFO) << "bench: fold " << f + 1 << "/" << folds.size() << ": joint fit (empirical) on "
              << train.size() << " training flights";
    const FoldFit fit = FitFold(train, Tracks(flights, fold.val), tune, options, run_options);
    folds_json.Append(FoldJson(fold, flights, fit));

    // Test flights in parallel; each runs its oracle fit and every method.
    std::vector<std::vector<MethodResult>> results(fold.test.size());
    TuneOptions oracle_tune = tune;
    oracle_tune.init = fit.empirical.parameters.noise;
    // Non-quick: tune's defaults, as `tune --init=EMPIRICAL` on the test flight.
    oracle_tune.threads = fold.test.size() > 1 ? 1 : options.threads;
    RunParallel(static_cast<int>(fold.test.size()), options.threads, [&](int test_index) {
      const size_t t = static_cast<size_t>(test_index);
      results[t] = RunTestFlight(flights[fold.test[t]], fit, oracle_tune, run_options,
                                 options.out_dir, &outputs);
    });
    for (size_t t = 0; t < fold.test.size(); ++t) {
      flights_json.Append(FlightJson(flights[fold.test[t]], f, results[t]));
      for (const MethodResult& r : results[t]) per_method[r.method].push_back(r);
    }
  }

  // Summary over test flights: means (and standard deviations over folds for loo).
  Json summary = Json::Object();
  std::vector<std::string> present;
  for (const std::string& method : MethodNames()) {
    if (per_method.count(method) == 0) continue;
    present.push_back(method);
    summary.Set(method, MethodSummaryJson(per_method[method], per_method));
  }

  Json results = Json::Object();
  SetRunDescription(options, manifest, &results);
  results.Set("methods", Json::ArrayOf(present));
  results.Set("paper", Json::Object());
  results["paper"].Set("reduction_vs_raw_pct", Json(58.98));
  results["paper"].Set("reduction_vs_oracle_pct", Json(28.56));
  results.Set("flights", flights_json);
  results.Set("folds", folds_json);
  results.Set("summary", summary);
  results.Set("wall_time_s", Json(Seconds(start)));

  CommitResults(results, options.out_dir, &outputs);
  // The figures are drawn from the committed files.
  if (options.figures) {
    WriteAllFiguresWithPlugin(results, options.out_dir, options.out_dir, "results.json");
  }
  return results;
}

namespace {

std::string MarkdownNumber(const Json* value, int decimals) {
  if (value == nullptr || !value->is_number() || !std::isfinite(value->number())) return "n/a";
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.*f", decimals, value->number());
  return buffer;
}

// A seed or a count as written in the document ("?" when absent).
std::string MarkdownInteger(const Json* value) {
  if (value == nullptr || value->is_null()) return "?";
  if (value->is_string()) return value->string();
  return MarkdownNumber(value, 0);
}

// Sum of flights[].methods[method].events[key] over the test flights.
int TestEventCount(const Json& results, const std::string& method, const char* key) {
  const Json* flights = results.Find("flights");
  if (flights == nullptr || !flights->is_array()) return 0;
  int count = 0;
  for (const Json& flight : flights->items()) {
    const Json* split = flight.Find("split");
    if (split != nullptr && split->is_string() && split->string() != "test") continue;
    const Json* methods = flight.Find("methods");
    const Json* entry = methods != nullptr ? methods->Find(method) : nullptr;
    const Json* events = entry != nullptr ? entry->Find("events") : nullptr;
    const Json* value = events != nullptr ? events->Find(key) : nullptr;
    if (value != nullptr && value->is_number()) count += static_cast<int>(value->number());
  }
  return count;
}

// What ResultsMarkdown reads of results.json besides the summary.
struct RunFacts {
  bool loo = false;
  bool quick = false;
  const Json* folds = nullptr;
  size_t fold_count = 0;
  int test_flights = 0;
};

RunFacts ReadRunFacts(const Json& results) {
  RunFacts facts;
  facts.loo = results.Find("protocol")->string() == "loo";
  const Json* quick_json = results.Find("quick");
  facts.quick = quick_json != nullptr && quick_json->is_bool() && quick_json->boolean();
  facts.folds = results.Find("folds");
  facts.fold_count =
      facts.folds != nullptr && facts.folds->is_array() ? facts.folds->items().size() : 0;
  if (const Json* flights = results.Find("flights"); flights != nullptr && flights->is_array()) {
    for (const Json& flight : flights->items()) {
      const Json* split = flight.Find("split");
      facts.test_flights += split != nullptr && split->is_string() && split->string() == "test";
    }
  }
  return facts;
}

// The dataset line: its path, flight counts and how it was made.
void WriteDatasetLine(const Json& results, std::ostringstream* md) {
  *md << "- Dataset: `" << results.Find("dataset")->string() << "`";
  if (const Json* count = results.Find("dataset_flights"); count != nullptr) {
    *md << ", " << MarkdownInteger(count) << " flights";
    if (const Json* splits = results.Find("dataset_splits"); splits != nullptr) {
      *md << " (" << MarkdownInteger(splits->Find("train")) << " train, "
          << MarkdownInteger(splits->Find("val")) << " val, "
          << MarkdownInteger(splits->Find("test")) << " test in the manifest)";
    }
  }
  const Json* generator = results.Find("dataset_generator");
  if (generator != nullptr && generator->is_object()) {
    *md << "; simulated by `adsbtrack simulate`, preset "
        << (generator->Find("preset") != nullptr ? generator->Find("preset")->string() : "?");
    if (const Json* scale = generator->Find("noise_scale"); scale != nullptr && scale->is_number()) {
      *md << ", noise x" << JsonNumber(scale->number());
    }
  } else if (generator != nullptr) {
    *md << "; not simulated (no generator in the manifest)";
  }
  *md << ".\n";
}

// What was run: the dataset, the protocol, the run's size and every seed, each named for
// what it seeds.
void WriteRunDescription(const Json& results, const RunFacts& facts, std::ostringstream* md) {
  const Json* name = results.Find("dataset_name");
  *md << "# adsbtrack bench"
      << (name != nullptr && name->is_string() && !name->string().empty() ? ": " + name->string()
                                                                          : std::string())
      << "\n\n";
  WriteDatasetLine(results, md);
  if (facts.loo) {
    *md << "- Protocol: loo (leave one out): each flight is the test flight once; of the others "
           "the two that follow it validate and the rest train; " << facts.fold_count
        << " folds, " << facts.test_flights << " test flights; figures are the mean +- standard "
                                               "deviation over the folds.\n";
  } else {
    *md << "- Protocol: paper (the manifest's split): the train flights fit the empirical "
           "parameters and train the RNN, the val flights select the RNN's epoch; "
        << facts.test_flights << " test flight" << (facts.test_flights == 1 ? "" : "s")
        << " scored.\n";
  }
  *md << "- Run: " << (facts.quick ? "--quick (one tuning start, cut-down fits, at most 3 RNN epochs: "
                                     "a CI check, not the reference figures)"
                                   : "full (not --quick): tune's defaults for every fit")
      << "; RNN epochs " << MarkdownNumber(results.Find("rnn_epochs"), 0) << ".\n";
  const Json* seeds = results.Find("seeds");
  *md << "- Seeds: simulation "
      << (seeds != nullptr ? MarkdownInteger(seeds->Find("simulation")) : std::string("?"))
      << " (dataset.json's generator: the missions and every noise source of the data); "
         "RNN weights "
      << MarkdownInteger(seeds != nullptr ? seeds->Find("rnn_weights") : results.Find("seed"))
      << " (bench --seed: the network's initial weights); the tuning's start design and "
         "perturbation clouds use fixed seeds of their own.\n";
  *md << "- Revision " << results.Find("git_revision")->string() << ".\n\n";
}

// The summary table, one row per method (loo: with +- the standard deviation over the
// folds). Returns the methods that diverged, with their reset counts.
std::vector<std::string> WriteSummaryTable(const Json& results, const Json& summary, bool loo,
                                           std::ostringstream* md) {
  const auto number = MarkdownNumber;
  *md << "| method | RMSE x (m) | RMSE y (m) | RMSE z (m) | RMSE total (m) | vs raw | vs oracle | "
         "3D MAE (m) | NEES | NIS | resets | gated |\n";
  *md << "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n";
  std::vector<std::string> diverged;
  for (const auto& [method, m] : summary.members()) {
    std::string total = number(m.Find("rmse_total_m"), 2);
    std::string vs_raw = number(m.Find("reduction_vs_raw_pct"), 2) + " %";
    std::string vs_oracle = number(m.Find("reduction_vs_oracle_pct"), 2) + " %";
    if (loo) {
      total += " +- " + number(m.Find("rmse_total_std_m"), 2);
      vs_raw += " +- " + number(m.Find("reduction_vs_raw_std_pct"), 1);
      vs_oracle += " +- " + number(m.Find("reduction_vs_oracle_std_pct"), 1);
    }
    const int resets = TestEventCount(results, method, "divergence_resets");
    const int gated = TestEventCount(results, method, "gated_messages");
    if (resets > 0) diverged.push_back(method + " (" + std::to_string(resets) + ")");
    *md << "| " << method << " | " << number(m.Find("rmse_x_m"), 2) << " | "
        << number(m.Find("rmse_y_m"), 2) << " | " << number(m.Find("rmse_z_m"), 2) << " | "
        << total << " | " << vs_raw << " | " << vs_oracle << " | "
        << number(m.Find("mae_3d_m"), 2) << " | " << number(m.Find("nees_mean"), 2) << " | "
        << number(m.Find("nis_mean"), 2) << " | " << resets << (resets > 0 ? " (!)" : "")
        << " | " << gated << " |\n";
  }
  return diverged;
}

// The RNN's selected epochs, flagged when validation chose epoch 0 (the untrained network).
void WriteRnnEpochs(const RunFacts& facts, std::ostringstream* md) {
  const Json* folds = facts.folds;
  std::vector<std::string> untrained;
  for (size_t f = 0; f < facts.fold_count; ++f) {
    const Json* best = folds->items()[f].Find("rnn_best_epoch");
    if (best != nullptr && best->is_number() && best->number() == 0.0) {
      untrained.push_back(std::to_string(f + 1));
    }
  }
  if (!untrained.empty()) {
    *md << "\n**Untrained RNN**: validation selected epoch 0, the untrained network, ";
    if (facts.loo) {
      *md << "in " << untrained.size() << " of " << facts.fold_count << " folds (";
      for (size_t i = 0; i < untrained.size(); ++i) *md << (i ? ", " : "") << untrained[i];
      *md << ")";
    } else {
      *md << "so the rnn row is the network before training";
    }
    *md << ".\n";
  } else if (facts.fold_count > 0) {
    *md << "\nRNN best epoch (selected on validation)" << (facts.loo ? " per fold" : "") << ":";
    for (size_t f = 0; f < facts.fold_count; ++f) {
      *md << (f ? ", " : " ") << MarkdownInteger(folds->items()[f].Find("rnn_best_epoch"));
    }
    *md << ".\n";
  }
}

// How to read the table, and each method's definition.
void WriteNotes(const Json& summary, std::ostringstream* md) {
  *md << "\nReductions are 100 (1 - RMSE_total / RMSE_total(reference)); the paper reports "
         "58.98 % against raw and 28.56 % against the oracle for its RNN-enhanced IMM-KF. "
         "NEES: mean of e^T P^-1 e over the position (3 when consistent); NIS: mean "
         "mode-weighted innovation statistic (6 when consistent); n/a for methods without a "
         "covariance. resets: divergence resets (re-initialisations after persistent gating); "
         "gated: messages every model rejected; both summed over the test flights.\n";
  *md << "\nMethods:\n\n";
  for (const auto& [method, m] : summary.members()) {
    const std::string definition = MethodDefinition(method);
    *md << "- " << method << ": " << (definition.empty() ? "(no definition)" : definition)
        << ".\n";
  }
}

}  // namespace

std::string ResultsMarkdown(const Json& results) {
  std::ostringstream md;
  const Json* summary = results.Find("summary");
  const RunFacts facts = ReadRunFacts(results);
  WriteRunDescription(results, facts, &md);
  const std::vector<std::string> diverged = WriteSummaryTable(results, *summary, facts.loo, &md);
  // Flags: an untrained RNN and a filter that diverged.
  if (summary->Find("rnn") != nullptr && facts.folds != nullptr && facts.folds->is_array()) {
    WriteRnnEpochs(facts, &md);
  }
  if (!diverged.empty()) {
    md << "\n**Diverged and reset** (divergence resets over the test flights): ";
    for (size_t i = 0; i < diverged.size(); ++i) md << (i ? ", " : "") << diverged[i];
    md << ". The filter re-initialised after persistent gating; its figures include the "
          "restarts.\n";
  }
  WriteNotes(*summary, &md);
  return md.str();
}

}  // namespace adsbtrack
