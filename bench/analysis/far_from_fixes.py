#!/usr/bin/env python3
"""Estimates farther from an aircraft's own fixes than 1 km, and whether those fixes were possible.

usage: far_from_fixes.py OPENSKY.csv ESTIMATES.csv

OPENSKY.csv: the recording (OpenSky state vectors: icao24, lat, lon, lastposupdate, velocity,
onground); ESTIMATES.csv: `adsbtrack filter` (or `--smooth`) run on it (icao24, t_s, lon_deg,
lat_deg, segment). A fix is a distinct `lastposupdate` of an aircraft's rows in the air.

For each estimate row at t, its horizontal distance to the aircraft's raw polyline within 60 s
(the segments between consecutive fixes with times in [t - 60, t + 60]; one fix: the distance
to it), in local east-north metres (R = 6,371,000 m). A row farther than 1 km is counted, and
it is put down to an impossible fix when the fix at t is one. A step between consecutive
fixes (dt s apart, at most 60 s) is impossible when its mean speed differs from the reported
velocity at either end by more than
    A dt / 2 + 2 SIGMA / dt   (m/s),   A = 10 m/s^2, SIGMA = 50 m:
no aircraft changes its speed at 1 g for the whole interval, and two fixes' own noise moves
the mean speed by at most about 2 SIGMA / dt. A fix is impossible when every step it has is
(both, inside a run; its one step, at a run's first or last fix): a stale position repeated
under a new stamp, a position stamped well before or after it was measured.

The same bound holds for the velocity as a vector: the mean velocity of a step of a path whose
acceleration is at most A differs from its velocity at either end by at most A dt / 2. A fix is
impossible too when every step it has misses the reported velocity vectors (speed and heading)
by more than the limit above, while a step next to those (into its neighbour before, or out of
its neighbour after) meets them, so that the reported velocity is the fixes' own. This catches
a fix thrown across the track and back, whose steps keep a plausible speed; a heading that is
not the track's (a broken heading column) makes no fix impossible.

Printed: the rows with a polyline, the rows farther than 1 km, those at an impossible fix (and
how many of them the speed rule alone finds), the aircraft, and the five farthest.
"""
import sys

import numpy as np

from analysis_inputs import east_north_m, read_csv_with, read_fixes

WINDOW_S = 60.0
FAR_M = 1000.0
MAX_ACCELERATION_MPS2 = 10.0
SIGMA_M = 50.0


def segment_distance(px, py, ax, ay, bx, by):
    dx, dy = bx - ax, by - ay
    length2 = dx * dx + dy * dy
    along = (px - ax) * dx + (py - ay) * dy
    u = np.where(length2 > 0, along / np.where(length2 > 0, length2, 1.0), 0.0)
    u = np.clip(u, 0.0, 1.0)
    return np.hypot(ax + u * dx - px, ay + u * dy - py)


def impossible_fixes(t, x, y, speed, heading_deg):
    """Per fix: whether it is impossible by the speed rule, and whether by the velocity rule
    (the module's rules)."""
    dt = np.diff(t)
    heading = np.radians(heading_deg)
    vx, vy = speed * np.sin(heading), speed * np.cos(heading)
    with np.errstate(invalid="ignore", divide="ignore"):
        mx, my = np.diff(x) / dt, np.diff(y) / dt
        allowed = 0.5 * MAX_ACCELERATION_MPS2 * dt + 2.0 * SIGMA_M / dt
        step = (dt > 0) & (dt <= WINDOW_S)
        moved = np.hypot(mx, my)
        off_speed = np.fmax(np.abs(moved - speed[:-1]), np.abs(moved - speed[1:]))
        off_velocity = np.fmax(np.hypot(mx - vx[:-1], my - vy[:-1]),
                               np.hypot(mx - vx[1:], my - vy[1:]))
        bad_speed = step & (off_speed > allowed)
        bad_velocity = step & (off_velocity > allowed)
        good_velocity = step & (off_velocity <= allowed)
    n = len(t)
    by_speed = np.zeros(n, dtype=bool)
    by_velocity = np.zeros(n, dtype=bool)
    for k in range(n):
        steps = [j for j in (k - 1, k) if 0 <= j < n - 1 and step[j]]
        if not steps:
            continue
        by_speed[k] = all(bad_speed[j] for j in steps)
        confirmed = any(good_velocity[j] for j in (k - 2, k + 1) if 0 <= j < n - 1)
        by_velocity[k] = confirmed and all(bad_velocity[j] for j in steps)
    return by_speed, by_velocity


def main(argv):
    if len(argv) != 2:
        print("usage: far_from_fixes.py OPENSKY.csv ESTIMATES.csv", file=sys.stderr)
        return 2
    fixes = read_fixes(argv[0], ("heading",))
    estimates = read_csv_with(argv[1], ("icao24", "t_s", "lon_deg", "lat_deg"),
                              "an adsbtrack estimate CSV", ("t_s", "lon_deg", "lat_deg"))
    rows, far = 0, []
    for icao24, e in estimates.groupby("icao24"):
        r = fixes[fixes["icao24"] == icao24]
        if r.empty:
            continue
        lat0, lon0 = r["lat"].mean(), r["lon"].mean()
        rx, ry = east_north_m(r["lat"].to_numpy(), r["lon"].to_numpy(), lat0, lon0)
        rt = r["lastposupdate"].to_numpy()
        speed = r["velocity"].to_numpy()
        by_speed, by_velocity = impossible_fixes(rt, rx, ry, speed, r["heading"].to_numpy())
        bad_fix = by_speed | by_velocity
        ex, ey = east_north_m(e["lat_deg"].to_numpy(), e["lon_deg"].to_numpy(), lat0, lon0)
        for t, x, y in zip(e["t_s"].to_numpy(), ex, ey):
            near = np.where(np.abs(rt - t) <= WINDOW_S)[0]
            if len(near) == 0:
                continue
            rows += 1
            if len(near) == 1:
                d = np.hypot(rx[near[0]] - x, ry[near[0]] - y)
            else:
                a, b = near[:-1], near[1:]
                d = segment_distance(x, y, rx[a], ry[a], rx[b], ry[b]).min()
            if d <= FAR_M:
                continue
            k = np.searchsorted(rt, t)
            at_fix = k < len(rt) and rt[k] == t
            impossible = at_fix and bool(bad_fix[k])
            far.append((d, icao24, t, impossible, at_fix and bool(by_speed[k])))
    far.sort(reverse=True)
    print(f"rows with a polyline: {rows}")
    print(f"farther than 1 km: {len(far)} (at an impossible fix: {sum(f[3] for f in far)};"
          f" by the speed rule alone: {sum(f[4] for f in far)}),"
          f" aircraft: {len(set(f[1] for f in far))}")
    for d, icao24, t, impossible, _ in far[:5]:
        print(f"  {icao24} t={t:.0f}: {d:.0f} m{' (impossible fix)' if impossible else ''}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
