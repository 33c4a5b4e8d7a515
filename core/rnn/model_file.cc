#include "core/rnn/model_file.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <tuple>
#include <utility>
#include <vector>

#include "core/util/errors.h"
#include "core/io/atomic_file.h"
#include "core/estimation/noise_parameters.h"

namespace adsbtrack::rnn {
namespace {

constexpr double kMaxModelMagnitude = 1e9;


constexpr double kMinNormalisationStd = 1e-9;
constexpr double kMaxNormalisationStd = 1e9;
constexpr double kMaxLogRange = 14.0;  // ln: each sigma moves by a factor of at most e^14 = 1.2e6

const char* const kHeadActivation = "tanh";

std::string TypeName(const Json& value) {
  switch (value.type()) {
    case Json::Type::kNull: return "null";
    case Json::Type::kBool: return "a boolean";
    case Json::Type::kNumber: return "a number";
    case Json::Type::kString: return "a string";
    case Json::Type::kArray: return "an array";
    case Json::Type::kObject: return "an object";
  }
  return "?";
}

Json VectorToJson(const Eigen::VectorXd& v) {
  Json array = Json::Array();
  for (Eigen::Index i = 0; i < v.size(); ++i) array.Append(Json(v(i)));
  return array;
}

Json MatrixToJson(const Eigen::MatrixXd& m) {
  Json rows = Json::Array();
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    Json row = Json::Array();
    for (Eigen::Index c = 0; c < m.cols(); ++c) row.Append(Json(m(r, c)));
    rows.Append(std::move(row));
  }
  return rows;
}

// Typed, validated access to the parsed document; every failure names source, line and field.
class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void Fail(const Json& at, const std::string& field, const std::string& what) const {
    throw InputError(source_, at.line(), field, what);
  }

  void RequireObject(const Json& value, const std::string& field) const {
    if (!value.is_object()) Fail(value, field, "expected an object, got " + TypeName(value));
  }

  // `object` must be an object holding exactly `keys` (unknown keys are an error).
  void CheckKeys(const Json& object, const std::string& path,
                 const std::vector<std::string>& keys) const {
    RequireObject(object, path.empty() ? "document" : path);
    for (const auto& member : object.members()) {
      if (std::find(keys.begin(), keys.end(), member.first) == keys.end()) {
        Fail(member.second, Join(path, member.first), "unknown key");
      }
    }
    for (const std::string& key : keys) {
      if (object.Find(key) == nullptr) Fail(object, Join(path, key), "missing");
    }
  }

  static std::string Join(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
  }

  // Every number of a model lies in [-kMaxModelMagnitude, kMaxModelMagnitude]: the network
  // runs in float (FLT_MAX ~ 3.4e38), and a weight, bias or normalisation mean of 1e39 (or
  // 1e308, finite in double) would be infinite there or overflow one product later.
  double Number(const Json& value, const std::string& field) const {
    if (!value.is_number() || !std::isfinite(value.number())) {
      Fail(value, field, "expected a finite number, got " + TypeName(value));
    }
    if (!(std::fabs(value.number()) <= kMaxModelMagnitude)) {
      Fail(value, field, "must be in [-1e9, 1e9] (the network runs in float), got " +
                             JsonNumber(value.number()));
    }
    return value.number();
  }

  int Integer(const Json& value, const std::string& field, int minimum) const {
    const double x = Number(value, field);
    if (x != std::floor(x) || x < minimum || x > 1e9) {
      Fail(value, field, "expected an integer >= " + std::to_string(minimum) + ", got " +
                             JsonNumber(x));
    }
    return static_cast<int>(x);
  }

  std::string String(const Json& value, const std::string& field) const {
    if (!value.is_string()) Fail(value, field, "expected a string, got " + TypeName(value));
    return value.string();
  }

  void ExpectString(const Json& value, const std::string& field, const std::string& want) const {
    const std::string got = String(value, field);
    if (got != want) Fail(value, field, "expected \"" + want + "\", got \"" + got + "\"");
  }

  Eigen::VectorXd Vector(const Json& value, const std::string& field, int size) const {
    if (!value.is_array()) Fail(value, field, "expected an array, got " + TypeName(value));
    if (static_cast<int>(value.size()) != size) {
      Fail(value, field, "expected " + std::to_string(size) + " numbers, got " +
                             std::to_string(value.size()));
    }
    Eigen::VectorXd v(size);
    for (int i = 0; i < size; ++i) {
      v(i) = Number(value.items()[static_cast<size_t>(i)], field + "[" + std::to_string(i) + "]");
    }
    return v;
  }

  // A rows x cols matrix as `rows` arrays of `cols` numbers.
  Eigen::MatrixXd Matrix(const Json& value, const std::string& field, int rows, int cols) const {
    if (!value.is_array()) Fail(value, field, "expected an array of rows, got " + TypeName(value));
    const std::vector<Json>& items = value.items();
    const std::string expected = "expected " + std::to_string(rows) + " x " + std::to_string(cols);
    for (size_t r = 0; r < items.size(); ++r) {
      if (!items[r].is_array()) {
        Fail(items[r], field + "[" + std::to_string(r) + "]",
             "expected an array (a matrix row), got " + TypeName(items[r]));
      }
    }
    const size_t got_cols = items.empty() ? 0 : items.front().size();
    if (static_cast<int>(items.size()) != rows || static_cast<int>(got_cols) != cols) {
      Fail(value, field, expected + ", got " + std::to_string(items.size()) + " x " +
                             std::to_string(got_cols));
    }
    Eigen::MatrixXd m(rows, cols);
    for (int r = 0; r < rows; ++r) {
      const Json& row = items[static_cast<size_t>(r)];
      const std::string row_field = field + "[" + std::to_string(r) + "]";
      if (static_cast<int>(row.size()) != cols) {
        Fail(row, row_field, "row has " + std::to_string(row.size()) + " numbers, " + expected);
      }
      for (int c = 0; c < cols; ++c) {
        m(r, c) = Number(row.items()[static_cast<size_t>(c)], row_field + "[" + std::to_string(c) + "]");
      }
    }
    return m;
  }

 private:
  std::string source_;
};

const std::vector<std::string>& WeightKeys() {
  static const std::vector<std::string> keys = {
      "lstm_w_x", "lstm_w_h", "lstm_b",     "fc_w",       "fc_b",     "prelu_slope",
      "head_qcv_w", "head_qcv_b", "head_qcj_w", "head_qcj_b", "head_r_w", "head_r_b"};
  return keys;
}

}  // namespace

Json ModelToJson(const RnnModel& model) {
  const NetworkWeights& w = model.weights;
  CheckShape(w);
  const NetworkShape& shape = w.shape;
  if (model.window < 1) throw std::invalid_argument("RnnModel: window must be >= 1");
  if (model.normalisation.mean.size() != shape.input_dim ||
      model.normalisation.std.size() != shape.input_dim) {
    throw std::invalid_argument("RnnModel: normalisation needs input_dim entries");
  }
  if (!(model.normalisation.std.array() > 0.0).all() ||
      !(model.sigma_mapping.base_sigma.array() > 0.0).all() ||
      !(model.sigma_mapping.log_range.array() >= 0.0).all()) {
    throw std::invalid_argument("RnnModel: std and base_sigma must be > 0, log_range >= 0");
  }
  if (!PackParameters(w).allFinite() || !model.normalisation.mean.allFinite() ||
      !model.normalisation.std.allFinite() || !model.sigma_mapping.base_sigma.allFinite() ||
      !model.sigma_mapping.log_range.allFinite()) {
    throw std::invalid_argument("RnnModel: non-finite weight, normalisation or sigma mapping");
  }
  if (!(PackParameters(w).array().abs() <= kMaxModelMagnitude).all() ||
      !(model.normalisation.mean.array().abs() <= kMaxModelMagnitude).all()) {
    throw std::invalid_argument("RnnModel: a weight or normalisation mean beyond 1e9 in magnitude");
  }
  if (!model.training.is_object()) throw std::invalid_argument("RnnModel: training must be an object");

  Json doc = Json::Object();
  doc.Set("format", kModelFormat);
  doc.Set("version", kModelVersion);
  Json architecture = Json::Object();
  architecture.Set("input_dim", shape.input_dim);
  architecture.Set("hidden", shape.hidden);
  architecture.Set("fc", shape.fc);
  architecture.Set("outputs", kNumOutputs);
  architecture.Set("cell", "lstm");
  architecture.Set("activation", "prelu");
  architecture.Set("heads", Json::ArrayOf(std::vector<int>(std::begin(kHeadSizes), std::end(kHeadSizes))));
  architecture.Set("head_activation", kHeadActivation);
  doc.Set("architecture", std::move(architecture));
  doc.Set("window", model.window);
  Json normalisation = Json::Object();
  normalisation.Set("mean", VectorToJson(model.normalisation.mean));
  normalisation.Set("std", VectorToJson(model.normalisation.std));
  doc.Set("normalisation", std::move(normalisation));
  Json mapping = Json::Object();
  mapping.Set("base_sigma", VectorToJson(model.sigma_mapping.base_sigma));
  mapping.Set("log_range", VectorToJson(model.sigma_mapping.log_range));
  doc.Set("sigma_mapping", std::move(mapping));
  Json weights = Json::Object();
  weights.Set("lstm_w_x", MatrixToJson(w.lstm_w_x));
  weights.Set("lstm_w_h", MatrixToJson(w.lstm_w_h));
  weights.Set("lstm_b", VectorToJson(w.lstm_b));
  weights.Set("fc_w", MatrixToJson(w.fc_w));
  weights.Set("fc_b", VectorToJson(w.fc_b));
  weights.Set("prelu_slope", VectorToJson(w.prelu_slope));
  weights.Set("head_qcv_w", MatrixToJson(w.head_qcv_w));
  weights.Set("head_qcv_b", VectorToJson(w.head_qcv_b));
  weights.Set("head_qcj_w", MatrixToJson(w.head_qcj_w));
  weights.Set("head_qcj_b", VectorToJson(w.head_qcj_b));
  weights.Set("head_r_w", MatrixToJson(w.head_r_w));
  weights.Set("head_r_b", VectorToJson(w.head_r_b));
  doc.Set("weights", std::move(weights));
  doc.Set("training", model.training);
  doc.Set("git_revision", model.git_revision);
  return doc;
}

namespace {

// ModelFromJson's steps, in the order the document is checked (so a given corrupt file gets
// the same first error). After the first, each reads one top-level member, which the first
// step's CheckKeys has made sure exists.

// "format" and "version" first, so that a foreign file gets the most useful message; then
// the top-level keys.
void CheckFormatVersionAndKeys(const Reader& in, const Json& json) {
  in.RequireObject(json, "document");
  const Json* format = json.Find("format");
  if (format == nullptr) in.Fail(json, "format", "missing");
  in.ExpectString(*format, "format", kModelFormat);
  const Json* version = json.Find("version");
  if (version == nullptr) in.Fail(json, "version", "missing");
  if (in.Integer(*version, "version", 0) != kModelVersion) {
    in.Fail(*version, "version", "unsupported version " + JsonNumber(version->number()) +
                                     " (this build reads " + std::to_string(kModelVersion) + ")");
  }
  in.CheckKeys(json, "",
               {"format", "version", "architecture", "window", "normalisation", "sigma_mapping",
                "weights", "training", "git_revision"});
}

// "architecture": the sizes, and the fixed parts (outputs, cell, activations, heads) checked
// against this build's network.
NetworkShape ReadArchitecture(const Reader& in, const Json& architecture) {
  in.CheckKeys(architecture, "architecture",
               {"input_dim", "hidden", "fc", "outputs", "cell", "activation", "heads",
                "head_activation"});
  NetworkShape shape;
  shape.input_dim = in.Integer(*architecture.Find("input_dim"), "architecture.input_dim", 1);
  shape.hidden = in.Integer(*architecture.Find("hidden"), "architecture.hidden", 1);
  shape.fc = in.Integer(*architecture.Find("fc"), "architecture.fc", 1);
  const Json& outputs = *architecture.Find("outputs");
  if (in.Integer(outputs, "architecture.outputs", 1) != kNumOutputs) {
    in.Fail(outputs, "architecture.outputs", "expected " + std::to_string(kNumOutputs));
  }
  in.ExpectString(*architecture.Find("cell"), "architecture.cell", "lstm");
  in.ExpectString(*architecture.Find("activation"), "architecture.activation", "prelu");
  in.ExpectString(*architecture.Find("head_activation"), "architecture.head_activation",
                  kHeadActivation);
  const Json& heads = *architecture.Find("heads");
  const Eigen::VectorXd head_sizes = in.Vector(heads, "architecture.heads", kNumHeads);
  for (int k = 0; k < kNumHeads; ++k) {
    if (head_sizes(k) != kHeadSizes[k]) in.Fail(heads, "architecture.heads", "expected [3, 3, 6]");
  }
  return shape;
}

// "normalisation": input_dim means and standard deviations, std in [1e-9, 1e9] so that
// (x - mean) / std stays finite for every finite input the filter produces.
InputNormalisation ReadNormalisation(const Reader& in, const Json& normalisation, int input_dim) {
  in.CheckKeys(normalisation, "normalisation", {"mean", "std"});
  InputNormalisation out;
  out.mean = in.Vector(*normalisation.Find("mean"), "normalisation.mean", input_dim);
  out.std = in.Vector(*normalisation.Find("std"), "normalisation.std", input_dim);
  for (int i = 0; i < input_dim; ++i) {
    if (!(out.std(i) >= kMinNormalisationStd && out.std(i) <= kMaxNormalisationStd)) {
      in.Fail(*normalisation.Find("std"), "normalisation.std[" + std::to_string(i) + "]",
              "must be in [1e-9, 1e9], got " + JsonNumber(out.std(i)));
    }
  }
  return out;
}

// "sigma_mapping": kNumOutputs base sigmas and log ranges. The sigmas the network can set,
// base x e^(+-log_range), stay inside the range that params JSON accepts
// (core/estimation/noise_parameters.h: kMinSigma .. kMaxSigma, give or take the range), so
// the filter's covariances stay finite.
SigmaMapping ReadSigmaMapping(const Reader& in, const Json& mapping) {
  in.CheckKeys(mapping, "sigma_mapping", {"base_sigma", "log_range"});
  SigmaMapping out;
  out.base_sigma = in.Vector(*mapping.Find("base_sigma"), "sigma_mapping.base_sigma", kNumOutputs);
  out.log_range = in.Vector(*mapping.Find("log_range"), "sigma_mapping.log_range", kNumOutputs);
  for (int i = 0; i < kNumOutputs; ++i) {
    if (!(out.base_sigma(i) >= kMinSigma && out.base_sigma(i) <= kMaxSigma)) {
      in.Fail(*mapping.Find("base_sigma"), "sigma_mapping.base_sigma[" + std::to_string(i) + "]",
              "must be in [1e-9, 1e6], got " + JsonNumber(out.base_sigma(i)));
    }
    if (!(out.log_range(i) >= 0.0 && out.log_range(i) <= kMaxLogRange)) {
      in.Fail(*mapping.Find("log_range"), "sigma_mapping.log_range[" + std::to_string(i) + "]",
              "must be in [0, 14], got " + JsonNumber(out.log_range(i)));
    }
  }
  return out;
}

// The declared sizes against the document before anything is allocated from them (64-bit,
// with Matrix()'s message): a corrupt hidden or fc must be an InputError, not a 4H int
// overflow or a huge allocation. lstm_w_x (4H x I) bounds H, fc_w (F x H) bounds F.
void CheckDeclaredSizes(const Reader& in, const Json& weights, const NetworkShape& shape) {
  for (const auto& [key, rows, cols] :
       {std::tuple<const char*, long long, long long>{"lstm_w_x", 4LL * shape.hidden,
                                                      shape.input_dim},
        std::tuple<const char*, long long, long long>{"fc_w", shape.fc, shape.hidden}}) {
    const Json& value = *weights.Find(key);
    const std::string field = std::string("weights.") + key;
    if (!value.is_array()) {
      in.Fail(value, field, "expected an array of rows, got " + TypeName(value));
    }
    const std::vector<Json>& items = value.items();
    const long long got_rows = static_cast<long long>(items.size());
    const long long got_cols = items.empty() ? 0 : static_cast<long long>(items.front().size());
    if (got_rows != rows || got_cols != cols) {
      in.Fail(value, field, "expected " + std::to_string(rows) + " x " + std::to_string(cols) +
                                ", got " + std::to_string(got_rows) + " x " +
                                std::to_string(got_cols));
    }
  }
}

// "weights": every block of `shape`, then CheckShape.
NetworkWeights ReadWeights(const Reader& in, const Json& weights, const NetworkShape& shape) {
  in.CheckKeys(weights, "weights", WeightKeys());
  CheckDeclaredSizes(in, weights, shape);
  NetworkWeights w;
  w.shape = shape;
  // Blocks in ParameterBlocks() order; the weight matrices are nested arrays, the rest flat.
  Eigen::MatrixXd* const matrices[] = {&w.lstm_w_x,   &w.lstm_w_h,   &w.fc_w,
                                       &w.head_qcv_w, &w.head_qcj_w, &w.head_r_w};
  Eigen::VectorXd* const vectors[] = {&w.lstm_b,     &w.fc_b,       &w.prelu_slope,
                                      &w.head_qcv_b, &w.head_qcj_b, &w.head_r_b};
  size_t next_matrix = 0;
  size_t next_vector = 0;
  for (const ParameterBlock& block : ParameterBlocks(shape)) {
    const Json& value = *weights.Find(block.name);
    const std::string field = "weights." + block.name;
    if (block.is_weight_matrix) {
      *matrices[next_matrix++] = in.Matrix(value, field, block.rows, block.cols);
    } else {
      *vectors[next_vector++] = in.Vector(value, field, block.rows);
    }
  }
  CheckShape(w);
  return w;
}

}  // namespace

RnnModel ModelFromJson(const Json& json, const std::string& source) {
  const Reader in(source);
  CheckFormatVersionAndKeys(in, json);
  RnnModel model;
  const NetworkShape shape = ReadArchitecture(in, *json.Find("architecture"));
  model.window = in.Integer(*json.Find("window"), "window", 1);
  model.normalisation = ReadNormalisation(in, *json.Find("normalisation"), shape.input_dim);
  model.sigma_mapping = ReadSigmaMapping(in, *json.Find("sigma_mapping"));
  model.weights = ReadWeights(in, *json.Find("weights"), shape);
  const Json& training = *json.Find("training");
  in.RequireObject(training, "training");
  model.training = training;
  model.git_revision = in.String(*json.Find("git_revision"), "git_revision");
  return model;
}

void SaveModel(const std::string& path, const RnnModel& model) {
  WriteCommandOutput(path, ModelToJson(model).Dump());
}

RnnModel LoadModel(const std::string& path) {
  return ModelFromJson(Json::ParseFile(path), path);
}

}  // namespace adsbtrack::rnn
