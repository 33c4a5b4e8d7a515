"""What the analysis scripts read, and the local frame they measure in.

- read_csv_with: a CSV that must have some columns, some of them numbers; a file without them
  ends the script with its name and the missing columns, and a field that is not a number
  with the file, its line and the column (status 1), before anything is printed.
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


def read_csv_with(path, columns, what, numeric=(), **read_options):
    """The CSV at `path` (pandas.read_csv with `read_options`); exits with status 1 naming the
    file and the missing columns when it lacks any of `columns` (`what` says what the file
    should have been), or naming the file, the line and the column of the first field of a
    `numeric` column that is neither empty nor a number. Those columns come back as floats."""
    frame = pd.read_csv(path, **read_options)
    missing = [c for c in columns if c not in frame.columns]
    if missing:
        sys.exit(f"{path}: not {what}: missing column(s) {', '.join(missing)}")
    for column in numeric:
        values = pd.to_numeric(frame[column], errors="coerce")
        bad = np.flatnonzero(values.isna().to_numpy() & frame[column].notna().to_numpy())
        if len(bad):
            row = int(bad[0])
            where = _file_line(path, row, read_options.get("comment"))
            sys.exit(f"{path}:{where}: {column}: not a number: {frame[column].iloc[row]!r}")
        frame[column] = values.astype(float)
    return frame


def _file_line(path, row, comment):
    """The line of `path` that holds data row `row` (0: the first after the header), as
    pandas counts rows: blank lines and, with `comment`, comment lines skipped."""
    lines = []
    with open(path, encoding="utf-8", errors="replace") as handle:
        for number, text in enumerate(handle, 1):
            body = text.split(comment, 1)[0] if comment else text
            if body.strip():
                lines.append(number)
    return lines[row + 1] if row + 1 < len(lines) else f"data row {row + 1}"


def read_fixes(path, extra_columns=()):
    """The fixes of the OpenSky CSV at `path` (read_csv_with: REQUIRED_COLUMNS and
    `extra_columns`)."""
    columns = REQUIRED_COLUMNS + tuple(extra_columns)
    numeric = [c for c in columns if c != "icao24"]
    return airborne_fixes(read_csv_with(path, columns, "OpenSky state vectors", numeric))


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
