#include "core/io/params_json.h"

#include <cmath>
#include <vector>

#include "core/util/errors.h"
#include "core/estimation/noise_parameters.h"
#include "core/io/atomic_file.h"

namespace adsbtrack {
namespace {

std::vector<double> Numbers(const Json& value, const std::string& source, const std::string& key,
                            size_t count, bool allow_scalar) {
  std::vector<double> numbers;
  if (allow_scalar && value.is_number()) return std::vector<double>(count, value.number());
  if (!value.is_array() || value.size() != count) {
    throw InputError(source, value.line(), key,
                     "expected an array of " + std::to_string(count) + " numbers" +
                         (allow_scalar ? " or one number" : ""));
  }
  for (const Json& item : value.items()) {
    if (!item.is_number()) throw InputError(source, item.line(), key, "not a number");
    numbers.push_back(item.number());
  }
  return numbers;
}

template <int n>
Eigen::Matrix<double, n, 1> PositiveSigmas(const Json& value, const std::string& source,
                                           const std::string& key, bool allow_scalar) {
  const std::vector<double> numbers = Numbers(value, source, key, n, allow_scalar);
  Eigen::Matrix<double, n, 1> sigmas;
  for (int i = 0; i < n; ++i) {
    const double sigma = numbers[static_cast<size_t>(i)];
    // Beyond these the covariances (sigma^2 x dt^5 / 20 ...) overflow or underflow.
    if (!(sigma >= kMinSigma && sigma <= kMaxSigma)) {
      throw InputError(source, value.line(), key,
                       "sigmas must be in [1e-9, 1e6], got " + JsonNumber(sigma));
    }
    sigmas(i) = numbers[static_cast<size_t>(i)];
  }
  return sigmas;
}

}  // namespace

ImmParameters ParseImmParameters(const Json& json, const std::string& source) {
  if (!json.is_object()) throw InputError(source, json.line(), "", "expected a JSON object");
  ImmParameters p;
  int gross_field_gate_line = 0;
  for (const auto& [key, value] : json.members()) {
    if (key == "sigma_vw") {
      p.noise.sigma_vw = PositiveSigmas<3>(value, source, key, false);
    } else if (key == "sigma_jw") {
      p.noise.sigma_jw = PositiveSigmas<3>(value, source, key, false);
    } else if (key == "r_sigma") {
      p.noise.r_sigma = PositiveSigmas<6>(value, source, key, false);
    } else if (key == "trans") {
      const std::vector<double> t = Numbers(value, source, key, 4, false);
      for (int i = 0; i < 2; ++i) {
        for (int j = 0; j < 2; ++j) {
          const double entry = t[static_cast<size_t>(2 * i + j)];
          if (!(entry >= 0.0 && entry <= 1.0)) {
            throw InputError(source, value.line(), key, "entries must lie in [0, 1]");
          }
          p.settings.trans(i, j) = entry;
        }
        if (std::fabs(p.settings.trans.row(i).sum() - 1.0) > 1e-9) {
          throw InputError(source, value.line(), key,
                           "row " + std::to_string(i) +
                               " does not sum to 1 (trans[i][j] = P(j at k | i at k-1))");
        }
      }
    } else if (key == "mu0") {
      const std::vector<double> mu = Numbers(value, source, key, 2, false);
      if (!(mu[0] >= 0.0 && mu[1] >= 0.0) || std::fabs(mu[0] + mu[1] - 1.0) > 1e-9) {
        throw InputError(source, value.line(), key, "must be two probabilities summing to 1");
      }
      p.settings.mu0 = Eigen::Vector2d(mu[0], mu[1]);
    } else if (key == "p0_acc") {
      p.settings.p0_acc_mps2 = PositiveSigmas<3>(value, source, key, true);
    } else if (key == "p0_jerk") {
      p.settings.p0_jerk_mps3 = PositiveSigmas<3>(value, source, key, true);
    } else if (key == "gate_nis") {
      if (!value.is_number() || !std::isfinite(value.number())) {
        throw InputError(source, value.line(), key, "expected a number (<= 0 disables)");
      }
      p.settings.gate_nis = value.number();
    } else if (key == "outlier_probability") {
      if (!value.is_number() || !(value.number() >= 0.0 && value.number() < 1.0)) {
        throw InputError(source, value.line(), key, "expected a probability in [0, 1) (0 disables)");
      }
      p.settings.outlier_probability = value.number();
    } else if (key == "outlier_width_m" || key == "outlier_width_mps") {
      if (!value.is_number() || !(value.number() >= 1e-3 && value.number() <= 1e7)) {
        throw InputError(source, value.line(), key, "expected a width in [1e-3, 1e7]");
      }
      (key == "outlier_width_m" ? p.settings.outlier_width_m : p.settings.outlier_width_mps) =
          value.number();
    } else if (key == "gross_field_gate") {
      if (!value.is_bool()) throw InputError(source, value.line(), key, "expected true or false");
      p.settings.gross_field_gate = value.boolean();
      gross_field_gate_line = value.line();
    } else if (key == "comment") {
      continue;
    } else {
      throw InputError(source, value.line(), key,
                       "unknown key (expected sigma_vw, sigma_jw, r_sigma, trans, mu0, "
                       "p0_acc, p0_jerk, gate_nis, outlier_probability, outlier_width_m, "
                       "outlier_width_mps, gross_field_gate)");
    }
  }
  // The gross-field gate refines the NIS gate's rejections (core/estimation/imm_filter.h):
  // without that gate it has nothing to refine, and a document asking for both is wrong.
  if (p.settings.gross_field_gate && !(p.settings.gate_nis > 0.0)) {
    throw InputError(source, gross_field_gate_line, "gross_field_gate",
                     "needs gate_nis > 0 (the gate it refines)");
  }
  return p;
}

ImmParameters ReadImmParameters(const std::string& path) {
  // "comment" is free text for the reader (tune's record of its fit): checked to be JSON,
  // never built (core/io/json.h JsonKeep).
  return ParseImmParameters(Json::ParseFile(path, JsonKeep::AllBut({"comment"})), path);
}

Json ImmParametersToJson(const ImmParameters& p) {
  Json json = Json::Object();
  auto vector_json = [](const auto& v) {
    Json array = Json::Array();
    for (int i = 0; i < v.size(); ++i) array.Append(Json(v(i)));
    return array;
  };
  json.Set("sigma_vw", vector_json(p.noise.sigma_vw));
  json.Set("sigma_jw", vector_json(p.noise.sigma_jw));
  json.Set("r_sigma", vector_json(p.noise.r_sigma));
  Json trans = Json::Array();
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 2; ++j) trans.Append(Json(p.settings.trans(i, j)));
  }
  json.Set("trans", trans);
  json.Set("mu0", vector_json(p.settings.mu0));
  json.Set("p0_acc", vector_json(p.settings.p0_acc_mps2));
  json.Set("p0_jerk", vector_json(p.settings.p0_jerk_mps3));
  json.Set("gate_nis", Json(p.settings.gate_nis));
  json.Set("outlier_probability", Json(p.settings.outlier_probability));
  json.Set("outlier_width_m", Json(p.settings.outlier_width_m));
  json.Set("outlier_width_mps", Json(p.settings.outlier_width_mps));
  json.Set("gross_field_gate", Json(p.settings.gross_field_gate));
  return json;
}

void WriteImmParameters(const std::string& path, const ImmParameters& parameters,
                        const Json& info) {
  Json json = ImmParametersToJson(parameters);
  if (!info.is_null()) json.Set("comment", info);
  WriteCommandOutput(path, json.Dump());
}

}  // namespace adsbtrack
