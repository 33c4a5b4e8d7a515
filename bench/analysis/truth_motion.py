#!/usr/bin/env python3
"""How the truth of a development flight moves, along and across its track.

usage: truth_motion.py FLIGHT.csv [FLIGHT.csv ...]

For each flight CSV with truth columns (true_lon_deg, true_lat_deg; docs/interfaces.md), the
acceleration the truth's own positions imply at each interior fix k, from the divided second
difference of three consecutive fixes (local east-north metres, R = 6,371,000 m):
    a_k = 2 ((p_{k+1} - p_k) / dt_f - (p_k - p_{k-1}) / dt_b) / (dt_b + dt_f)   (m/s^2),
split on the direction of the central chord p_{k+1} - p_{k-1} into along and across the
track; fixes slower than 20 m/s or with an interval outside (0, 30] s are left out. Printed per
flight: the median interval, the RMS of a along and across, the share of fixes with
|a_along| > 3 m/s^2, and the lag-1 correlation of a_along.

An aircraft's along-track acceleration stays within a few m/s^2 and changes slowly; white
errors in the times of the fixes (a position stamped up to a second after it was measured)
give large along-track accelerations of alternating sign (lag-1 correlation toward -2/3, that
of the second difference of white noise), and a smoothed version of them a positive one.
"""
import math
import sys

import numpy as np

from analysis_inputs import read_csv_with

EARTH_RADIUS_M = 6371000.0


def motion(path):
    columns = ("t_s", "true_lon_deg", "true_lat_deg")
    d = read_csv_with(path, columns, "a flight CSV with truth", columns, comment="#")
    t = d["t_s"].to_numpy(float)
    lat = np.radians(d["true_lat_deg"].to_numpy(float))
    lon = np.radians(d["true_lon_deg"].to_numpy(float))
    # Steps in local east-north metres at each step's mid latitude.
    dx = EARTH_RADIUS_M * np.cos(0.5 * (lat[1:] + lat[:-1])) * np.diff(lon)
    dy = EARTH_RADIUS_M * np.diff(lat)
    dt = np.diff(t)
    dt_b, dt_f = dt[:-1], dt[1:]
    ok = (dt_b > 0) & (dt_f > 0) & (dt_b <= 30) & (dt_f <= 30)
    with np.errstate(invalid="ignore", divide="ignore"):
        ax = 2 * (dx[1:] / dt_f - dx[:-1] / dt_b) / (dt_b + dt_f)
        ay = 2 * (dy[1:] / dt_f - dy[:-1] / dt_b) / (dt_b + dt_f)
        vx = (dx[1:] + dx[:-1]) / (dt_b + dt_f)
        vy = (dy[1:] + dy[:-1]) / (dt_b + dt_f)
        speed = np.hypot(vx, vy)
        ok &= speed >= 20.0
        ux, uy = vx / speed, vy / speed
    along = (ax * ux + ay * uy)[ok]
    cross = (ax * uy - ay * ux)[ok]
    lag1 = np.corrcoef(along[:-1], along[1:])[0, 1] if len(along) > 2 else math.nan
    return {
        "interval_s": float(np.median(dt[dt > 0])),
        "fixes": int(ok.sum()),
        "along_rms": float(np.sqrt(np.mean(along**2))),
        "cross_rms": float(np.sqrt(np.mean(cross**2))),
        "above_3": float(np.mean(np.abs(along) > 3.0)),
        "lag1": float(lag1),
    }


def main(paths):
    if not paths:
        print(__doc__.strip().splitlines()[2], file=sys.stderr)
        return 2
    motions = [motion(path) for path in paths]  # every file read before anything is printed
    print("| flight | interval (s) | fixes | along RMS (m/s^2) | across RMS (m/s^2) |"
          " along > 3 m/s^2 | lag-1 along |")
    print("| --- | ---: | ---: | ---: | ---: | ---: | ---: |")
    for path, m in zip(paths, motions):
        name = path.rsplit("/", 1)[-1].rsplit(".", 1)[0]
        print(f"| {name} | {m['interval_s']:.1f} | {m['fixes']} | {m['along_rms']:.2f} |"
              f" {m['cross_rms']:.2f} | {100 * m['above_3']:.0f} % | {m['lag1']:+.2f} |")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
