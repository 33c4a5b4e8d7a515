"""The fixes of OpenSky state vectors and a local east-north frame, for the analysis scripts.

A fix is a distinct `lastposupdate` of an aircraft's rows in the air (docs/crossval.md): rows
on the ground or without a position are dropped, and rows repeating a position time are one.
"""
import numpy as np

EARTH_RADIUS_M = 6371000.0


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
