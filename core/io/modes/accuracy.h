// The ADS-B accuracy categories of an aircraft and the standard deviations they imply, for
// the filter's measurement noise.
//
// Position, versions 1 and 2: NACp (TC 31, TC 29) -> EPU, the 95 % bound on the horizontal
// position error (DO-260B NACp table):
//   NACp  11   10   9    8      7      6      5    4     3     2     1      0, 12-15
//   EPU   3 m  10   30   92.6   185.2  555.6  926  1852  3704  7408  18520  unknown
//   (0.05 NM = 92.6 m, 0.1 NM = 185.2 m, 0.3 NM, 0.5 NM, 1 NM, 2 NM, 4 NM, 10 NM)
// Position, version 0: NUCp, implied by the position's type code (DO-260 NUCp table):
//   TC    9, 20  10, 21  11    12     13   14   15    16    17     18, 22
//   NUCp  9      8       7     6      5    4    3     2     1      0
//   RCu   3 m    10      92.6  185.2  463  926  1852  9260  18520  unknown  (95 % radius)
//   HPL   7.5 m  25      185.2 370.4  926  1852 3704  18520 37040  unknown  (integrity limit)
// Velocity: NACv (versions 1, 2) or NUCr (version 0), TC 19 ME bits 11-13, the same scale:
//   NACv  1       2      3      4        0, 5-7
//   HFOMr 10 m/s  3 m/s  1 m/s  0.3 m/s  unknown  (95 % bound, horizontal velocity error)
// NIC (versions 1, 2), the containment-radius category: from the type code and the NIC
// supplements (A: TC 31; B: ME bit 8 of the position, version 2), an integrity bound, not an
// accuracy: reported, no sigma drawn from it.
//   TC 9: 11, 10: 10, 11: 9 (A = 1 [and B = 1 in v2]) or 8 (A = 0 [B = 0]), 12: 7, 13: 6,
//   14: 5, 15: 4, 16: 3 (A = 1 [B = 1]) or 2 (A = 0 [B = 0]), 17: 1, 18: 0, 20: 11, 21: 10,
//   22: 0. Version 2 combinations the table does not list (TC 11/16 with A != B, TC 13 with
//   A = 1, B = 0) give no NIC.
//
// Sigma from a 95 % horizontal bound R: for a circular two-dimensional Gaussian error with
// standard deviation sigma per axis, P(|e| <= R) = 1 - exp(-R^2 / (2 sigma^2)) = 0.95, so
//   sigma_horizontal_m = R / sqrt(-2 ln 0.05) = R / 2.4477   (east and north alike),
// and likewise sigma_velocity_mps (per horizontal axis) from HFOMr. Category 0, reserved
// values and unknown categories give no value (nullopt).
//
// Which category applies: DO-260B has receivers read an aircraft as version 0 until an
// operational status (TC 31) says otherwise. HorizontalPositionSigmaM uses NUCp for version
// 0, NACp for versions 1 and 2; before any TC 31, NACp if a TC 29 (sent by version 2 only)
// gave one, else NUCp.
//
// References: RTCA DO-260B (2009), NACp, NACv and NIC tables; RTCA DO-260 (2000), NUCp and
// NUCr tables; both restated in J. Sun, The 1090 MHz Riddle (2nd ed., 2021), "Uncertainty
// and accuracy".
//
// WARNING 1: EPU, RCu and HFOMr are upper bounds of a category ("< 10 m"), so the sigmas
//   are upper bounds too; a GNSS receiver usually does better than its category.
// WARNING 2: for version 0 the RCu is the containment radius of the navigation solution
//   (95 %), not a measured accuracy; treat its sigma as coarse.
#pragma once

#include <optional>

#include "core/track/broadcast_sigmas.h"

namespace adsbtrack::modes {

// sqrt(-2 ln 0.05): the 95 % radius of a circular 2-D Gaussian, in standard deviations.
inline constexpr double kHorizontal95ToSigma = 2.4477468306808164;

// The bounds of the tables above; nullopt for 0, reserved or out-of-range categories.
std::optional<double> EpuFromNacpM(int nac_p);
std::optional<double> RcuFromNucpM(int nuc_p);
std::optional<double> HfomrFromNacvMps(int nac_v);
// The same divided by kHorizontal95ToSigma.
std::optional<double> SigmaFromNacpM(int nac_p);
std::optional<double> SigmaFromNucpM(int nuc_p);
std::optional<double> SigmaFromNacvMps(int nac_v);

// NUCp of an airborne position type code (9-18, 20-22); nullopt for other codes.
std::optional<int> NucpFromTypeCode(int type_code);
// NIC of an airborne position type code for ADS-B version 1 or 2 (table above);
// `nic_supplement_b` is ignored in version 1. nullopt for other codes or versions.
std::optional<int> NicFromTypeCode(int type_code, int version, bool nic_supplement_a,
                                   bool nic_supplement_b);

// An aircraft's latest categories; nullopt: not heard yet.
struct Accuracy {
  std::optional<int> version;        // ADS-B version from TC 31: 0, 1 or 2
  std::optional<int> nuc_p;          // from the latest position, unless version is 1 or 2
  std::optional<int> nic;            // from the latest position, version 1 or 2 only
  std::optional<int> nac_p;          // latest TC 31 (version 1, 2) or TC 29
  std::optional<int> nac_v;          // latest TC 19 (NUCr in version 0)
  std::optional<int> sil;            // TC 31 or TC 29
  std::optional<bool> sil_per_sample;   // SIL supplement (version 2)
  std::optional<int> gva;            // TC 31, version 2
  std::optional<int> baq;            // TC 31, version 1
  std::optional<bool> nic_baro;      // TC 31 or TC 29
  std::optional<bool> nic_supplement_a;  // TC 31
};

// Per-axis horizontal position sigma, m, by the rule above; nullopt when unknown.
std::optional<double> HorizontalPositionSigmaM(const Accuracy& accuracy);
// Per-axis horizontal velocity sigma, m/s, from NACv / NUCr; nullopt when unknown.
std::optional<double> HorizontalVelocitySigmaMps(const Accuracy& accuracy);

// The two sigmas above with the category each came from (core/track/broadcast_sigmas.h):
// position NUCp or NACp by the rule above, velocity NUCr for version 0, else NACv.
BroadcastSigmas BroadcastSigmasOf(const Accuracy& accuracy);

}  // namespace adsbtrack::modes
