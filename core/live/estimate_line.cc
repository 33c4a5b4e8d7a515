#include "core/live/estimate_line.h"

#include "core/errors.h"
#include "core/io/estimate_csv.h"
#include "core/noise_parameters.h"

namespace adsbtrack {
namespace {

const char* const kStateKeys[6] = {"x_m", "y_m", "z_m", "vx_mps", "vy_mps", "vz_mps"};

// ,"key":value  (null when not finite)
void JsonField(std::string* out, const char* key, double value, int decimals = -1) {
  out->append(",\"");
  out->append(key);
  out->append("\":");
  const std::size_t before = out->size();
  AppendEstimateNumber(out, value, decimals);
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
                                const double* sigmas) const {
  if (format_ == EstimateFormat::kCsv) {
    out->append(icao24);
    out->push_back(',');
    AppendEstimateFields(out, row, &grid);
    if (with_sigmas_) {
      for (int i = 0; i < kThetaSize; ++i) {
        out->push_back(',');
        AppendEstimateNumber(out, sigmas[i]);
      }
    }
    out->push_back('\n');
    return;
  }
  out->append("{\"icao24\":\"");
  out->append(icao24);  // six hex digits, or '~' and six: nothing to escape
  out->append("\"");
  JsonField(out, "t_s", row.t_s);
  for (int i = 0; i < 6; ++i) JsonField(out, kStateKeys[i], row.state(i));
  const GeodeticPoint p = grid.ToGeodetic(row.state.head<3>());
  JsonField(out, "lon_deg", p.lon_deg, 10);
  JsonField(out, "lat_deg", p.lat_deg, 10);
  JsonField(out, "alt_m", p.alt_m);
  JsonField(out, "mu_cv", row.mu(0));
  JsonField(out, "mu_cj", row.mu(1));
  if (with_sigmas_) {
    const auto& names = ThetaColumnNames();
    for (int i = 0; i < kThetaSize; ++i) JsonField(out, names[i].c_str(), sigmas[i]);
  }
  out->append("}\n");
}

}  // namespace adsbtrack
