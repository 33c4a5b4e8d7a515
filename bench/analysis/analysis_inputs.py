"""What the analysis scripts read, and the local frame they measure in.

- read_csv_with: a CSV that must have some columns; a file without them ends the script with
  its name and the missing columns (status 1), before anything is printed.
- read_fixes: the fixes of OpenSky state vectors. A fix is a distinct `lastposupdate` of an
  aircraft's rows in the air (docs/crossval.md): rows on the ground or without a position are
  dropped, and rows repeating a position time are one.
- east_north_m: metres east and north of a point.
"""
import sys

import numpy as np
import pandas as pd

EARTH_RADIUS_M = 6371000.0


REQUIRED_COLUMNS = ("icao24", "lat", "lon", "lastposupdate", "velocity")


def read_csv_with(path, columns, what, **read_options):
    """The CSV at `path` (pandas.read_csv with `read_options`); exits with status 1 naming the
    file and the missing columns when it lacks any of `columns` (`what` says what the file
    should have been)."""
    frame = pd.read_csv(path, **read_options)
    missing = [c for c in columns if c not in frame.columns]
    if missing:
        sys.exit(f"{path}: not {what}: missing column(s) {', '.join(missing)}")
    return frame


def read_fixes(path, extra_columns=()):
    """The fixes of the OpenSky CSV at `path` (read_csv_with: REQUIRED_COLUMNS and
    `extra_columns`)."""
    columns = REQUIRED_COLUMNS + tuple(extra_columns)
    return airborne_fixes(read_csv_with(path, columns, "OpenSky state vectors"))


def airborne_fixes(frame):
    """The rows of `frame` (one aircraft, or several) that are fixes, in time order."""
    if "onground" in frame:
        frame = frame[frame["onground"].astype(str).str.upper() != "TRUE"]
    frame = frame.dropna(subset=["lat", "lon", "lastposupdate"])
    return frame.drop_duplicates(["icao24", "lastposupdate"]).sort_values("lastposupdate")


def east_north_m(lat_deg, lon_deg, lat0_deg, lon0_deg):
    """(x, y) in metres east and north of (lat0, lon0), on a sphere of EARTH_RADIUS_M with the
    east scale of lat0: good for distances between nearby points of one aircraft."""
    lat0 = np.radians(lat0_deg)
    x = EARTH_RADIUS_M * np.cos(lat0) * (np.radians(lon_deg) - np.radians(lon0_deg))
    y = EARTH_RADIUS_M * (np.radians(lat_deg) - lat0)
    return x, y
