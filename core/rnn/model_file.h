// The trained RNN model file: human-readable JSON (core/io/json.h), written atomically, numbers
// written shortest-round-trip so that Save then Load is bit-exact.
//
//   {"format": "adsbtrack-rnn", "version": 1,
//    "architecture": {"input_dim": I, "hidden": H, "fc": F, "outputs": 12, "cell": "lstm",
//                     "activation": "prelu", "heads": [3, 3, 6], "head_activation": "tanh"},
//    "window": tau,
//    "normalisation": {"mean": [I], "std": [I]},
//    "sigma_mapping": {"base_sigma": [12], "log_range": [12]},
//    "weights": {"lstm_w_x": [[I numbers] x 4H], "lstm_w_h": [[H] x 4H], "lstm_b": [4H],
//                "fc_w": [[H] x F], "fc_b": [F], "prelu_slope": [F],
//                "head_qcv_w": [[F] x 3], "head_qcv_b": [3], "head_qcj_w": [[F] x 3],
//                "head_qcj_b": [3], "head_r_w": [[F] x 6], "head_r_b": [6]},
//    "training": {free-form: epochs, lr, seed, l1, dataset, flights, losses, ...; read back:
//                 "features" (rnn_noise_provider.h), "imm_settings", and "sigma_base"
//                 (track_scaling.h: "model" when absent, "track": base_sigma is only nominal)},
//    "git_revision": "..."}
//
// Matrices are nested arrays, one inner array per row (row-major). Every key above is
// required; unknown keys are an error except inside "training". Loading validates the format
// and version, every field's type and shape, finiteness, std > 0, base_sigma > 0 and
// log_range >= 0, and throws InputError(file, line, field, what), e.g.
// `model.json:9: weights.lstm_w_h: expected 512 x 128, got 512 x 127`.
#pragma once

#include <Eigen/Core>
#include <string>

#include "core/io/json.h"
#include "core/rnn/network.h"
#include "core/rnn/sigma_mapping.h"

namespace adsbtrack::rnn {

constexpr const char* kModelFormat = "adsbtrack-rnn";
constexpr int kModelVersion = 1;

struct RnnModel {
  NetworkWeights weights;             // includes weights.shape
  int window = 3;                     // tau, measurements per sliding window
  InputNormalisation normalisation;   // of delta_k, input_dim entries each
  SigmaMapping sigma_mapping;
  Json training = Json::Object();     // free-form record written by the trainer
  std::string git_revision = "unknown";
};

// Serialises `model`; throws std::invalid_argument when it violates the invariants above
// (shapes, finiteness, std > 0, base_sigma > 0, log_range >= 0, window >= 1).
Json ModelToJson(const RnnModel& model);
// Validates and converts; `source` names the file in errors.
RnnModel ModelFromJson(const Json& json, const std::string& source);

// Writes atomically (temporary then rename), or to standard output for `path` "-"
// (WriteCommandOutput, core/io/atomic_file.h); throws std::runtime_error on I/O failure.
void SaveModel(const std::string& path, const RnnModel& model);
// Throws InputError for an unreadable, malformed or invalid file.
RnnModel LoadModel(const std::string& path);

}  // namespace adsbtrack::rnn
