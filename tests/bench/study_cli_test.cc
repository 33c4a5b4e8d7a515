// `adsbtrack study` through the binary: a small quick study, its resumption, the merge's
// independence of the task order, and refused options.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "core/io/json.h"
#include "tests/support/temp_dir_test.h"

namespace {

namespace fs = std::filesystem;

std::string ReadFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

// Every file under `dir` except the merge's outputs, with its modification time.
std::map<std::string, fs::file_time_type> TaskFiles(const fs::path& dir) {
  std::map<std::string, fs::file_time_type> files;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    if (!entry.is_regular_file()) continue;
    const std::string name = entry.path().filename().string();
    if (name == "study.json" || name == "study.md" || entry.path().extension() == ".png") continue;
    files[fs::relative(entry.path(), dir).string()] = entry.last_write_time();
  }
  return files;
}

bool IsTiming(const std::string& key) {
  const std::string suffix = "time_s";
  return key == "seconds" || key == "task_seconds" ||
         (key.size() >= suffix.size() && key.compare(key.size() - suffix.size(), suffix.size(),
                                                     suffix) == 0);
}

// `json` without its wall-time fields (a recomputed task takes another time).
adsbtrack::Json WithoutTimes(const adsbtrack::Json& json) {
  if (json.is_object()) {
    adsbtrack::Json out = adsbtrack::Json::Object();
    for (const auto& [key, value] : json.members()) {
      if (!IsTiming(key)) out.Set(key, WithoutTimes(value));
    }
    return out;
  }
  if (json.is_array()) {
    adsbtrack::Json out = adsbtrack::Json::Array();
    for (const adsbtrack::Json& item : json.items()) out.Append(WithoutTimes(item));
    return out;
  }
  return json;
}

std::string ResultsOnly(const fs::path& study_json) {
  return WithoutTimes(adsbtrack::Json::ParseFile(study_json.string())).Dump();
}

class StudyCli : public adsbtrack::testing::TempDirTest {
 protected:
  int Run(const std::string& args, std::string* err = nullptr) {
    const std::string err_path = (dir_ / "stderr.txt").string();
    const std::string command = std::string(ADSBTRACK_BINARY) + " study " + args + " >" +
                                (dir_ / "stdout.txt").string() + " 2>" + err_path;
    const int status = std::system(command.c_str());
    if (err != nullptr) *err = ReadFile(err_path);
    return WEXITSTATUS(status);
  }
  // The smallest study with every task kind: 3 test flights, 1 validation flight, training
  // sets of 2 and 3 flights, one regime, one epoch.
  std::string SmallArgs() const {
    return "--out=" + (dir_ / "study").string() +
           " --quick --test_count=3 --val_count=1 --train_sizes=3,2 --epochs=1 "
           "--bootstrap_resamples=500";
  }
};

TEST_F(StudyCli, RunsResumesAndRecomputesTheSameResults) {
  std::string err;
  ASSERT_EQ(Run(SmallArgs(), &err), 0) << err;
  const fs::path out = dir_ / "study";
  const adsbtrack::Json study = adsbtrack::Json::ParseFile((out / "study.json").string());
  ASSERT_EQ(study.Find("regimes")->items().size(), 1u);
  const adsbtrack::Json& regime = study.Find("regimes")->items()[0];
  EXPECT_EQ(regime.Find("flights")->items().size(), 3u);
  const std::vector<adsbtrack::Json>& sizes = regime.Find("sizes")->items();
  ASSERT_EQ(sizes.size(), 2u);
  EXPECT_EQ(sizes[0].Find("train_flights")->number(), 2.0);  // sorted
  for (const adsbtrack::Json& size : sizes) {
    for (const char* method : {"raw", "kf6d", "cv", "empirical", "adaptive", "rnn", "oracle",
                               "oracle-tv"}) {
      const adsbtrack::Json* m = size.Find("summary")->Find(method);
      ASSERT_NE(m, nullptr) << method;
      const adsbtrack::Json& vs_oracle = *m->Find("minus_oracle");
      EXPECT_LE(vs_oracle.Find("ci95_lo_m")->number(), vs_oracle.Find("mean_m")->number());
      EXPECT_GE(vs_oracle.Find("ci95_hi_m")->number(), vs_oracle.Find("mean_m")->number());
    }
    // The filters beat raw ADS-B on these flights by far.
    EXPECT_LT(size.Find("summary")->Find("empirical")->Find("rmse_total_mean_m")->number(),
              size.Find("summary")->Find("raw")->Find("rmse_total_mean_m")->number());
  }
  EXPECT_TRUE(fs::exists(out / "study.md"));
  EXPECT_TRUE(fs::exists(out / "learning_curve_x1.png"));
  EXPECT_TRUE(fs::exists(out / "paired_differences_x1.png"));
  const std::string merged = ReadFile(out / "study.json");
  EXPECT_NE(ReadFile(out / "study.md").find("| rnn |"), std::string::npos);
  // One definition line per method.
  EXPECT_NE(ReadFile(out / "study.md").find("\n- oracle-tv: IMM-KF, the simulator's true"),
            std::string::npos);

  // A second run finds every task done: nothing is rewritten, the merge is the same.
  const auto before = TaskFiles(out);
  ASSERT_EQ(Run(SmallArgs(), &err), 0) << err;
  EXPECT_EQ(TaskFiles(out), before);
  EXPECT_EQ(ReadFile(out / "study.json"), merged);

  // Tasks redone in another order (a size-dependent flight task, then a size-independent
  // one, each from scratch) give the same results (their wall times aside).
  const std::string results = ResultsOnly(out / "study.json");
  fs::remove(out / "regime-1" / "n3" / "test" / "flight02.json");
  fs::remove(out / "regime-1" / "test" / "flight03.json");
  fs::remove(out / "study.json");
  ASSERT_EQ(Run(SmallArgs(), &err), 0) << err;
  EXPECT_EQ(ResultsOnly(out / "study.json"), results);
}

TEST_F(StudyCli, RefusesToResumeWithOtherOptions) {
  const fs::path out = dir_ / "study";
  fs::create_directories(out);
  std::ofstream(out / "study-config.json") << "{\"seed\": 5}";
  std::string err;
  EXPECT_EQ(Run(SmallArgs(), &err), 2);
  EXPECT_NE(err.find("other options"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(out / "regime-1"));
}

TEST_F(StudyCli, RefusesATestSeedThatIsATrainingOrValidationSeed) {
  std::string err;
  EXPECT_EQ(Run(SmallArgs() + " --seed=7 --test_seed=8", &err), 2);
  EXPECT_NE(err.find("--test_seed must differ"), std::string::npos) << err;
  EXPECT_EQ(Run(SmallArgs() + " --train_sizes=3,x", &err), 2);
  EXPECT_NE(err.find("--train_sizes: 'x' is not a number"), std::string::npos) << err;
  EXPECT_EQ(Run(SmallArgs() + " --noise_scales=0", &err), 2);
  EXPECT_FALSE(fs::exists(dir_ / "study" / "study.json"));
}

}  // namespace
