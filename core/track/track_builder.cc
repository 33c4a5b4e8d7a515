#include "core/track/track_builder.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "core/util/errors.h"
#include "core/util/two_halves.h"

namespace adsbtrack {

GaussKrugerGrid MakeGrid(const Flight& flight, const GridChoice& choice) {
  if (flight.messages.empty()) throw std::invalid_argument("MakeGrid: empty flight");
  const AdsbMessage& first = flight.messages.front();
  const double central_meridian_deg = choice.central_meridian_deg.value_or(first.lon_deg);
  const GeodeticPoint origin =
      choice.origin.value_or(GeodeticPoint{first.lat_deg, first.lon_deg, 0.0});
  return GaussKrugerGrid(central_meridian_deg, origin);
}

bool GridHolds(const GaussKrugerGrid& grid, const Flight& flight) {
  for (const AdsbMessage& m : flight.messages) {
    double offset_deg = std::fmod(std::fabs(m.lon_deg - grid.central_meridian_deg()), 360.0);
    offset_deg = std::min(offset_deg, 360.0 - offset_deg);
    if (!(offset_deg <= kMaxGridLongitudeOffsetDeg)) return false;
  }
  return true;
}

GaussKrugerGrid GridForTrack(const GaussKrugerGrid& shared, const Flight& flight, bool* own) {
  *own = !flight.messages.empty() && !GridHolds(shared, flight);
  return *own ? MakeGrid(flight, GridChoice()) : shared;
}

CartesianSample ToCartesianSample(const AdsbMessage& m, const GaussKrugerGrid& grid,
                                  VelocityForm form, const std::string& source) {
  const bool paper_form = form == VelocityForm::kSpeedHeadingPitch;
  CartesianSample s;
  s.t_s = m.t_s;
  s.source_line = m.source_line;
  s.callsign = m.callsign;
  const GridFix fix = grid.ToGridFix({m.lat_deg, m.lon_deg, m.alt_m});
  s.obs.head<3>() = fix.position_m;
  s.obs.tail<3>() =
      paper_form ? GaussKrugerGrid::VelocityFromSpeedHeadingPitch(fix, m.speed_mps,
                                                                  m.heading_deg, m.pitch_deg)
                 : GaussKrugerGrid::VelocityFromGroundSpeedTrackVrate(
                       fix, m.speed_mps, m.heading_deg, m.vrate_mps);
  if (m.has_truth) {
    s.has_truth = true;
    const GridFix truth = grid.ToGridFix({m.true_lat_deg, m.true_lon_deg, m.true_alt_m});
    s.truth.head<3>() = truth.position_m;
    if (std::isfinite(m.true_speed_mps) && std::isfinite(m.true_heading_deg) &&
        std::isfinite(m.true_pitch_deg)) {
      s.truth.tail<3>() = GaussKrugerGrid::VelocityFromSpeedHeadingPitch(
          truth, m.true_speed_mps, m.true_heading_deg, m.true_pitch_deg);
    }
  }
  // Transverse Mercator diverges 90 deg of longitude from the central meridian, and the
  // optional truth speed has no upper limit: a value with no finite grid image is bad
  // input, never a NaN or Inf handed to the filter. A velocity the message does not carry
  // (NaN speed and heading, or NaN vertical rate: a feed row kept for its position) stays
  // NaN: unobserved (core/estimation/imm_filter.h).
  const bool horizontal_reported = std::isfinite(m.speed_mps) && std::isfinite(m.heading_deg);
  const bool vertical_reported = paper_form ? horizontal_reported && std::isfinite(m.pitch_deg)
                                            : std::isfinite(m.vrate_mps);
  const bool velocity_projects = (!horizontal_reported || s.obs.segment<2>(3).allFinite()) &&
                                 (!vertical_reported || std::isfinite(s.obs(5)));
  const char* unprojectable = !s.obs.head<3>().allFinite()     ? "lon_deg"
                              : !velocity_projects             ? "speed_mps"
                              : !s.truth.head<3>().allFinite() ? "true_lon_deg"
                              : !s.truth.tail<3>().allFinite() ? "true_speed_mps"
                                                               : nullptr;
  if (unprojectable != nullptr) {
    throw InputError(source, m.source_line, unprojectable,
                     "no finite image in the grid (too far from its central meridian, or "
                     "too large)");
  }
  s.has_noise_sigma = m.has_noise_sigma;
  s.noise_sigma_h_m = m.noise_sigma_h_m;
  s.noise_sigma_v_m = m.noise_sigma_v_m;
  s.noise_sigma_vel_mps = m.noise_sigma_vel_mps;
  return s;
}

CartesianTrack ToCartesianTrack(const Flight& flight, const GaussKrugerGrid& grid) {
  CartesianTrack track;
  track.source = flight.source;
  track.icao24 = flight.icao24;
  track.geodetic = true;
  track.unix_time = flight.unix_time;
  const size_t n = flight.messages.size();
  track.samples.resize(n);
  // Messages are independent: a long flight is converted in two halves on two threads.
  // The error reported is still the first bad message in file order.
  ForTwoHalves(n, kTwoHalvesFrom, [&](size_t begin, size_t end, int) {
    for (size_t k = begin; k < end; ++k) {
      track.samples[k] =
          ToCartesianSample(flight.messages[k], grid, flight.velocity_form, flight.source);
    }
  });
  return track;
}

}  // namespace adsbtrack
