#include "core/io/estimate_csv.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <map>
#include <stdexcept>

#include "core/estimation/noise_parameters.h"
#include "core/io/utc_time.h"

namespace adsbtrack {

namespace {

// A fixed-decimal text that rounded to zero ("-0.000") loses its sign.
void DropNegativeZero(std::string* line, size_t start) {
  if (start >= line->size() || (*line)[start] != '-') return;
  for (size_t i = start + 1; i < line->size(); ++i) {
    if ((*line)[i] != '0' && (*line)[i] != '.') return;
  }
  line->erase(start, 1);
}

// std::to_chars' fixed form of a finite `value` of magnitude below 2^53 with 0-9 decimals,
// in integer arithmetic: |value| = m 2^e exactly (m < 2^53, e <= 0), so m 10^decimals < 2^83
// fits in 128 bits and one shift with its remainder rounds the exact value half to even, as
// std::to_chars (printf's %.*f) does. About 4x faster than libstdc++'s general path, which
// was a third of the writer's time on a 31-column estimate CSV. Null outside that range.
__extension__ using Uint128 = unsigned __int128;  // GCC and Clang on 64-bit targets

char* FixedDecimals(double value, int decimals, char* out) {
  static constexpr std::uint64_t kPow10[] = {1,         10,         100,      1000,
                                             10000,     100000,     1000000,  10000000,
                                             100000000, 1000000000};
  const double magnitude = std::fabs(value);
  if (decimals < 0 || decimals > 9 || !(magnitude < 9007199254740992.0)) return nullptr;
  std::uint64_t bits = 0;
  std::memcpy(&bits, &magnitude, sizeof(bits));
  const auto biased = static_cast<int>(bits >> 52);  // the sign bit is clear
  std::uint64_t m = bits & ((std::uint64_t{1} << 52) - 1);
  if (biased != 0) m |= std::uint64_t{1} << 52;      // normal; subnormal: 2^-1074 units
  const int shift = 1075 - std::max(biased, 1);      // |value| = m 2^-shift, shift >= 0
  const Uint128 scaled = static_cast<Uint128>(m) * kPow10[decimals];
  Uint128 q = 0;
  if (shift == 0) {
    q = scaled;
  } else if (shift < 100) {  // beyond, scaled 2^-shift < 2^-16: rounds to 0
    q = scaled >> shift;
    const Uint128 remainder = scaled - (q << shift);
    const Uint128 half = static_cast<Uint128>(1) << (shift - 1);
    if (remainder > half || (remainder == half && (q & 1) != 0)) ++q;
  }
  std::uint64_t whole = 0;
  std::uint64_t fractional = 0;
  if ((q >> 64) == 0) {  // 64-bit division: every |value| < 1.8e16 / 10^decimals
    whole = static_cast<std::uint64_t>(q) / kPow10[decimals];
    fractional = static_cast<std::uint64_t>(q) % kPow10[decimals];
  } else {
    whole = static_cast<std::uint64_t>(q / kPow10[decimals]);
    fractional = static_cast<std::uint64_t>(q % kPow10[decimals]);
  }
  if (std::signbit(value)) *out++ = '-';
  out = std::to_chars(out, out + 20, whole).ptr;
  if (decimals > 0) {
    *out++ = '.';
    for (int i = decimals - 1; i >= 0; --i) {
      out[i] = static_cast<char>('0' + fractional % 10);
      fractional /= 10;
    }
    out += decimals;
  }
  return out;
}

}  // namespace

// std::to_chars: the shortest text that reads back to the same double, or fixed decimals
// (a buffer for the longest finite double in fixed form: 309 digits, sign, point, decimals).
void AppendEstimateNumber(std::string* line, double value, int decimals) {
  if (!std::isfinite(value)) return;
  char buffer[400];
  char* end = FixedDecimals(value, decimals, buffer);
  if (end == nullptr) {
    end = (decimals >= 0 ? std::to_chars(buffer, buffer + sizeof(buffer), value,
                                         std::chars_format::fixed, decimals)
                         : std::to_chars(buffer, buffer + sizeof(buffer), value))
              .ptr;
  }
  const size_t start = line->size();
  line->append(buffer, static_cast<size_t>(end - buffer));
  if (decimals >= 0) DropNegativeZero(line, start);
}

void AppendSignificantNumber(std::string* line, double value, int digits) {
  if (!std::isfinite(value)) return;
  char buffer[64];
  const std::to_chars_result result = std::to_chars(
      buffer, buffer + sizeof(buffer), value, std::chars_format::general, digits);
  line->append(buffer, static_cast<size_t>(result.ptr - buffer));
}

const std::vector<std::string>& AnalysisColumnNames() {
  static const std::vector<std::string> kNames = {
      "segment",   "sigma_x_m", "sigma_y_m", "sigma_z_m",    "nis",          "innov_x_m",
      "innov_y_m", "innov_z_m", "innov_vx_mps", "innov_vy_mps", "innov_vz_mps"};
  return kNames;
}

namespace {

void Field(std::string* line, double value, int decimals) {
  line->push_back(',');
  AppendEstimateNumber(line, value, decimals);
}

}  // namespace

void AppendAnalysisFields(std::string* line, const EstimateRow& row, int segment) {
  line->push_back(',');
  line->append(std::to_string(segment));
  for (int i = 0; i < 3; ++i) Field(line, std::sqrt(row.variance(i)), kMetreDecimals);
  Field(line, row.nis, kNisDecimals);
  for (int i = 0; i < 6; ++i) Field(line, row.innovation(i), kMetreDecimals);
}

const std::vector<std::string>& RecordColumnNames() {
  static const std::vector<std::string> kNames = {"callsign", "time_utc", "grid_origin_lat_deg",
                                                  "grid_origin_lon_deg",
                                                  "grid_central_meridian_deg"};
  return kNames;
}

void AppendRecordFields(std::string* line, const Callsign& callsign, double t_s,
                        bool unix_time, const GaussKrugerGrid* grid) {
  line->push_back(',');
  line->append(callsign.view());
  line->push_back(',');
  if (unix_time) AppendUtcTime(line, t_s);
  if (grid != nullptr) {
    Field(line, grid->origin().lat_deg, -1);
    Field(line, grid->origin().lon_deg, -1);
    Field(line, grid->central_meridian_deg(), -1);
  } else {
    *line += ",,,";
  }
}

std::string EstimateCsvHeader(bool with_icao24, bool has_sigmas, bool has_truth,
                              bool has_noise) {
  std::string header = with_icao24 ? "icao24,t_s" : "t_s";
  header += ",x_m,y_m,z_m,vx_mps,vy_mps,vz_mps,lon_deg,lat_deg,alt_m,mu_cv,mu_cj";
  if (has_sigmas) {
    for (const std::string& name : ThetaColumnNames()) header += "," + name;
  }
  if (has_truth) header += ",true_x_m,true_y_m,true_z_m";
  if (has_noise) header += ",noise_sigma_h_m,noise_sigma_v_m,noise_sigma_vel_mps";
  for (const std::string& name : AnalysisColumnNames()) header += "," + name;
  for (const std::string& name : RecordColumnNames()) header += "," + name;
  return header;
}

void AppendEstimateFields(std::string* line, const EstimateRow& row,
                          const GaussKrugerGrid* grid) {
  {
    char buffer[64];
    line->append(buffer, std::to_chars(buffer, buffer + sizeof(buffer), row.t_s).ptr);
  }
  for (int i = 0; i < 6; ++i) Field(line, row.state(i), kMetreDecimals);
  if (grid != nullptr) {
    const GeodeticPoint p = grid->ToGeodetic(row.state.head<3>());
    Field(line, p.lon_deg, kDegreeDecimals);
    Field(line, p.lat_deg, kDegreeDecimals);
    Field(line, p.alt_m, kMetreDecimals);
  } else {
    *line += ",,,";
  }
  Field(line, row.mu(0), kProbabilityDecimals);
  Field(line, row.mu(1), kProbabilityDecimals);
}

void AppendEstimateLine(std::string* line, const EstimateColumns& columns,
                        const std::string& icao24, const EstimateRow& row,
                        const CartesianSample& s, const GaussKrugerGrid* grid,
                        const double* sigmas, int segment) {
  if (columns.with_icao24) *line += icao24 + ",";
  AppendEstimateFields(line, row, grid);
  if (columns.has_sigmas) {
    for (int i = 0; i < kThetaSize; ++i) {
      line->push_back(',');
      AppendSignificantNumber(line, sigmas != nullptr ? sigmas[i] : kNaN,
                              kSigmaSignificantDigits);
    }
  }
  if (columns.has_truth) {
    for (int i = 0; i < 3; ++i) Field(line, s.has_truth ? s.truth(i) : kNaN, kMetreDecimals);
  }
  if (columns.has_noise) {
    Field(line, s.noise_sigma_h_m, kMetreDecimals);
    Field(line, s.noise_sigma_v_m, kMetreDecimals);
    Field(line, s.noise_sigma_vel_mps, kMetreDecimals);
  }
  AppendAnalysisFields(line, row, segment);
  AppendRecordFields(line, s.callsign, row.t_s, columns.unix_time, grid);
  line->push_back('\n');
}

void WriteEstimateCsv(std::ostream& out, const std::vector<EstimateTrack>& tracks,
                      bool with_icao24) {
  bool has_sigmas = false;
  bool has_truth = false;
  bool has_noise = false;
  for (const EstimateTrack& t : tracks) {
    if (t.progress != nullptr) {
      // An empty run has no rows to add columns for, and publishing none says nothing
      // about its has_sigmas; otherwise the first row's publication does.
      if (t.track->samples.empty()) continue;
      t.progress->WaitFor(1);
    }
    has_sigmas = has_sigmas || t.run->has_sigmas;
    for (const CartesianSample& s : t.track->samples) {
      has_truth = has_truth || s.has_truth;
      has_noise = has_noise || s.has_noise_sigma;
    }
  }
  // Every track of one input shares its clock.
  const bool unix_time = !tracks.empty() && tracks.front().track->unix_time;
  const EstimateColumns columns{with_icao24, has_sigmas, has_truth, has_noise, unix_time};
  const std::string header = EstimateCsvHeader(with_icao24, has_sigmas, has_truth, has_noise);
  out << header << "\n";
  // Rows are appended to one buffer that goes to the stream in blocks of ~1 MB: one
  // stream call and one write(2) per block instead of a stream insertion per row.
  constexpr size_t kBlockBytes = size_t{1} << 20;
  std::string line;
  line.reserve(kBlockBytes + 4096);
  std::map<std::string, int> next_segment;  // per icao24 ("" without)
  for (const EstimateTrack& t : tracks) {
    int& segment_counter = next_segment[with_icao24 ? t.track->icao24 : std::string()];
    int segment = -1;
    const size_t n = t.track->samples.size();
    size_t ready = t.progress != nullptr ? 0 : n;  // rows that may be read
    if (t.progress == nullptr && t.run->rows.size() != n) {
      throw std::logic_error("estimate CSV: a run's rows do not match its track's samples");
    }
    for (size_t k = 0; k < n; ++k) {
      if (k == ready) ready = t.progress->WaitFor(k + 1);
      const EstimateRow& row = t.run->rows[k];
      const CartesianSample& s = t.track->samples[k];
      if (line.size() >= kBlockBytes) {
        out.write(line.data(), static_cast<std::streamsize>(line.size()));
        line.clear();
      }
      if (k == 0 || row.reinitialised) segment = segment_counter++;
      AppendEstimateLine(&line, columns, t.track->icao24, row, s, t.grid,
                         t.run->has_sigmas ? t.run->sigmas[k].data() : nullptr, segment);
    }
  }
  out.write(line.data(), static_cast<std::streamsize>(line.size()));
}

}  // namespace adsbtrack
