// `adsbtrack train` and `adsbtrack filter --method=rnn` through the binary: a small
// synthetic dataset in a temporary directory, the model file and its training record,
// determinism across runs and thread counts, the 12 sigma columns, and exit status 2 for
// bad flags, a missing dataset, a missing or bad model.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <memory>
#include <optional>
#include <fstream>
#include <string>
#include <vector>

#include "core/io/csv_table.h"
#include "core/io/json.h"
#include "core/rnn/model_file.h"
#include "tests/support/temp_dir_test.h"
#include "tests/support/text_file.h"
#include "tuning/synthetic_track.h"

namespace adsbtrack {
namespace {

namespace fs = std::filesystem;

class CliTrain : public testing::TempDirTest {
 protected:
  void WriteTrack(const std::string& name, int steps, std::uint64_t seed) {
    SyntheticTrackOptions options;
    options.steps = steps;
    options.position_seed = seed;
    options.velocity_seed = seed + 1000;
    const CartesianTrack track = MakeSyntheticTrack(options);
    std::ofstream out(Path(name));
    out.precision(17);
    out << "t,x,y,z,vx,vy,vz,tx,ty,tz,tvx,tvy,tvz\n";
    for (const CartesianSample& s : track.samples) {
      out << s.t_s;
      for (int i = 0; i < 6; ++i) out << "," << s.obs(i);
      for (int i = 0; i < 6; ++i) out << "," << s.truth(i);
      out << "\n";
    }
  }

  // 3 train, 1 val, 1 test flights of `steps` samples.
  std::string WriteDataset(int steps = 120) {
    const std::vector<std::pair<std::string, std::string>> flights = {
        {"f1.csv", "train"}, {"f2.csv", "train"}, {"f3.csv", "train"},
        {"f4.csv", "val"},   {"f5.csv", "test"}};
    std::ofstream out(Path("dataset.json"));
    out << "{\"name\": \"tiny\", \"flights\": [";
    for (size_t i = 0; i < flights.size(); ++i) {
      WriteTrack(flights[i].first, steps, 10 + 2 * i);
      out << (i ? ", " : "") << "{\"file\": \"" << flights[i].first << "\", \"split\": \""
          << flights[i].second << "\"}";
    }
    out << "]}\n";
    std::ofstream params(Path("params.json"));
    params << "{\"sigma_vw\": [0.6, 0.6, 0.4], \"sigma_jw\": [0.04, 0.04, 0.03], "
              "\"r_sigma\": [14, 14, 19, 1, 1, 1.4]}\n";
    return Path("dataset.json");
  }

  int Run(const std::string& args) {
    const std::string command = std::string(ADSBTRACK_BINARY) + " " + args + " >" +
                                Path("stdout.txt") + " 2>" + Path("stderr.txt");
    const int status = std::system(command.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }

  std::string Stderr() const { return adsbtrack::testing::ReadText(Path("stderr.txt")); }

  std::string Train(const std::string& output, const std::string& extra) {
    return "train --dataset=" + Path("dataset.json") + " --output=" + Path(output) +
           " --params=" + Path("params.json") + " --epochs=2 --hidden=16 --seed=5 " + extra;
  }

  // The model JSON without wall time and the recorded thread count.
  static std::string Comparable(const std::string& path) {
    rnn::RnnModel model = rnn::LoadModel(path);
    model.training.Set("seconds", Json(0.0));
    model.training.Set("threads", Json(0));
    return rnn::ModelToJson(model).Dump();
  }

};

TEST_F(CliTrain, TrainsWritesTheRecordAndFiltersWithSigmaColumns) {
  WriteDataset();
  ASSERT_EQ(Run(Train("model.json", "--threads=2")), 0) << Stderr();
  EXPECT_NE(Stderr().find("epoch 2/2"), std::string::npos) << Stderr();
  // One line per epoch with a whole-second ETA; the last one has nothing left.
  EXPECT_NE(Stderr().find(" s, ETA 0 s"), std::string::npos) << Stderr();
  const rnn::RnnModel model = rnn::LoadModel(Path("model.json"));
  EXPECT_EQ(model.weights.shape.hidden, 16);
  EXPECT_EQ(model.window, 3);
  EXPECT_FALSE(model.git_revision.empty());
  const Json& training = model.training;
  for (const char* key : {"dataset", "train_flights", "val_flights", "epochs", "lr", "l1", "seed",
                          "per_epoch", "best_epoch", "seconds", "features", "imm_settings"}) {
    EXPECT_NE(training.Find(key), nullptr) << key;
  }
  EXPECT_EQ(training.Find("train_flights")->size(), 3u);
  EXPECT_EQ(training.Find("per_epoch")->size(), 3u);  // epoch 0 (untrained) and 1, 2
  EXPECT_EQ(training.Find("seed")->number(), 5.0);
  // The base sigmas are the --params sigmas.
  EXPECT_DOUBLE_EQ(model.sigma_mapping.base_sigma(0), 0.6);
  EXPECT_DOUBLE_EQ(model.sigma_mapping.base_sigma(8), 19.0);

  ASSERT_EQ(Run("filter --method=rnn --model=" + Path("model.json") + " --input=" +
                Path("f5.csv") + " --output=" + Path("est.csv") + " --metrics=" +
                Path("metrics.json")),
            0)
      << Stderr();
  std::unique_ptr<CsvTable> table = CsvTable::Open(Path("est.csv"));
  for (const char* column : {"sigma_vw_x", "sigma_jw_z", "r_sigma_x_m", "r_sigma_vz_mps"}) {
    ASSERT_GE(table->Column(column), 0) << column;
  }
  // The first window runs on the empirical sigmas; later ones on the network's.
  const int r_z = table->Column("r_sigma_z_m");
  CsvRecord record;
  std::vector<double> r_z_m;
  while (table->Next(&record)) {
    std::string why;
    const std::optional<double> value = ParseFiniteDouble(record.fields[r_z], &why);
    ASSERT_TRUE(value.has_value()) << why;
    r_z_m.push_back(*value);
  }
  ASSERT_EQ(r_z_m.size(), 120u);
  for (size_t k = 0; k < 3; ++k) EXPECT_DOUBLE_EQ(r_z_m[k], 19.0) << k;
  EXPECT_NE(r_z_m[3], 19.0);
  const Json metrics = Json::ParseFile(Path("metrics.json"));
  EXPECT_EQ(metrics.Find("method")->string(), "rnn");
  EXPECT_GT(metrics.Find("rmse_total_m")->number(), 0.0);
}

TEST_F(CliTrain, DeterministicForASeedAndIndependentOfThreads) {
  WriteDataset(90);
  ASSERT_EQ(Run(Train("a.json", "--threads=2")), 0) << Stderr();
  ASSERT_EQ(Run(Train("b.json", "--threads=2")), 0) << Stderr();
  ASSERT_EQ(Run(Train("c.json", "--threads=1")), 0) << Stderr();
  ASSERT_EQ(Run(Train("d.json", "--threads=2 --seed=6")), 0) << Stderr();
  EXPECT_EQ(Comparable(Path("a.json")), Comparable(Path("b.json")));
  EXPECT_EQ(Comparable(Path("a.json")), Comparable(Path("c.json")));
  EXPECT_NE(Comparable(Path("a.json")), Comparable(Path("d.json")));
}

// --output=- writes the model file to standard output; it loads as the file would.
TEST_F(CliTrain, OutputDashWritesTheModelToStandardOutput) {
  WriteDataset(60);
  ASSERT_EQ(Run("train --dataset=" + Path("dataset.json") + " --output=- --params=" +
                Path("params.json") + " --epochs=1 --hidden=8 --seed=5"),
            0)
      << Stderr();
  const rnn::RnnModel model = rnn::LoadModel(Path("stdout.txt"));
  EXPECT_EQ(model.weights.shape.hidden, 8);
  EXPECT_FALSE(fs::exists("-"));
}

TEST_F(CliTrain, WithoutParamsFitsTheEmpiricalParametersOnTheTrainSplit) {
  WriteDataset(90);
  ASSERT_EQ(Run("train --dataset=" + Path("dataset.json") + " --output=" + Path("m.json") +
                " --epochs=1 --hidden=8 --max_iterations=5 --polish_iterations=5 --kicks=1"),
            0)
      << Stderr();
  const rnn::RnnModel model = rnn::LoadModel(Path("m.json"));
  EXPECT_TRUE(model.training.Find("empirical_params")->is_string());
  EXPECT_NE(model.sigma_mapping.base_sigma(6), 10.0);  // not the defaults
}

TEST_F(CliTrain, BadFlagsAndMissingInputsExitTwo) {
  const std::string dataset = WriteDataset(30);
  const std::string base = "train --dataset=" + dataset + " --output=" + Path("m.json");
  EXPECT_EQ(Run("train --output=" + Path("m.json")), 2);
  EXPECT_NE(Stderr().find("--dataset"), std::string::npos);
  EXPECT_EQ(Run("train --dataset=" + dataset), 2);
  EXPECT_EQ(Run(base + " --epochs=0"), 2);
  EXPECT_EQ(Run(base + " --lr=-1"), 2);
  EXPECT_EQ(Run(base + " --l1=-1"), 2);
  EXPECT_EQ(Run(base + " --threads=0"), 2);
  EXPECT_EQ(Run(base + " --max_iterations=0"), 2);
  EXPECT_EQ(Run(base + " --features=bogus"), 2);
  EXPECT_EQ(Run(base + " --bogus_flag=1"), 2);
  EXPECT_EQ(Run("train --dataset=" + Path("missing.json") + " --output=" + Path("m.json")), 2);
  {
    std::ofstream out(Path("no_train.json"));
    out << "{\"name\": \"x\", \"flights\": [{\"file\": \"f4.csv\", \"split\": \"val\"}]}\n";
  }
  EXPECT_EQ(Run("train --dataset=" + Path("no_train.json") + " --output=" + Path("m.json")), 2);
  EXPECT_NE(Stderr().find("train"), std::string::npos);
  EXPECT_FALSE(fs::exists(Path("m.json")));
}

TEST_F(CliTrain, EveryFeatureSetAndMiniBatchesTrainAndFilter) {
  WriteDataset(90);
  ASSERT_EQ(Run(Train("all.json", "--features=speed+dt+mu+nis+innov+paper --batch_flights=2")),
            0)
      << Stderr();
  EXPECT_NE(Stderr().find("training steps/s"), std::string::npos) << Stderr();
  const rnn::RnnModel model = rnn::LoadModel(Path("all.json"));
  EXPECT_EQ(model.training.Find("features")->string(), "paper+innov+nis+mu+dt+speed");
  EXPECT_EQ(model.training.Find("batch_flights")->number(), 2.0);
  EXPECT_EQ(model.weights.shape.input_dim, 17);
  EXPECT_EQ(model.normalisation.mean.size(), 17);
  ASSERT_EQ(Run("filter --method=rnn --model=" + Path("all.json") + " --input=" + Path("f5.csv") +
                " --output=" + Path("est.csv") + " --metrics=" + Path("metrics.json")),
            0)
      << Stderr();
  EXPECT_GT(Json::ParseFile(Path("metrics.json")).Find("rmse_total_m")->number(), 0.0);
  const std::string base = "train --dataset=" + Path("dataset.json") + " --output=" +
                           Path("m.json") + " --params=" + Path("params.json");
  EXPECT_EQ(Run(base + " --features=paper+paper"), 2);
  EXPECT_NE(Stderr().find("twice"), std::string::npos) << Stderr();
  EXPECT_EQ(Run(base + " --features=paper+range"), 2);
  EXPECT_EQ(Run(base + " --batch_flights=-1"), 2);
  EXPECT_FALSE(fs::exists(Path("m.json")));
}

// A track-centred model starts every track on `filter`'s default estimate: `filter` gives it
// the default's estimated noise, reported the same in the metrics.
TEST_F(CliTrain, ATrackCentredModelStartsOnTheDefaultsEstimate) {
  WriteDataset(600);
  ASSERT_EQ(Run("train --dataset=" + Path("dataset.json") + " --output=" + Path("t.json") +
                " --sigma_base=track --epochs=1 --hidden=8 --seed=5"),
            0)
      << Stderr();
  ASSERT_EQ(Run("filter --method=rnn --model=" + Path("t.json") + " --input=" + Path("f5.csv") +
                " --output=" + Path("est.csv") + " --metrics=" + Path("rnn.json")),
            0)
      << Stderr();
  ASSERT_EQ(Run("filter --input=" + Path("f5.csv") + " --output=" + Path("default.csv") +
                " --metrics=" + Path("default.json")),
            0)
      << Stderr();
  const Json rnn_noise = *Json::ParseFile(Path("rnn.json")).Find("estimated_noise");
  const Json default_noise = *Json::ParseFile(Path("default.json")).Find("estimated_noise");
  EXPECT_EQ(rnn_noise.Dump(), default_noise.Dump());
}

// --sigma_base=track: no joint fit, the model records its base, `filter` starts every track
// on the track's own noise estimate (the first window's sigmas are the default filter's), and
// the live tracker, which has no whole track, refuses the model and writes nothing.
TEST_F(CliTrain, ATrackCentredModelStartsOnTheTracksEstimateAndLiveRefusesIt) {
  WriteDataset(120);
  ASSERT_EQ(Run("train --dataset=" + Path("dataset.json") + " --output=" + Path("track.json") +
                " --sigma_base=track --epochs=1 --hidden=16 --seed=5"),
            0)
      << Stderr();
  EXPECT_EQ(Stderr().find("joint fit"), std::string::npos) << Stderr();
  const rnn::RnnModel model = rnn::LoadModel(Path("track.json"));
  EXPECT_EQ(model.training.Find("sigma_base")->string(), "track");
  ASSERT_EQ(Run("filter --method=rnn --model=" + Path("track.json") + " --input=" +
                Path("f5.csv") + " --output=" + Path("est.csv") + " --metrics=" +
                Path("rnn.json")),
            0)
      << Stderr();
  ASSERT_EQ(Run("filter --input=" + Path("f5.csv") + " --output=" + Path("default.csv") +
                " --metrics=" + Path("default.json")),
            0)
      << Stderr();
  const Json rnn_metrics = Json::ParseFile(Path("rnn.json"));
  const Json default_metrics = Json::ParseFile(Path("default.json"));
  ASSERT_NE(rnn_metrics.Find("estimated_noise"), nullptr);
  EXPECT_EQ(rnn_metrics.Find("estimated_noise")->Dump(),
            default_metrics.Find("estimated_noise")->Dump());
  const Json& r_sigma = *rnn_metrics.Find("estimated_noise")->items().at(0).Find("r_sigma");
  std::unique_ptr<CsvTable> table = CsvTable::Open(Path("est.csv"));
  const int r_x = table->Column("r_sigma_x_m");
  ASSERT_GE(r_x, 0);
  CsvRecord record;
  std::vector<double> r_x_m;
  while (table->Next(&record)) r_x_m.push_back(std::stod(std::string(record.fields[r_x])));
  ASSERT_EQ(r_x_m.size(), 120u);
  const double estimate_x_m = r_sigma.items().at(0).number();
  for (size_t k = 0; k < 3; ++k) EXPECT_NEAR(r_x_m[k], estimate_x_m, 1e-5 * estimate_x_m) << k;
  EXPECT_NE(r_x_m[3], r_x_m[0]);  // then the network's factors on it

  EXPECT_EQ(Run("track --method=rnn --model=" + Path("track.json") + " --output=" +
                Path("live.csv") + " <" + Path("f5.csv")),
            2);
  EXPECT_NE(Stderr().find("training.sigma_base"), std::string::npos) << Stderr();
  EXPECT_FALSE(fs::exists(Path("live.csv")));
  EXPECT_EQ(Run("train --dataset=" + Path("dataset.json") + " --output=" + Path("m.json") +
                " --sigma_base=both"),
            2);
  EXPECT_NE(Stderr().find("--sigma_base"), std::string::npos) << Stderr();
}

TEST_F(CliTrain, FilterRnnNeedsAValidModel) {
  WriteDataset(30);
  const std::string filter =
      "filter --method=rnn --input=" + Path("f5.csv") + " --output=" + Path("est.csv");
  EXPECT_EQ(Run(filter), 2);
  EXPECT_NE(Stderr().find("--model"), std::string::npos);
  {
    std::ofstream out(Path("bad_model.json"));
    out << "{\"format\": \"adsbtrack-rnn\", \"version\": 1}\n";
  }
  EXPECT_EQ(Run(filter + " --model=" + Path("bad_model.json")), 2);
  EXPECT_NE(Stderr().find("bad_model.json"), std::string::npos) << Stderr();
  EXPECT_EQ(Run(filter + " --model=" + Path("absent.json")), 2);
  EXPECT_FALSE(fs::exists(Path("est.csv")));
}

}  // namespace
}  // namespace adsbtrack
