// The RNN model file: bit-exact round trip and one clear InputError per kind of bad file.
#include "core/rnn/model_file.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <random>
#include <string>

#include "core/util/errors.h"
#include "tests/support/text_file.h"

namespace adsbtrack::rnn {
namespace {

RnnModel MakeModel(int hidden, int fc, std::uint64_t seed) {
  NetworkShape shape;
  shape.hidden = hidden;
  shape.fc = fc;
  RnnModel model;
  model.weights = InitialiseWeights(shape, seed);
  // Values with all 17 digits, also a tiny exponent and the largest magnitude a model takes.
  Eigen::VectorXd theta = PackParameters(model.weights);
  std::mt19937_64 rng(seed + 1);
  std::normal_distribution<double> normal(0.0, 1.0);
  for (Eigen::Index i = 0; i < theta.size(); ++i) theta(i) = normal(rng) * std::pow(10.0, static_cast<double>(i % 7) - 3.0);
  theta(0) = 5e-324;
  theta(1) = -999999999.99999988;
  UnpackParameters(theta, &model.weights);
  model.window = 3;
  model.normalisation.mean = Eigen::VectorXd::LinSpaced(6, -1.0 / 3.0, 2.0 / 7.0);
  model.normalisation.std = Eigen::VectorXd::LinSpaced(6, 0.1, 7.3);
  for (int i = 0; i < kNumOutputs; ++i) model.sigma_mapping.base_sigma(i) = 0.1 * (i + 1) / 3.0;
  model.sigma_mapping.log_range(5) = std::log(4.0);
  model.training.Set("epochs", 15);
  model.training.Set("lr", 1e-3);
  model.training.Set("losses", Json::ArrayOf(std::vector<double>{3.25, 2.5, 1.0 / 3.0}));
  model.git_revision = "0123456789ab";
  return model;
}

std::string TempPath(const std::string& name) {
  return ::testing::TempDir() + "rnn_model_test_" + std::to_string(::getpid()) + "_" + name;
}

using adsbtrack::testing::ReadText;

void WriteText(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

// Loads `text` from a file and returns the InputError message ("" when it loads).
std::string LoadError(const std::string& text) {
  const std::string path = TempPath("bad.json");
  WriteText(path, text);
  try {
    LoadModel(path);
  } catch (const InputError& e) {
    std::remove(path.c_str());
    return e.what();
  }
  std::remove(path.c_str());
  return "";
}

Json Without(const Json& object, const std::string& key) {
  Json out = Json::Object();
  for (const auto& member : object.members()) {
    if (member.first != key) out.Set(member.first, member.second);
  }
  return out;
}

TEST(RnnModelFile, SaveThenLoadIsBitExact) {
  const RnnModel model = MakeModel(5, 4, 21);
  const std::string path = TempPath("model.json");
  SaveModel(path, model);
  const RnnModel loaded = LoadModel(path);
  const Eigen::VectorXd a = PackParameters(model.weights);
  const Eigen::VectorXd b = PackParameters(loaded.weights);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(0, std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<size_t>(a.size())));
  EXPECT_EQ(loaded.weights.shape.hidden, 5);
  EXPECT_EQ(loaded.weights.shape.fc, 4);
  EXPECT_EQ(loaded.weights.shape.input_dim, 6);
  EXPECT_EQ(loaded.window, 3);
  EXPECT_EQ(loaded.normalisation.mean, model.normalisation.mean);
  EXPECT_EQ(loaded.normalisation.std, model.normalisation.std);
  EXPECT_EQ(loaded.sigma_mapping.base_sigma, model.sigma_mapping.base_sigma);
  EXPECT_EQ(loaded.sigma_mapping.log_range, model.sigma_mapping.log_range);
  EXPECT_EQ(loaded.git_revision, "0123456789ab");
  EXPECT_EQ(loaded.training.Dump(), model.training.Dump());
  // Writing the loaded model gives the same bytes.
  const std::string again = TempPath("again.json");
  SaveModel(again, loaded);
  EXPECT_EQ(ReadText(path), ReadText(again));
  std::remove(path.c_str());
  std::remove(again.c_str());
}

TEST(RnnModelFile, PaperSizeModelRoundTripsBitExact) {
  const RnnModel model = MakeModel(128, 64, 25);
  const std::string path = TempPath("paper.json");
  SaveModel(path, model);
  const Eigen::VectorXd a = PackParameters(model.weights);
  const Eigen::VectorXd b = PackParameters(LoadModel(path).weights);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(0, std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<size_t>(a.size())));
  std::remove(path.c_str());
}

TEST(RnnModelFile, FileIsTheDocumentedJson) {
  const Json doc = ModelToJson(MakeModel(5, 4, 22));
  EXPECT_EQ(doc.Find("format")->string(), "adsbtrack-rnn");
  EXPECT_EQ(doc.Find("version")->number(), 1.0);
  const Json& arch = *doc.Find("architecture");
  EXPECT_EQ(arch.Find("outputs")->number(), 12.0);
  EXPECT_EQ(arch.Find("cell")->string(), "lstm");
  EXPECT_EQ(arch.Find("heads")->size(), 3u);
  // Matrices are row-major nested arrays: lstm_w_x has 4H rows of I numbers.
  const Json& w_x = *doc.Find("weights")->Find("lstm_w_x");
  ASSERT_EQ(w_x.size(), 20u);
  ASSERT_EQ(w_x.items()[0].size(), 6u);
  const RnnModel model = MakeModel(5, 4, 22);
  EXPECT_EQ(w_x.items()[1].items()[2].number(), model.weights.lstm_w_x(1, 2));
}

TEST(RnnModelFile, SaveRefusesInvalidModelsAndLeavesNoFile) {
  RnnModel model = MakeModel(5, 4, 23);
  model.weights.fc_w(0, 0) = std::nan("");
  const std::string path = TempPath("invalid.json");
  EXPECT_THROW(SaveModel(path, model), std::invalid_argument);
  EXPECT_FALSE(std::ifstream(path).good());
  model = MakeModel(5, 4, 23);
  EXPECT_THROW(SaveModel("/nonexistent-dir/model.json", model), std::runtime_error);
}

class RnnModelFileErrors : public ::testing::Test {
 protected:
  // Small network except where the paper-size message is checked (a 128-hidden model is
  // 70k numbers).
  Json doc_ = ModelToJson(MakeModel(5, 4, 24));
};

TEST_F(RnnModelFileErrors, WrongFormatOrVersion) {
  doc_.Set("format", "adsbtrack-params");
  EXPECT_NE(LoadError(doc_.Dump()).find("format: expected \"adsbtrack-rnn\""), std::string::npos);
  doc_.Set("format", "adsbtrack-rnn");
  doc_.Set("version", 2);
  EXPECT_NE(LoadError(doc_.Dump()).find("version: unsupported version 2"), std::string::npos);
}

TEST_F(RnnModelFileErrors, MissingFieldsAreNamed) {
  EXPECT_NE(LoadError(Without(doc_, "window").Dump()).find(": window: missing"), std::string::npos);
  doc_.Set("normalisation", Without(*doc_.Find("normalisation"), "std"));
  EXPECT_NE(LoadError(doc_.Dump()).find("normalisation.std: missing"), std::string::npos);
  doc_ = ModelToJson(MakeModel(5, 4, 24));
  doc_.Set("weights", Without(*doc_.Find("weights"), "head_r_b"));
  EXPECT_NE(LoadError(doc_.Dump()).find("weights.head_r_b: missing"), std::string::npos);
}

TEST_F(RnnModelFileErrors, WrongShapeNamesExpectedAndActual) {
  doc_ = ModelToJson(MakeModel(128, 64, 24));
  // Drop the last column of lstm_w_h.
  Json truncated = Json::Array();
  for (const Json& row : doc_.Find("weights")->Find("lstm_w_h")->items()) {
    Json shorter = Json::Array();
    for (size_t c = 0; c + 1 < row.size(); ++c) shorter.Append(row.items()[c]);
    truncated.Append(shorter);
  }
  doc_["weights"].Set("lstm_w_h", truncated);
  const std::string message = LoadError(doc_.Dump());
  EXPECT_NE(message.find("weights.lstm_w_h: expected 512 x 128, got 512 x 127"), std::string::npos)
      << message;
  EXPECT_EQ(message.rfind(TempPath("bad.json"), 0), 0u) << "names the file first: " << message;

  doc_ = ModelToJson(MakeModel(5, 4, 24));
  doc_["weights"].Set("fc_b", Json::ArrayOf(std::vector<double>(3, 0.5)));
  EXPECT_NE(LoadError(doc_.Dump()).find("weights.fc_b: expected 4 numbers, got 3"),
            std::string::npos);

  doc_ = ModelToJson(MakeModel(5, 4, 24));
  doc_["architecture"].Set("hidden", 4);  // weights no longer match the architecture
  const std::string mismatch = LoadError(doc_.Dump());
  // The first LSTM block checked (4H = 16 rows or numbers expected, 20 found) is named.
  EXPECT_NE(mismatch.find(": weights.lstm_"), std::string::npos) << mismatch;
  EXPECT_NE(mismatch.find("expected 16"), std::string::npos) << mismatch;
  EXPECT_NE(mismatch.find("got 20"), std::string::npos) << mismatch;
}

TEST_F(RnnModelFileErrors, NonFiniteNumbersAreRejected) {
  Json b = Json::ArrayOf(std::vector<double>(6, 0.0));
  Json with_null = Json::Array();
  for (size_t i = 0; i < 6; ++i) with_null.Append(i == 4 ? Json() : b.items()[i]);
  doc_["weights"].Set("head_r_b", with_null);
  EXPECT_NE(LoadError(doc_.Dump()).find("weights.head_r_b[4]: expected a finite number, got null"),
            std::string::npos);
  // A number that overflows a double is rejected by the parser, naming the file and key.
  doc_ = ModelToJson(MakeModel(5, 4, 24));
  std::string text = doc_.Dump();
  const std::string window = "\"window\": 3";
  text.replace(text.find(window), window.size(), "\"window\": 1e999");
  const std::string message = LoadError(text);
  EXPECT_NE(message.find(": window: invalid JSON: number overflow parsing '1e999'"),
            std::string::npos)
      << message;
  EXPECT_EQ(message.rfind(TempPath("bad.json"), 0), 0u);
}

// Numbers beyond float: a bias of 1e39 is infinite in float, a normalisation mean of 1e308
// finite in double but not in the network's arithmetic; both are refused, named.
TEST_F(RnnModelFileErrors, NumbersBeyondTheNetworksFloatRangeAreRejected) {
  std::vector<double> bias(6, 0.0);
  bias[2] = 1e39;
  doc_["weights"].Set("head_r_b", Json::ArrayOf(bias));
  const std::string message = LoadError(doc_.Dump());
  EXPECT_NE(message.find("weights.head_r_b[2]: must be in [-1e9, 1e9]"), std::string::npos)
      << message;
  doc_ = ModelToJson(MakeModel(5, 4, 24));
  std::vector<double> mean(static_cast<size_t>(doc_.Find("normalisation")->Find("mean")->size()),
                           0.0);
  mean[0] = -1e308;
  doc_["normalisation"].Set("mean", Json::ArrayOf(mean));
  EXPECT_NE(LoadError(doc_.Dump()).find("normalisation.mean[0]: must be in [-1e9, 1e9]"),
            std::string::npos);
}

TEST_F(RnnModelFileErrors, NonPositiveStdAndBaseSigmaAreRejected) {
  Json std_values = Json::ArrayOf(std::vector<double>{1, 1, 0.0, 1, 1, 1});
  doc_["normalisation"].Set("std", std_values);
  EXPECT_NE(LoadError(doc_.Dump()).find("normalisation.std[2]: must be in [1e-9, 1e9], got 0"),
            std::string::npos);
  doc_ = ModelToJson(MakeModel(5, 4, 24));
  std::vector<double> base(12, 1.0);
  base[4] = -0.5;
  doc_["sigma_mapping"].Set("base_sigma", Json::ArrayOf(base));
  EXPECT_NE(LoadError(doc_.Dump()).find("sigma_mapping.base_sigma[4]: must be in [1e-9, 1e6], got -0.5"),
            std::string::npos);
}

TEST_F(RnnModelFileErrors, UnknownKeysAndWrongArchitectureAreRejected) {
  doc_["weights"].Set("lstm_w_y", 1.0);
  EXPECT_NE(LoadError(doc_.Dump()).find("weights.lstm_w_y: unknown key"), std::string::npos);
  doc_ = ModelToJson(MakeModel(5, 4, 24));
  doc_["architecture"].Set("cell", "gru");
  EXPECT_NE(LoadError(doc_.Dump()).find("architecture.cell: expected \"lstm\", got \"gru\""),
            std::string::npos);
  doc_ = ModelToJson(MakeModel(5, 4, 24));
  doc_.Set("window", 2.5);
  EXPECT_NE(LoadError(doc_.Dump()).find("window: expected an integer >= 1"), std::string::npos);
  // The free-form training record may hold anything.
  doc_ = ModelToJson(MakeModel(5, 4, 24));
  doc_["training"].Set("anything", "goes");
  EXPECT_EQ(LoadError(doc_.Dump()), "");
}

TEST(RnnModelFile, UnreadableFileIsAnInputError) {
  EXPECT_THROW(LoadModel(TempPath("does-not-exist.json")), InputError);
}

}  // namespace
}  // namespace adsbtrack::rnn
