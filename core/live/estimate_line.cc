#include "core/live/estimate_line.h"

#include <cmath>
#include <string>
#include <vector>

#include "core/util/errors.h"
#include "core/io/estimate_csv.h"
#include "core/estimation/noise_parameters.h"
#include "core/io/utc_time.h"

namespace adsbtrack {
namespace {

const char* const kStateKeys[6] = {"x_m", "y_m", "z_m", "vx_mps", "vy_mps", "vz_mps"};

// ,"key":value  (null when not finite)
// decimals < 0: the shortest round-trip text; significant > 0: that many digits instead.
void JsonField(std::string* out, const char* key, double value, int decimals,
               int significant = 0) {
  out->append(",\"");
  out->append(key);
  out->append("\":");
  const std::size_t before = out->size();
  if (significant > 0) {
    AppendSignificantNumber(out, value, significant);
  } else {
    AppendEstimateNumber(out, value, decimals);
  }
  if (out->size() == before) out->append("null");
}

}  // namespace

EstimateFormat ParseEstimateFormat(const std::string& name) {
  if (name == "csv") return EstimateFormat::kCsv;
  if (name == "jsonl") return EstimateFormat::kJsonLines;
  throw UsageError("--format must be csv or jsonl (got '" + name + "')");
}

EstimateLineWriter::EstimateLineWriter(EstimateFormat format, bool with_sigmas)
    : format_(format), with_sigmas_(with_sigmas) {}

std::string EstimateLineWriter::Preamble() const {
  if (format_ == EstimateFormat::kJsonLines) return "";
  return EstimateCsvHeader(true, with_sigmas_, false, false) + "\n";
}

void EstimateLineWriter::Append(std::string* out, std::string_view icao24,
                                const EstimateRow& row, const GaussKrugerGrid& grid,
                                const double* sigmas, int segment,
                                const Callsign& callsign) const {
  if (format_ == EstimateFormat::kCsv) {
    out->append(icao24);
    out->push_back(',');
    AppendEstimateFields(out, row, &grid);
    if (with_sigmas_) {
      for (int i = 0; i < kThetaSize; ++i) {
        out->push_back(',');
        AppendSignificantNumber(out, sigmas[i], kSigmaSignificantDigits);
      }
    }
    AppendAnalysisFields(out, row, segment);
    AppendRecordFields(out, callsign, row.t_s, true, &grid);
    out->push_back('\n');
    return;
  }
  out->append("{\"icao24\":\"");
  out->append(icao24);  // six hex digits, or '~' and six: nothing to escape
  out->append("\"");
  JsonField(out, "t_s", row.t_s, -1);
  for (int i = 0; i < 6; ++i) JsonField(out, kStateKeys[i], row.state(i), kMetreDecimals);
  const GeodeticPoint p = grid.ToGeodetic(row.state.head<3>());
  JsonField(out, "lon_deg", p.lon_deg, kDegreeDecimals);
  JsonField(out, "lat_deg", p.lat_deg, kDegreeDecimals);
  JsonField(out, "alt_m", p.alt_m, kMetreDecimals);
  JsonField(out, "mu_cv", row.mu(0), kProbabilityDecimals);
  JsonField(out, "mu_cj", row.mu(1), kProbabilityDecimals);
  if (with_sigmas_) {
    const auto& names = ThetaColumnNames();
    for (int i = 0; i < kThetaSize; ++i) {
      JsonField(out, names[i].c_str(), sigmas[i], -1, kSigmaSignificantDigits);
    }
  }
  // The analysis group, as AppendAnalysisFields writes it.
  const std::vector<std::string>& names = AnalysisColumnNames();
  out->append(",\"segment\":");
  out->append(std::to_string(segment));
  for (int i = 0; i < 3; ++i) {
    JsonField(out, names[1 + i].c_str(), std::sqrt(row.variance(i)), kMetreDecimals);
  }
  JsonField(out, names[4].c_str(), row.nis, kNisDecimals);
  for (int i = 0; i < 6; ++i) {
    JsonField(out, names[5 + i].c_str(), row.innovation(i), kMetreDecimals);
  }
  // The record group, as AppendRecordFields writes it (a callsign and a time need no
  // escaping: core/track/callsign.h, core/io/utc_time.h).
  const std::vector<std::string>& record = RecordColumnNames();
  out->append(",\"callsign\":");
  if (callsign.empty()) {
    out->append("null");
  } else {
    out->push_back('"');
    out->append(callsign.view());
    out->push_back('"');
  }
  out->append(",\"time_utc\":");
  std::string time;
  if (AppendUtcTime(&time, row.t_s)) {
    out->push_back('"');
    out->append(time);
    out->push_back('"');
  } else {
    out->append("null");
  }
  JsonField(out, record[2].c_str(), grid.origin().lat_deg, -1);
  JsonField(out, record[3].c_str(), grid.origin().lon_deg, -1);
  JsonField(out, record[4].c_str(), grid.central_meridian_deg(), -1);
  out->append("}\n");
}

}  // namespace adsbtrack
