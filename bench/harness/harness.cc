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

}  // namespace

Json RunBenchmark(const BenchOptions& options) {
  const Clock::time_point start = Clock::now();
  std::mutex outputs_mutex;  // the flight workers add their estimate files to `outputs`
  std::vector<std::unique_ptr<AtomicFile>> outputs;
  if (options.protocol != "paper" && options.protocol != "loo") {
    throw UsageError("--protocol must be paper or loo (got '" + options.protocol + "')");
  }
  const DatasetManifest manifest = ReadDatasetManifest(options.dataset_path);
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
  const std::vector<Fold> folds = MakeFolds(flights, options.protocol);
  fs::create_directories(fs::path(options.out_dir) / "estimates");
  const RunOptions run_options;

  TuneOptions tune;
  tune.threads = options.threads;
  tune.progress = false;
  if (options.quick) {
    tune.starts = 1;
    tune.max_iterations = 15;
    tune.polish_max_iterations = 20;
    tune.perturbation_rounds = 0;
  }

  Json flights_json = Json::Array();
  std::map<std::string, std::vector<MethodResult>> per_method;  // test results
  Json folds_json = Json::Array();
  for (size_t f = 0; f < folds.size(); ++f) {
    const Fold& fold = folds[f];
    const std::vector<CartesianTrack> train = Tracks(flights, fold.train);
    const std::vector<CartesianTrack> val = Tracks(flights, fold.val);
    LOG(INFO) << "bench: fold " << f + 1 << "/" << folds.size() << ": joint fit (empirical) on "
              << train.size() << " training flights";
    Clock::time_point stage = Clock::now();
    // The joint fit is `tune` on the training split with tune's own defaults (8 starts,
    // BFGS polish up to 200 iterations), as a user reproduces the empirical baseline; a
    // cut-down fit (2 starts, 40-iteration polish) lands in different local optima of the
    // pooled objective after last-bit changes to the filter
    // (docs/design.md, "Evidence: tuning and speed").
    const TuneResult empirical = TuneOracle(train, ImmParameters(), tune);
    const double empirical_s = Seconds(stage);
    LOG(INFO) << "bench: empirical RMSE on train " << empirical.rmse_after_m << " m in "
              << empirical_s << " s; training the RNN";

    stage = Clock::now();
    RnnTrainerOptions trainer;
    trainer.epochs = options.quick ? std::min(options.epochs, 3) : options.epochs;
    trainer.seed = options.seed;
    trainer.threads = options.threads;
    trainer.run = run_options;
    const RnnTrainingResult trained = TrainRnn(train, val, empirical.parameters, trainer);
    const double train_s = Seconds(stage);
    LOG(INFO) << "bench: RNN trained in " << train_s << " s (best epoch " << trained.best_epoch
              << ")";
    Json fold_json = Json::Object();
    fold_json.Set("train", Json::ArrayOf([&] {
                    std::vector<std::string> names;
                    for (size_t i : fold.train) names.push_back(flights[i].flight.name);
                    return names;
                  }()));
    fold_json.Set("val", Json::ArrayOf([&] {
                    std::vector<std::string> names;
                    for (size_t i : fold.val) names.push_back(flights[i].flight.name);
                    return names;
                  }()));
    fold_json.Set("empirical", ImmParametersToJson(empirical.parameters));
    fold_json.Set("empirical_fit", TuneResultToJson(empirical));
    fold_json.Set("empirical_seconds", Json(empirical_s));
    fold_json.Set("rnn_training_seconds", Json(train_s));
    fold_json.Set("rnn_best_epoch", Json(trained.best_epoch));
    folds_json.Append(fold_json);

    // Test flights in parallel; each runs its oracle fit and every method.
    std::vector<std::vector<MethodResult>> results(fold.test.size());
    TuneOptions oracle_tune = tune;
    oracle_tune.init = empirical.parameters.noise;
    // Non-quick: tune's defaults, as `tune --init=EMPIRICAL` on the test flight.
    oracle_tune.threads = fold.test.size() > 1 ? 1 : options.threads;
    RunParallel(static_cast<int>(fold.test.size()), options.threads, [&](int test_index) {
      const size_t t = static_cast<size_t>(test_index);
      const FlightData& data = flights[fold.test[t]];
      LOG(INFO) << "bench: " << data.flight.name << ": oracle fit";
      Clock::time_point oracle_start = Clock::now();
      // The same multi-start as `tune --init=EMPIRICAL` (starts around the defaults plus the
      // empirical parameters): starting only around the empirical parameters finds a worse
      // local minimum (docs/design.md, "Evidence: tuning and speed").
      const TuneResult oracle = TuneOracle({data.track}, ImmParameters(), oracle_tune);
      const double oracle_s = Seconds(oracle_start);
      std::vector<MethodResult>& out = results[t];
      for (const std::string& method : MethodNames()) {
        MethodResult r;
        r.method = method;
        const Clock::time_point method_start = Clock::now();
        MethodInputs inputs;
        inputs.empirical = &empirical.parameters;
        inputs.oracle = &oracle.parameters;
        inputs.model = &trained.model;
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
        auto csv = std::make_unique<AtomicFile>((fs::path(options.out_dir) / r.estimate_csv).string());
        WriteEstimateCsv(csv->stream(),
                         {{&data.track, &r.run, data.grid ? &*data.grid : nullptr}}, false);
        csv->Finish();
        {
          const std::lock_guard<std::mutex> lock(outputs_mutex);
          outputs.push_back(std::move(csv));
        }
        out.push_back(std::move(r));
      }
      LOG(INFO) << "bench: " << data.flight.name << ": done";
    });
    for (size_t t = 0; t < fold.test.size(); ++t) {
      const FlightData& data = flights[fold.test[t]];
      Json flight_json = Json::Object();
      flight_json.Set("name", Json(data.flight.name));
      flight_json.Set("file", Json(data.flight.file));
      flight_json.Set("split", Json("test"));
      flight_json.Set("fold", Json(static_cast<int>(f)));
      Json methods = Json::Object();
      double raw_total = kNaN, oracle_total = kNaN;
      for (const MethodResult& r : results[t]) {
        if (r.method == "raw") raw_total = r.metrics.rmse_total_m;
        if (r.method == "oracle") oracle_total = r.metrics.rmse_total_m;
      }
      for (const MethodResult& r : results[t]) {
        Json method_json = MethodJson(r);
        method_json.Set("reduction_vs_raw_pct", Json(Reduction(r.metrics.rmse_total_m, raw_total)));
        method_json.Set("reduction_vs_oracle_pct",
                        Json(Reduction(r.metrics.rmse_total_m, oracle_total)));
        methods.Set(r.method, method_json);
        per_method[r.method].push_back(r);
      }
      flight_json.Set("methods", methods);
      flights_json.Append(flight_json);
    }
  }

  // Summary over test flights: means (and standard deviations over folds for loo).
  Json summary = Json::Object();
  std::vector<std::string> present;
  for (const std::string& method : MethodNames()) {
    if (per_method.count(method) == 0) continue;
    present.push_back(method);
    const std::vector<MethodResult>& rs = per_method[method];
    auto mean_std = [&](auto value) {
      double sum = 0.0, sum2 = 0.0;
      for (size_t i = 0; i < rs.size(); ++i) {
        const double v = value(i);
        sum += v;
        sum2 += v * v;
      }
      const double n = static_cast<double>(rs.size());
      const double mean = sum / n;
      const double var = rs.size() > 1 ? std::max(0.0, (sum2 - n * mean * mean) / (n - 1.0)) : 0.0;
      return std::make_pair(mean, std::sqrt(var));
    };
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
      return mean_std([&](size_t i) {
        return Reduction(rs[i].metrics.rmse_total_m,
                         per_method[reference][i].metrics.rmse_total_m);
      });
    };
    const auto vs_raw = reduction("raw");
    const auto vs_oracle = reduction("oracle");
    m.Set("reduction_vs_raw_pct", Json(vs_raw.first));
    m.Set("reduction_vs_raw_std_pct", Json(vs_raw.second));
    m.Set("reduction_vs_oracle_pct", Json(vs_oracle.first));
    m.Set("reduction_vs_oracle_std_pct", Json(vs_oracle.second));
    m.Set("test_flights", Json(static_cast<int>(rs.size())));
    summary.Set(method, m);
  }

  Json results = Json::Object();
  results.Set("protocol", Json(options.protocol));
  results.Set("quick", Json(options.quick));
  results.Set("seed", Json(static_cast<double>(options.seed)));
  results.Set("rnn_epochs", Json(options.quick ? std::min(options.epochs, 3) : options.epochs));
  results.Set("git_revision",
              Json(GitRevision(fs::path(options.dataset_path).parent_path().string())));
  results.Set("dataset", Json(options.dataset_path));
  results.Set("dataset_name", Json(manifest.name));
  results.Set("dataset_flights", Json(static_cast<int>(manifest.flights.size())));
  {
    Json splits = Json::Object();
    for (const char* split : {"train", "val", "test"}) {
      splits.Set(split, Json(static_cast<int>(manifest.Split(split).size())));
    }
    results.Set("dataset_splits", splits);
  }
  // What each seed seeds: the data's simulation seed (from dataset.json's generator, null
  // for a user's own flights) is not the bench's --seed, which seeds the RNN's weights.
  results.Set("dataset_generator", manifest.generator);
  {
    Json seeds = Json::Object();
    const Json* simulation =
        manifest.generator.is_object() ? manifest.generator.Find("seed") : nullptr;
    seeds.Set("simulation", simulation != nullptr ? *simulation : Json());
    seeds.Set("rnn_weights", Json(static_cast<double>(options.seed)));
    results.Set("seeds", seeds);
  }
  results.Set("methods", Json::ArrayOf(present));
  results.Set("paper", Json::Object());
  results["paper"].Set("reduction_vs_raw_pct", Json(58.98));
  results["paper"].Set("reduction_vs_oracle_pct", Json(28.56));
  results.Set("flights", flights_json);
  results.Set("folds", folds_json);
  results.Set("summary", summary);
  results.Set("wall_time_s", Json(Seconds(start)));

  // The estimates, results.json and results.md are committed together (CommitAll): a
  // failed run leaves none of them. The figures are drawn from the committed files.
  outputs.push_back(
      std::make_unique<AtomicFile>((fs::path(options.out_dir) / "results.json").string()));
  outputs.back()->stream() << results.Dump();
  outputs.push_back(
      std::make_unique<AtomicFile>((fs::path(options.out_dir) / "results.md").string()));
  outputs.back()->stream() << ResultsMarkdown(results);
  {
    std::vector<AtomicFile*> files;
    for (const std::unique_ptr<AtomicFile>& output : outputs) files.push_back(output.get());
    CommitAll(files);
  }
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

}  // namespace

std::string ResultsMarkdown(const Json& results) {
  std::ostringstream md;
  const auto number = MarkdownNumber;
  const Json* summary = results.Find("summary");
  const std::string protocol = results.Find("protocol")->string();
  const bool loo = protocol == "loo";
  const Json* quick_json = results.Find("quick");
  const bool quick = quick_json != nullptr && quick_json->is_bool() && quick_json->boolean();
  const Json* folds = results.Find("folds");
  const size_t fold_count = folds != nullptr && folds->is_array() ? folds->items().size() : 0;
  int test_flights = 0;
  if (const Json* flights = results.Find("flights"); flights != nullptr && flights->is_array()) {
    for (const Json& flight : flights->items()) {
      const Json* split = flight.Find("split");
      test_flights += split != nullptr && split->is_string() && split->string() == "test";
    }
  }

  // What was run: the dataset, the protocol, the run's size and every seed, each named for
  // what it seeds.
  const Json* name = results.Find("dataset_name");
  md << "# adsbtrack bench"
     << (name != nullptr && name->is_string() && !name->string().empty() ? ": " + name->string()
                                                                         : std::string())
     << "\n\n";
  md << "- Dataset: `" << results.Find("dataset")->string() << "`";
  if (const Json* count = results.Find("dataset_flights"); count != nullptr) {
    md << ", " << MarkdownInteger(count) << " flights";
    if (const Json* splits = results.Find("dataset_splits"); splits != nullptr) {
      md << " (" << MarkdownInteger(splits->Find("train")) << " train, "
         << MarkdownInteger(splits->Find("val")) << " val, "
         << MarkdownInteger(splits->Find("test")) << " test in the manifest)";
    }
  }
  const Json* generator = results.Find("dataset_generator");
  if (generator != nullptr && generator->is_object()) {
    md << "; simulated by `adsbtrack simulate`, preset "
       << (generator->Find("preset") != nullptr ? generator->Find("preset")->string() : "?");
    if (const Json* scale = generator->Find("noise_scale"); scale != nullptr && scale->is_number()) {
      md << ", noise x" << JsonNumber(scale->number());
    }
  } else if (generator != nullptr) {
    md << "; not simulated (no generator in the manifest)";
  }
  md << ".\n";
  if (loo) {
    md << "- Protocol: loo (leave one out): each flight is the test flight once; of the others "
          "the two that follow it validate and the rest train; " << fold_count
       << " folds, " << test_flights << " test flights; figures are the mean +- standard "
                                       "deviation over the folds.\n";
  } else {
    md << "- Protocol: paper (the manifest's split): the train flights fit the empirical "
          "parameters and train the RNN, the val flights select the RNN's epoch; "
       << test_flights << " test flight" << (test_flights == 1 ? "" : "s") << " scored.\n";
  }
  md << "- Run: " << (quick ? "--quick (one tuning start, cut-down fits, at most 3 RNN epochs: "
                              "a CI check, not the reference figures)"
                            : "full (not --quick): tune's defaults for every fit")
     << "; RNN epochs " << number(results.Find("rnn_epochs"), 0) << ".\n";
  const Json* seeds = results.Find("seeds");
  md << "- Seeds: simulation "
     << (seeds != nullptr ? MarkdownInteger(seeds->Find("simulation")) : std::string("?"))
     << " (dataset.json's generator: the missions and every noise source of the data); "
        "RNN weights "
     << MarkdownInteger(seeds != nullptr ? seeds->Find("rnn_weights") : results.Find("seed"))
     << " (bench --seed: the network's initial weights); the tuning's start design and "
        "perturbation clouds use fixed seeds of their own.\n";
  md << "- Revision " << results.Find("git_revision")->string() << ".\n\n";

  md << "| method | RMSE x (m) | RMSE y (m) | RMSE z (m) | RMSE total (m) | vs raw | vs oracle | "
        "3D MAE (m) | NEES | NIS | resets | gated |\n";
  md << "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n";
  std::vector<std::string> diverged;
  for (const auto& [method, m] : summary->members()) {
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
    md << "| " << method << " | " << number(m.Find("rmse_x_m"), 2) << " | "
       << number(m.Find("rmse_y_m"), 2) << " | " << number(m.Find("rmse_z_m"), 2) << " | "
       << total << " | " << vs_raw << " | " << vs_oracle << " | "
       << number(m.Find("mae_3d_m"), 2) << " | " << number(m.Find("nees_mean"), 2) << " | "
       << number(m.Find("nis_mean"), 2) << " | " << resets << (resets > 0 ? " (!)" : "")
       << " | " << gated << " |\n";
  }

  // Flags: an untrained RNN and a filter that diverged.
  if (summary->Find("rnn") != nullptr && folds != nullptr && folds->is_array()) {
    std::vector<std::string> untrained;
    for (size_t f = 0; f < fold_count; ++f) {
      const Json* best = folds->items()[f].Find("rnn_best_epoch");
      if (best != nullptr && best->is_number() && best->number() == 0.0) {
        untrained.push_back(std::to_string(f + 1));
      }
    }
    if (!untrained.empty()) {
      md << "\n**Untrained RNN**: validation selected epoch 0, the untrained network, ";
      if (loo) {
        md << "in " << untrained.size() << " of " << fold_count << " folds (";
        for (size_t i = 0; i < untrained.size(); ++i) md << (i ? ", " : "") << untrained[i];
        md << ")";
      } else {
        md << "so the rnn row is the network before training";
      }
      md << ".\n";
    } else if (fold_count > 0) {
      md << "\nRNN best epoch (selected on validation)" << (loo ? " per fold" : "") << ":";
      for (size_t f = 0; f < fold_count; ++f) {
        md << (f ? ", " : " ")
           << MarkdownInteger(folds->items()[f].Find("rnn_best_epoch"));
      }
      md << ".\n";
    }
  }
  if (!diverged.empty()) {
    md << "\n**Diverged and reset** (divergence resets over the test flights): ";
    for (size_t i = 0; i < diverged.size(); ++i) md << (i ? ", " : "") << diverged[i];
    md << ". The filter re-initialised after persistent gating; its figures include the "
          "restarts.\n";
  }

  md << "\nReductions are 100 (1 - RMSE_total / RMSE_total(reference)); the paper reports "
        "58.98 % against raw and 28.56 % against the oracle for its RNN-enhanced IMM-KF. "
        "NEES: mean of e^T P^-1 e over the position (3 when consistent); NIS: mean "
        "mode-weighted innovation statistic (6 when consistent); n/a for methods without a "
        "covariance. resets: divergence resets (re-initialisations after persistent gating); "
        "gated: messages every model rejected; both summed over the test flights.\n";
  md << "\nMethods:\n\n";
  for (const auto& [method, m] : summary->members()) {
    const std::string definition = MethodDefinition(method);
    md << "- " << method << ": " << (definition.empty() ? "(no definition)" : definition)
       << ".\n";
  }
  return md.str();
}

}  // namespace adsbtrack
