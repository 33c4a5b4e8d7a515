// `adsbtrack study` through the binary: a small quick study, its resumption, the merge's
// independence of the task order, and refused options.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "core/io/json.h"
#include "tests/support/temp_dir_test.h"
#include "tests/support/text_file.h"

namespace {

namespace fs = std::filesystem;

using adsbtrack::testing::ReadText;

// Every file under `dir` except the merge's outputs, with its modification time.
std::map<std::string, fs::file_time_type> TaskFiles(const fs::path& dir) {
  std::map<std::string, fs::file_time_type> files;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    if (!entry.is_regular_file()) continue;
    const std::string name = entry.path().filename().string();
    if (name == "study.json" || name == "study.md" || name == "study-times.json" ||
        entry.path().extension() == ".png") {
      continue;
    }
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
    if (err != nullptr) *err = ReadText(err_path);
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
  const std::string merged = ReadText(out / "study.json");
  EXPECT_NE(ReadText(out / "study.md").find("| rnn |"), std::string::npos);
  // One definition line per method.
  EXPECT_NE(ReadText(out / "study.md").find("\n- oracle-tv: IMM-KF, the simulator's true"),
            std::string::npos);

  // A second run finds every task done: nothing is rewritten, the merge is the same.
  const auto before = TaskFiles(out);
  ASSERT_EQ(Run(SmallArgs(), &err), 0) << err;
  EXPECT_EQ(TaskFiles(out), before);
  EXPECT_EQ(ReadText(out / "study.json"), merged);

  // study.json holds no wall times; study-times.json has every task's.
  EXPECT_EQ(ResultsOnly(out / "study.json"), merged);
  const adsbtrack::Json times = adsbtrack::Json::ParseFile((out / "study-times.json").string());
  EXPECT_EQ(times.Find("tasks")->members().size(), 3u + 2u * (3u + 3u));  // oracles; per size
  EXPECT_GT(times.Find("task_seconds")->number(), 0.0);

  // Tasks redone in another order (a size-dependent flight task, then a size-independent
  // one, each from scratch, the second on its own with --task) give the same bytes.
  fs::remove(out / "regime-1" / "n3" / "test" / "flight02.json");
  fs::remove(out / "regime-1" / "test" / "flight03.json");
  fs::remove(out / "study.json");
  ASSERT_EQ(Run(SmallArgs() + " --task=regime-1/test/flight03.json", &err), 0) << err;
  EXPECT_FALSE(fs::exists(out / "study.json"));
  ASSERT_EQ(Run(SmallArgs(), &err), 0) << err;
  EXPECT_EQ(ReadText(out / "study.json"), merged);
}

TEST_F(StudyCli, ListsItsTasksEachAfterThoseItReads) {
  std::string err;
  ASSERT_EQ(Run(SmallArgs() + " --list_tasks", &err), 0) << err;
  const adsbtrack::Json listing =
      adsbtrack::Json::Parse(ReadText(dir_ / "stdout.txt"), "stdout");
  const std::vector<adsbtrack::Json>& tasks = listing.Find("tasks")->items();
  // 3 simulated sets, 3 oracles, and per size (2, then 3) two fits, a training and 3 scorings.
  ASSERT_EQ(tasks.size(), 3u + 3u + 2u * 6u);
  std::map<std::string, size_t> position;
  for (size_t i = 0; i < tasks.size(); ++i) {
    const std::string id = tasks[i].Find("id")->string();
    EXPECT_TRUE(position.emplace(id, i).second) << "twice: " << id;
    EXPECT_FALSE(tasks[i].Find("done")->boolean());
    for (const adsbtrack::Json& before : tasks[i].Find("after")->items()) {
      ASSERT_TRUE(position.count(before.string())) << id << " reads a later task";
    }
  }
  EXPECT_EQ(tasks[0].Find("id")->string(), "regime-1/data/test/dataset.json");
  EXPECT_EQ(tasks[6].Find("id")->string(), "regime-1/n2/fit.json");
  // The second size's fit starts from the first's.
  const adsbtrack::Json& n3_fit = tasks[12];
  EXPECT_EQ(n3_fit.Find("id")->string(), "regime-1/n3/fit.json");
  EXPECT_EQ(n3_fit.Find("after")->items()[1].string(), "regime-1/n2/fit.json");
  // Listing ran nothing but the options' record.
  EXPECT_TRUE(fs::exists(dir_ / "study" / "study-config.json"));
  EXPECT_FALSE(fs::exists(dir_ / "study" / "regime-1"));
}

TEST_F(StudyCli, RunsOneTaskOnlyOnceItsInputsAreDone) {
  std::string err;
  const std::string oracle = " --task=regime-1/test/flight01.json";
  EXPECT_EQ(Run(SmallArgs() + oracle, &err), 2);
  EXPECT_NE(err.find("reads regime-1/data/test/dataset.json, which is not done"),
            std::string::npos) << err;
  EXPECT_EQ(Run(SmallArgs() + " --task=regime-1/n9/fit.json", &err), 2);
  EXPECT_NE(err.find("is not a task of this study"), std::string::npos) << err;
  ASSERT_EQ(Run(SmallArgs() + " --task=regime-1/data/test/dataset.json", &err), 0) << err;
  EXPECT_TRUE(fs::exists(dir_ / "study" / "regime-1" / "data" / "test" / "flight03.csv"));
  EXPECT_FALSE(fs::exists(dir_ / "study" / "regime-1" / "data" / "val"));
  ASSERT_EQ(Run(SmallArgs() + " --list_tasks", &err), 0) << err;
  const adsbtrack::Json listing =
      adsbtrack::Json::Parse(ReadText(dir_ / "stdout.txt"), "stdout");
  EXPECT_TRUE(listing.Find("tasks")->items()[0].Find("done")->boolean());
  EXPECT_FALSE(listing.Find("tasks")->items()[1].Find("done")->boolean());
  // The merge refuses the incomplete set and names what is missing.
  EXPECT_EQ(Run(SmallArgs() + " --merge_only", &err), 2);
  EXPECT_NE(err.find("17 task outputs are missing"), std::string::npos) << err;
  EXPECT_NE(err.find("regime-1/data/val/dataset.json"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(dir_ / "study" / "study.json"));
  EXPECT_EQ(Run(SmallArgs() + " --merge_only --list_tasks", &err), 2);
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

// A broad training distribution with a shifted test set: the test set's simulation task
// writes single-class flights with their class recorded; an unknown preset is refused with
// the names it could be.
TEST_F(StudyCli, SimulatesTheTrafficPresetsItIsGiven) {
  std::string err;
  const std::string args = SmallArgs() + " --preset=broad --test_preset=airliner";
  ASSERT_EQ(Run(args + " --task=regime-1/data/test/dataset.json", &err), 0) << err;
  const adsbtrack::Json manifest = adsbtrack::Json::ParseFile(
      (dir_ / "study" / "regime-1" / "data" / "test" / "dataset.json").string());
  EXPECT_EQ(manifest.Find("generator")->Find("preset")->string(), "airliner");
  ASSERT_EQ(manifest.Find("flights")->size(), 3u);
  for (const adsbtrack::Json& flight : manifest.Find("flights")->items()) {
    EXPECT_EQ(flight.Find("aircraft_class")->string(), "airliner");
  }
  EXPECT_EQ(Run(SmallArgs() + " --test_preset=glider --list_tasks", &err), 2);
  EXPECT_NE(err.find("paper | harsh | light | airliner | broad, not 'glider'"),
            std::string::npos)
      << err;
}

// `object` without its member `key`.
adsbtrack::Json Without(const adsbtrack::Json& object, const std::string& key) {
  adsbtrack::Json out = adsbtrack::Json::Object();
  for (const auto& [name, value] : object.members()) {
    if (name != key) out.Set(name, value);
  }
  return out;
}

bool HasTemporaries(const fs::path& dir) {
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    if (entry.path().filename().string().find(".tmp.") != std::string::npos) return true;
  }
  return false;
}

// A merge reads and checks every task output (its keys, ranges, types and method set)
// before it writes anything: a bad one is exit status 2 naming its file, line and field,
// and study.json, study-times.json and study.md stay as they were.
TEST_F(StudyCli, MergeChecksEveryTaskOutputBeforeWritingAnything) {
  const std::string args = "--out=" + (dir_ / "study").string() +
                           " --quick --test_count=2 --val_count=1 --train_sizes=1 --epochs=1 "
                           "--bootstrap_resamples=100";
  std::string err;
  ASSERT_EQ(Run(args, &err), 0) << err;
  const fs::path out = dir_ / "study";
  const std::vector<std::string> merged = {"study.json", "study-times.json", "study.md"};
  std::map<std::string, std::string> before;
  for (const std::string& name : merged) before[name] = ReadText(out / name);
  const fs::path task = out / "regime-1" / "n1" / "test" / "flight01.json";
  const std::string original = ReadText(task);
  const adsbtrack::Json document = adsbtrack::Json::Parse(original, task.string());
  const adsbtrack::Json& methods = *document.Find("methods");
  auto with_methods = [&](const adsbtrack::Json& changed) {
    adsbtrack::Json edited = document;
    edited.Set("methods", changed);
    return edited.Dump();
  };
  auto with_empirical_total = [&](const adsbtrack::Json& total) {
    adsbtrack::Json changed = methods;
    changed["empirical"].Set("rmse_total_m", total);
    return with_methods(changed);
  };
  adsbtrack::Json unknown = methods;
  unknown.Set("unknown", *methods.Find("cv"));
  const std::vector<std::pair<std::string, std::string>> cases = {
      {with_methods(Without(methods, "rnn")), ": methods.rnn: missing"},
      {with_empirical_total(adsbtrack::Json(-1e6)),
       ": methods.empirical.rmse_total_m: expected a finite number >= 0, got -1000000"},
      {with_methods(unknown),
       ": methods.unknown: unknown key (expected empirical, cv, adaptive, rnn)"},
      {with_empirical_total(adsbtrack::Json("4.2")),
       ": methods.empirical.rmse_total_m: expected a finite number >= 0, got \"4.2\""},
      {Without(document, "flight").Dump(), ": flight: missing"},
  };
  for (const auto& [text, message] : cases) {
    std::ofstream(task, std::ios::trunc) << text;
    EXPECT_EQ(Run(args + " --merge_only", &err), 2) << message;
    const size_t at = err.find(task.string() + ":");
    EXPECT_NE(at, std::string::npos) << err;
    EXPECT_NE(err.find(message, at), std::string::npos) << err;
    for (const std::string& name : merged) EXPECT_EQ(ReadText(out / name), before[name]) << name;
    EXPECT_FALSE(HasTemporaries(out));
  }
  // Mended, the merge gives the same bytes.
  std::ofstream(task, std::ios::trunc) << original;
  ASSERT_EQ(Run(args + " --merge_only", &err), 0) << err;
  for (const std::string& name : merged) EXPECT_EQ(ReadText(out / name), before[name]) << name;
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
