// results.md (bench/harness/harness.h, ResultsMarkdown) explains itself: the dataset with
// its flight count, the protocol, the number of test flights, --quick, every seed named for
// what it seeds, the consistency and event columns, the flags for an untrained RNN and a
// diverged filter, and one definition line per method.
#include <gtest/gtest.h>

#include <string>

#include "bench/harness/harness.h"
#include "bench/harness/methods.h"
#include "core/io/json.h"

namespace adsbtrack {
namespace {

// A bench document as RunBenchmark writes it, cut down to what the table reads: one test
// flight, methods raw, empirical and rnn.
Json Results(int rnn_best_epoch, int empirical_resets, bool quick = false) {
  return Json::Parse(R"({
    "protocol": "paper", "quick": )" + std::string(quick ? "true" : "false") + R"(,
    "seed": 7, "rnn_epochs": 15, "git_revision": "abc123",
    "dataset": "data/uav10/dataset.json", "dataset_name": "uav10", "dataset_flights": 10,
    "dataset_splits": {"train": 7, "val": 2, "test": 1},
    "dataset_generator": {"command": "adsbtrack simulate", "seed": 2024, "count": 10,
                          "preset": "paper"},
    "seeds": {"simulation": 2024, "rnn_weights": 7},
    "methods": ["raw", "empirical", "rnn"],
    "flights": [{"name": "flight10", "split": "test", "methods": {
      "raw": {"events": {"divergence_resets": 0, "gated_messages": 0}},
      "empirical": {"events": {"divergence_resets": )" + std::to_string(empirical_resets) + R"(,
                               "gated_messages": 5}},
      "rnn": {"events": {"divergence_resets": 0, "gated_messages": 3}}}}],
    "folds": [{"rnn_best_epoch": )" + std::to_string(rnn_best_epoch) + R"(}],
    "summary": {
      "raw": {"rmse_x_m": 21.6, "rmse_y_m": 22.6, "rmse_z_m": 11.0, "rmse_total_m": 19.2,
              "mae_3d_m": 27.3, "nees_mean": null, "nis_mean": null,
              "reduction_vs_raw_pct": 0, "reduction_vs_oracle_pct": -400},
      "empirical": {"rmse_x_m": 3.9, "rmse_y_m": 4.6, "rmse_z_m": 2.8, "rmse_total_m": 3.87,
                    "mae_3d_m": 5.3, "nees_mean": 1.4534, "nis_mean": 2.9385,
                    "reduction_vs_raw_pct": 79.8, "reduction_vs_oracle_pct": -7.9},
      "rnn": {"rmse_x_m": 3.9, "rmse_y_m": 4.5, "rmse_z_m": 2.7, "rmse_total_m": 3.80,
              "mae_3d_m": 5.1, "nees_mean": 1.2, "nis_mean": 2.5,
              "reduction_vs_raw_pct": 80.2, "reduction_vs_oracle_pct": -5.7}}})",
                     "results.json");
}

bool Has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(ResultsMarkdown, StatesTheDatasetProtocolTestCountAndQuick) {
  const std::string md = ResultsMarkdown(Results(4, 0));
  EXPECT_TRUE(Has(md, "`data/uav10/dataset.json`, 10 flights (7 train, 2 val, 1 test"))
      << md;
  EXPECT_TRUE(Has(md, "Protocol: paper")) << md;
  EXPECT_TRUE(Has(md, "1 test flight scored")) << md;
  EXPECT_TRUE(Has(md, "full (not --quick)")) << md;
  EXPECT_TRUE(Has(ResultsMarkdown(Results(4, 0, true)), "Run: --quick"));
}

TEST(ResultsMarkdown, NamesEachSeedForWhatItSeeds) {
  const std::string md = ResultsMarkdown(Results(4, 0));
  EXPECT_TRUE(Has(md, "simulation 2024 (dataset.json's generator")) << md;
  EXPECT_TRUE(Has(md, "RNN weights 7 (bench --seed")) << md;
  EXPECT_FALSE(Has(md, "seed 2024,")) << md;  // the old footer's unnamed seed
}

TEST(ResultsMarkdown, HasConsistencyAndEventColumns) {
  const std::string md = ResultsMarkdown(Results(4, 0));
  EXPECT_TRUE(Has(md, "| NEES | NIS | resets | gated |")) << md;
  EXPECT_TRUE(Has(md, "| 5.30 | 1.45 | 2.94 | 0 | 5 |")) << md;
  EXPECT_TRUE(Has(md, "| 27.30 | n/a | n/a | 0 | 0 |")) << md;  // raw has no covariance
}

TEST(ResultsMarkdown, FlagsAnUntrainedRnnOnly) {
  EXPECT_TRUE(Has(ResultsMarkdown(Results(0, 0)), "**Untrained RNN**"));
  const std::string trained = ResultsMarkdown(Results(4, 0));
  EXPECT_FALSE(Has(trained, "Untrained")) << trained;
  EXPECT_TRUE(Has(trained, "RNN best epoch (selected on validation): 4.")) << trained;
}

TEST(ResultsMarkdown, FlagsAMethodThatDivergedAndWasReset) {
  const std::string md = ResultsMarkdown(Results(4, 2));
  EXPECT_TRUE(Has(md, "**Diverged and reset**")) << md;
  EXPECT_TRUE(Has(md, "empirical (2)")) << md;
  EXPECT_TRUE(Has(md, "| 2 (!) | 5 |")) << md;
  EXPECT_FALSE(Has(ResultsMarkdown(Results(4, 0)), "Diverged"));
}

TEST(ResultsMarkdown, DefinesEveryMethodOnOneLine) {
  const std::string md = ResultsMarkdown(Results(4, 0));
  for (const char* method : {"raw", "empirical", "rnn"}) {
    EXPECT_TRUE(Has(md, "- " + std::string(method) + ": " + MethodDefinition(method) + ".\n"))
        << method << "\n" << md;
  }
}

TEST(MethodDefinition, EveryBenchAndStudyMethodHasOne) {
  for (const char* method :
       {"raw", "kf6d", "cv", "empirical", "oracle", "oracle-tv", "adaptive", "rnn"}) {
    EXPECT_FALSE(MethodDefinition(method).empty()) << method;
  }
  EXPECT_TRUE(MethodDefinition("no-such-method").empty());
}

}  // namespace
}  // namespace adsbtrack
