// The figures over time of one aircraft of `plot --estimates` (estimate_rows.h), every
// segment on one time axis: each line breaks between segments, and the gaps between
// segments are shaded grey.
//   AltitudeFigure    z: raw, truth, the estimate and its +-2 sigma_z_m band;
//   SpeedFigure       ground speed hypot(vx, vy) and vertical rate vz of the estimate;
//   NisFigure         the per-step NIS (column nis) on a log axis against the two-sided
//                     95 % band of chi-square with 6 degrees of freedom, [1.237, 14.449],
//                     with the fraction inside;
//   ModeFigure        mu_cv and mu_cj;
//   InnovationFigure  innov_x_m .. innov_vz_mps, one panel per axis; a panel whose extremes
//                     lie far outside its central 99 % shows that range and says how many
//                     steps are off the axis.
// Time axes are UTC clock times (tick_formats.h) with the date in the axis label, when the
// aircraft's t_s are UNIX seconds (IsUnixClockTime); otherwise t_s in seconds as in the file.
// Quantities are in the units of `units` (units.h), named in the axis labels.
#pragma once

#include <string>

#include "plots/axes.h"
#include "plots/estimate_maps.h"
#include "plots/estimate_rows.h"
#include "plots/units.h"

namespace adsbtrack {
namespace plots {

// The two-sided 95 % interval of chi-square with 6 degrees of freedom (the 2.5 % and
// 97.5 % quantiles, e.g. Abramowitz & Stegun 1964, table 26.8).
inline constexpr double kChiSquare6Lower95 = 1.2373442;
inline constexpr double kChiSquare6Upper95 = 14.449375;

Figure AltitudeFigure(const AircraftRows& aircraft, const RawFixes* raw, UnitSystem units,
                      const std::string& name);
Figure SpeedFigure(const AircraftRows& aircraft, UnitSystem units, const std::string& name);
Figure NisFigure(const AircraftRows& aircraft, const std::string& name);
Figure ModeFigure(const AircraftRows& aircraft, const std::string& name);
Figure InnovationFigure(const AircraftRows& aircraft, UnitSystem units, const std::string& name);

}  // namespace plots
}  // namespace adsbtrack
