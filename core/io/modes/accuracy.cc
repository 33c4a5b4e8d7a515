#include "core/io/modes/accuracy.h"

#include <array>

namespace adsbtrack::modes {
namespace {

constexpr double kMetresPerNm = 1852.0;
constexpr double kUnknown = 0.0;  // table entry for "no value"

// Indexed by category.
constexpr std::array<double, 12> kEpuM = {
    kUnknown,           10.0 * kMetresPerNm, 4.0 * kMetresPerNm, 2.0 * kMetresPerNm,
    1.0 * kMetresPerNm, 0.5 * kMetresPerNm,  0.3 * kMetresPerNm, 0.1 * kMetresPerNm,
    0.05 * kMetresPerNm, 30.0,               10.0,               3.0};
constexpr std::array<double, 10> kRcuM = {
    kUnknown,           10.0 * kMetresPerNm, 5.0 * kMetresPerNm,  1.0 * kMetresPerNm,
    0.5 * kMetresPerNm, 0.25 * kMetresPerNm, 0.1 * kMetresPerNm,  0.05 * kMetresPerNm,
    10.0,               3.0};
constexpr std::array<double, 5> kHfomrMps = {kUnknown, 10.0, 3.0, 1.0, 0.3};

template <std::size_t N>
std::optional<double> Lookup(const std::array<double, N>& table, int category) {
  if (category < 0 || static_cast<std::size_t>(category) >= N) return std::nullopt;
  const double value = table[static_cast<std::size_t>(category)];
  if (value == kUnknown) return std::nullopt;
  return value;
}

std::optional<double> ToSigma(std::optional<double> bound) {
  if (!bound) return std::nullopt;
  return *bound / kHorizontal95ToSigma;
}

}  // namespace

std::optional<double> EpuFromNacpM(int nac_p) { return Lookup(kEpuM, nac_p); }
std::optional<double> RcuFromNucpM(int nuc_p) { return Lookup(kRcuM, nuc_p); }
std::optional<double> HfomrFromNacvMps(int nac_v) { return Lookup(kHfomrMps, nac_v); }
std::optional<double> SigmaFromNacpM(int nac_p) { return ToSigma(EpuFromNacpM(nac_p)); }
std::optional<double> SigmaFromNucpM(int nuc_p) { return ToSigma(RcuFromNucpM(nuc_p)); }
std::optional<double> SigmaFromNacvMps(int nac_v) { return ToSigma(HfomrFromNacvMps(nac_v)); }

std::optional<int> NucpFromTypeCode(int type_code) {
  if (type_code >= 9 && type_code <= 18) return 18 - type_code;
  if (type_code == 20) return 9;
  if (type_code == 21) return 8;
  if (type_code == 22) return 0;
  return std::nullopt;
}

std::optional<int> NicFromTypeCode(int type_code, int version, bool nic_supplement_a,
                                   bool nic_supplement_b) {
  if (version != 1 && version != 2) return std::nullopt;
  const bool a = nic_supplement_a;
  // Version 1 has one supplement; read it as version 2's A = B.
  const bool b = version == 2 ? nic_supplement_b : a;
  switch (type_code) {
    case 9: return 11;
    case 10: return 10;
    case 11:
      if (a == b) return a ? 9 : 8;
      return std::nullopt;
    case 12: return 7;
    case 13:
      if (a && !b) return std::nullopt;
      return 6;
    case 14: return 5;
    case 15: return 4;
    case 16:
      if (a == b) return a ? 3 : 2;
      return std::nullopt;
    case 17: return 1;
    case 18: return 0;
    case 20: return 11;
    case 21: return 10;
    case 22: return 0;
    default: return std::nullopt;
  }
}

std::optional<double> HorizontalPositionSigmaM(const Accuracy& accuracy) {
  if (accuracy.version == 0) return accuracy.nuc_p ? SigmaFromNucpM(*accuracy.nuc_p) : std::nullopt;
  if (accuracy.nac_p) return SigmaFromNacpM(*accuracy.nac_p);
  if (!accuracy.version && accuracy.nuc_p) return SigmaFromNucpM(*accuracy.nuc_p);
  return std::nullopt;
}

std::optional<double> HorizontalVelocitySigmaMps(const Accuracy& accuracy) {
  if (!accuracy.nac_v) return std::nullopt;
  return SigmaFromNacvMps(*accuracy.nac_v);
}

BroadcastSigmas BroadcastSigmasOf(const Accuracy& accuracy) {
  BroadcastSigmas sigmas;
  if (const std::optional<double> sigma_m = HorizontalPositionSigmaM(accuracy)) {
    // HorizontalPositionSigmaM took NUCp exactly when version 0, or no version and no NACp.
    const bool nuc = accuracy.version == 0 || (!accuracy.version && !accuracy.nac_p);
    sigmas.position.category = nuc ? BroadcastCategory::kNucp : BroadcastCategory::kNacp;
    sigmas.position.value = nuc ? *accuracy.nuc_p : *accuracy.nac_p;
    sigmas.position.sigma = *sigma_m;
  }
  if (const std::optional<double> sigma_mps = HorizontalVelocitySigmaMps(accuracy)) {
    sigmas.velocity.category =
        accuracy.version == 0 ? BroadcastCategory::kNucr : BroadcastCategory::kNacv;
    sigmas.velocity.value = *accuracy.nac_v;
    sigmas.velocity.sigma = *sigma_mps;
  }
  return sigmas;
}

}  // namespace adsbtrack::modes
