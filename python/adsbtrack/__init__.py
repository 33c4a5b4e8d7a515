"""adsbtrack from Python: the IMM-KF, its tuners and the simulator on pandas DataFrames.

    import adsbtrack
    estimates = adsbtrack.filter(flight_df)            # traffic's columns, OpenSky's, the CSVs'
    estimates = adsbtrack.filter(flight_df, smooth=True)
    params = adsbtrack.tune(recording_df)              # likelihood without truth, rmse with it
    scores = adsbtrack.crossval(recording_df)          # every method at held-out real fixes
    estimates = adsbtrack.filter(flight_df, params=params)
    flights = adsbtrack.simulate(seed=2024, count=10)  # DataFrames of the simulator's flight CSVs
    model = adsbtrack.load_model("bench/results/model.json")

Input tables (``data``) are pandas DataFrames in one of four layouts, or a file path:
  - traffic's (the ``traffic`` library, pyModeS): ``timestamp`` (datetime64 of any unit, naive
    read as UTC, or tz-aware; or UNIX seconds), ``icao24`` (hex strings), ``latitude``,
    ``longitude`` [deg], ``altitude`` [ft, barometric], ``groundspeed`` [kt], ``track``
    [deg], ``vertical_rate`` [ft/min], optional ``geoaltitude`` [ft] and ``onground``. Rows
    may carry a position, a velocity or both, as traffic's decoders give them: per aircraft,
    each position takes the velocity of the nearest report within ``max_velocity_age_s``
    by the SBS-1 reader's rule (core/io/sbs_merger.h);
  - OpenSky's state-vector columns (``time``, ``icao24``, ``lat``, ``lon``, ``velocity``,
    ``heading``, ``vertrate``, ``baroaltitude``/``geoaltitude``, ...), each row a whole
    state vector as ``adsbtrack filter`` reads the CSV export;
  - the project's flight CSV columns (``t_s, lon_deg, lat_deg, alt_m, speed_mps,
    heading_deg, pitch_deg`` and optional truth), INTERFACES.md;
  - the Cartesian CSV columns (``t, x, y, z, vx, vy, vz``).
Rows are taken per aircraft in time order (a stable sort), whatever the frame's order. A row
that is not used is never dropped silently: the estimates' ``attrs["dropped"]`` counts them by
reason and one ``DroppedRowsWarning`` says so. The columns cross into C++ as numpy arrays and
go through the command line's checks, track building and filter (core/io/ingest.h), so the
estimates are ``adsbtrack filter``'s on the same rows to the last bit (``input_text`` writes
that file), and bad input raises ValueError with the row and column. The C++ code runs
without the GIL; its log goes to the ``logging`` logger ``"adsbtrack"``.
"""

from __future__ import annotations

import errno
import json
import logging
import numbers
import os
import re
import tempfile
import warnings
from typing import Any, Dict, List, Mapping, Optional, Sequence, Tuple, Union

import numpy as np
import pandas as pd

from . import _adsbtrack, _paths

__all__ = ["filter", "tune", "crossval", "simulate", "load_model", "input_text", "Model",
           "DroppedRowsWarning"]

Model = _adsbtrack.Model

#: A table: a DataFrame, or the path of a file the command line reads.
Data = Union[pd.DataFrame, str, "os.PathLike[str]"]
#: Parameters: a dict with the parameters JSON's keys (what ``tune`` returns) or its path.
Params = Union[Mapping[str, Any], str, "os.PathLike[str]"]

_adsbtrack._set_library_dir(
    os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                  _paths.LIBRARY_DIR_FROM_PACKAGE)))

_log = logging.getLogger("adsbtrack")
# glog's severities (INFO, WARNING, ERROR, FATAL) as logging's levels.
_LEVELS = (logging.INFO, logging.WARNING, logging.ERROR, logging.CRITICAL)


def _drain_log() -> None:
    """The C++ code's log messages since the last call, into the "adsbtrack" logger."""
    for severity, file, line, message in _adsbtrack._drain_log():
        level = _LEVELS[min(max(severity, 0), len(_LEVELS) - 1)]
        if _log.isEnabledFor(level):
            _log.log(level, "%s (%s:%d)", message, file, line)


class DroppedRowsWarning(UserWarning):
    """Rows of the input that gave no estimate; ``attrs["dropped"]`` has the counts."""


FOOT_M = 0.3048
KNOT_MPS = 1852.0 / 3600.0
FOOT_PER_MINUTE_MPS = 0.3048 / 60.0
TRAFFIC_COLUMNS = ("timestamp", "latitude", "longitude", "altitude", "groundspeed", "track",
                   "vertical_rate")
OPENSKY_COLUMNS = ("icao24", "lat", "lon", "velocity", "heading", "vertrate")
FLIGHT_COLUMNS = ("t_s", "lon_deg", "lat_deg", "alt_m")
CARTESIAN_COLUMNS = ("t", "x", "y", "z", "vx", "vy", "vz")
# Default of the longest time between a position and the velocity merged with it: the SBS-1
# reader's (core/io/sbs_merger.h, SbsReadOptions::max_velocity_age_s). s.
MAX_VELOCITY_AGE_S = 10.0
# An aircraft address for traffic tables without icao24 in input_text (one aircraft).
_NO_ICAO24 = "000000"


def _layout(frame: pd.DataFrame) -> str:
    columns = set(frame.columns)
    if all(c in columns for c in TRAFFIC_COLUMNS):
        return "traffic"
    if all(c in columns for c in OPENSKY_COLUMNS) and ("time" in columns or
                                                        "lastposupdate" in columns):
        return "opensky"
    if all(c in columns for c in FLIGHT_COLUMNS):
        return "flight"
    if all(c in columns for c in CARTESIAN_COLUMNS):
        return "cartesian"
    raise ValueError(
        "data: a DataFrame with traffic's columns (" + ", ".join(TRAFFIC_COLUMNS) +
        "), OpenSky's state-vector columns (time, " + ", ".join(OPENSKY_COLUMNS) + ", ...), "
        "the flight CSV columns (" + ", ".join(FLIGHT_COLUMNS) + ", ...) or the Cartesian "
        "columns (" + ", ".join(CARTESIAN_COLUMNS) + "); got " + ", ".join(map(str, frame.columns)))


# ---------------------------------------------------------------------------------------------
# Arguments: the command line's flag checks (python/adsbtrack_module.cc mirrors them), after
# the Python types.

def _real(name: str, value: Any) -> float:
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Real):
        raise ValueError("%s must be a number (got %r)" % (name, value))
    return float(value)


def _optional_real(name: str, value: Any) -> Optional[float]:
    return None if value is None else _real(name, value)


def _integer(name: str, value: Any) -> int:
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Integral):
        raise ValueError("%s must be an integer (got %r)" % (name, value))
    return int(value)


def _flag(name: str, value: Any) -> bool:
    if not isinstance(value, (bool, np.bool_)):
        raise ValueError("%s must be True or False (got %r)" % (name, value))
    return bool(value)


def _text(name: str, value: Any) -> str:
    if not isinstance(value, str):
        raise ValueError("%s must be a string (got %r)" % (name, value))
    return value


def _format(value: Optional[str], data: Any) -> str:
    if value is None:
        return "auto"
    value = _text("format", value)
    if isinstance(data, pd.DataFrame) and value != "auto":
        raise ValueError("format applies to a file path; a DataFrame's layout is found from its "
                         "columns (got format=%r)" % value)
    return value


def _params_text(params: Optional[Params], name: str) -> Optional[Tuple[str, str, str]]:
    """(JSON text, the name messages give it, what the metrics say it was) or None."""
    if params is None:
        return None
    if isinstance(params, (str, os.PathLike)):
        path = os.fspath(params)
        with open(path, "r", encoding="utf-8") as handle:
            return handle.read(), path, "file " + path
    if isinstance(params, Mapping):
        return json.dumps(dict(params)), name, "given"
    raise ValueError(name + ": a dict with the parameters JSON's keys or a file path")


def _call(function, *args):
    """A call into C++ whose log is drained into logging whatever happens."""
    try:
        return function(*args)
    finally:
        _drain_log()


# ---------------------------------------------------------------------------------------------
# DataFrame -> arrays (a table spec, python/adsbtrack_module.cc TableFromSpec).

def _floats(frame: pd.DataFrame, column: str, scale: Optional[float] = None) -> np.ndarray:
    """The column as float64 (missing values NaN), times `scale`; ValueError for text."""
    series = frame[column]
    if not pd.api.types.is_numeric_dtype(series) or pd.api.types.is_bool_dtype(series):
        try:
            series = pd.to_numeric(series)
        except (ValueError, TypeError) as error:
            raise ValueError("data: column %s: %s" % (column, error)) from None
    values = series.to_numpy(dtype=np.float64, na_value=np.nan)
    if scale is not None:
        values = values * scale
    return np.ascontiguousarray(values)


_SECONDS_PER_UNIT = {"D": 86400, "h": 3600, "m": 60, "s": 1}
_UNITS_PER_SECOND = {"ms": 10**3, "us": 10**6, "ns": 10**9}


def _datetime_seconds(values: np.ndarray) -> np.ndarray:
    """UNIX seconds of naive datetime64 values of any unit (NaT: NaN), each the nearest
    double to whole seconds plus the fraction."""
    unit, count = np.datetime_data(values.dtype)
    ticks = values.view(np.int64)
    missing = np.isnat(values)
    if unit in _SECONDS_PER_UNIT:
        seconds = ticks.astype(np.float64) * float(_SECONDS_PER_UNIT[unit] * count)
    elif unit in _UNITS_PER_SECOND:
        per_second = _UNITS_PER_SECOND[unit] // count if _UNITS_PER_SECOND[unit] % count == 0 \
            else None
        if per_second is None:
            raise ValueError("timestamp: datetime64 unit %d%s is not supported" % (count, unit))
        whole, fraction = np.divmod(ticks, per_second)
        seconds = whole.astype(np.float64) + fraction.astype(np.float64) / float(per_second)
    else:
        raise ValueError("timestamp: datetime64 unit %s is not supported" % unit)
    seconds[missing] = np.nan
    return seconds


def _numbers_as_text(series: pd.Series) -> bool:
    """Whether a column of objects or text holds numbers only (ints, floats, numeric text;
    missing values aside): UNIX seconds that came through a concat, JSON or a CSV with a
    repeated header, not datetimes to be parsed (which would read 1.5e9 as nanoseconds)."""
    present = series.dropna()
    if present.empty:
        return False
    if any(isinstance(value, (bool, np.bool_)) for value in present):
        return False
    return bool(pd.to_numeric(present, errors="coerce").notna().all())


def _seconds(series: pd.Series, column: str) -> Tuple[np.ndarray, Any]:
    """(UNIX seconds as float64, how the times were given: ("datetime", tz or None),
    ("timedelta", None) or ("seconds", None)). Naive datetimes are UTC; tz-aware ones are
    converted to UTC; durations are seconds from their zero; a column of objects or text is
    seconds when it holds numbers only, else datetimes."""
    if pd.api.types.is_timedelta64_dtype(series):
        return (np.ascontiguousarray(series.dt.total_seconds().to_numpy(
            dtype=np.float64, na_value=np.nan)), ("timedelta", None))
    textual = series.dtype == object or pd.api.types.is_string_dtype(series)
    if not pd.api.types.is_datetime64_any_dtype(series) and textual:
        if _numbers_as_text(series):
            series = pd.to_numeric(series)
        else:
            try:
                series = pd.to_datetime(series.astype(object), utc=True)
            except (ValueError, TypeError, OverflowError) as error:
                raise ValueError("data: column %s: %s" % (column, error)) from None
    if pd.api.types.is_datetime64_any_dtype(series):
        tz = getattr(series.dt, "tz", None)
        if tz is not None:
            series = series.dt.tz_convert("UTC").dt.tz_localize(None)
        return _datetime_seconds(series.to_numpy()), ("datetime", tz)
    try:
        values = pd.to_numeric(series).to_numpy(dtype=np.float64, na_value=np.nan)
    except (ValueError, TypeError) as error:
        raise ValueError("data: column %s: %s" % (column, error)) from None
    return np.ascontiguousarray(values), ("seconds", None)


def _aircraft(series: pd.Series) -> Tuple[np.ndarray, List[str]]:
    """(index per row into the names, -1 where missing; the names). ValueError when pandas
    read the addresses as numbers: "4e0001" is then 40.0, and no number says which text
    it was."""
    codes, uniques = pd.factorize(series, use_na_sentinel=True)
    names = list(uniques)
    bad = [name for name in names if not isinstance(name, str)]
    if bad or (pd.api.types.is_numeric_dtype(series) and len(series)):
        example = bad[0] if bad else series.iloc[0]
        raise ValueError(
            "data: column icao24 holds numbers (%s, e.g. %r): pandas read the hex addresses "
            "as numbers, so \"4e0001\" became 40.0 and \"000040\" 40; read the file with "
            "dtype={\"icao24\": str}" % (series.dtype, example))
    return np.ascontiguousarray(codes, dtype=np.int32), names


_TRUE = {True, 1, "1", "true", "True", "TRUE"}
_FALSE = {False, 0, "0", "false", "False", "FALSE", "", "NA", "null", "NULL"}


def _on_ground(series: pd.Series) -> np.ndarray:
    """1 on the ground, 0 airborne or unknown, -1 not a flag (opensky_reader.h's spellings)."""
    codes, uniques = pd.factorize(series, use_na_sentinel=True)
    flags = np.array([1 if _hashable_in(u, _TRUE) else 0 if _hashable_in(u, _FALSE) else -1
                      for u in uniques] + [0], dtype=np.int8)
    return np.ascontiguousarray(flags[codes])  # code -1 (missing) takes the last entry, 0


def _hashable_in(value: Any, choices: set) -> bool:
    if isinstance(value, str):
        value = value.strip()
    try:
        return value in choices
    except TypeError:
        return False


# The UNIX seconds a datetime64[ns] holds (1677-09-21 to 2262-04-11), inside by a day.
_DATETIME_RANGE_S = (-9.2e9, 9.2e9)


def _check_datetime_range(t_s: np.ndarray, frame: pd.DataFrame, column: str,
                          source: str) -> None:
    """ValueError naming the first row of table `source` whose UNIX seconds no datetime can
    hold: the estimates give an OpenSky table's times back as datetimes."""
    outside = np.flatnonzero(np.isfinite(t_s) & ((t_s < _DATETIME_RANGE_S[0]) |
                                                  (t_s > _DATETIME_RANGE_S[1])))
    if len(outside):
        row = int(outside[0])
        raise ValueError("%s row %d (index %r): %s: %r s is no UNIX time a datetime "
                         "can hold (1677-2262; milliseconds?); %d row(s) are outside"
                         % (source, row, frame.index[row], column, float(t_s[row]),
                            len(outside)))


def _check_one_aircraft(series: pd.Series, layout: str) -> None:
    """ValueError when a flight or Cartesian table's icao24 column names several aircraft:
    such a table is one track (interfaces.md), and its rows would be one aircraft's."""
    names = pd.unique(series.dropna().astype(str).str.strip().str.lower())
    if len(names) > 1:
        raise ValueError("data: a %s table is one aircraft, but column icao24 holds %d (%s): "
                         "filter each on its own (groupby(\"icao24\"))"
                         % (layout, len(names), ", ".join(map(str, names[:3])) +
                            (", ..." if len(names) > 3 else "")))


def _existing(path: Union[str, "os.PathLike[str]"]) -> str:
    """The path as text; FileNotFoundError when there is nothing there ("-" is stdin)."""
    text = os.fspath(path)
    if text != "-" and not os.path.exists(text):
        raise FileNotFoundError(errno.ENOENT, "no such file", text)
    return text


class _Spec:
    """A DataFrame as the arrays the C++ side reads, and what the estimates need of it."""

    def __init__(self, frame: pd.DataFrame, source: str = "DataFrame"):
        repeated = sorted(set(map(str, frame.columns[frame.columns.duplicated()])))
        if repeated:
            raise ValueError("data: column(s) %s appear more than once" % ", ".join(repeated))
        self.frame = frame
        self.layout = _layout(frame)
        self.times: Tuple[str, Any] = ("seconds", None)
        self.read_columns: set = set()
        columns: Dict[str, Tuple[str, np.ndarray]] = {}
        layout = self.layout
        if layout == "traffic":
            t, self.times = _seconds(frame["timestamp"], "timestamp")
            columns["time"] = ("timestamp", t)
            columns["lat"] = ("latitude", _floats(frame, "latitude"))
            columns["lon"] = ("longitude", _floats(frame, "longitude"))
            columns["velocity"] = ("groundspeed (as m/s)",
                                   _floats(frame, "groundspeed", KNOT_MPS))
            columns["heading"] = ("track", _floats(frame, "track"))
            columns["vertrate"] = ("vertical_rate (as m/s)",
                                   _floats(frame, "vertical_rate", FOOT_PER_MINUTE_MPS))
            columns["baroaltitude"] = ("altitude (as m)", _floats(frame, "altitude", FOOT_M))
            if "geoaltitude" in frame.columns:
                columns["geoaltitude"] = ("geoaltitude (as m)",
                                          _floats(frame, "geoaltitude", FOOT_M))
            self.read_columns = set(TRAFFIC_COLUMNS) | {"geoaltitude"}
        elif layout == "opensky":
            time = "lastposupdate" if "lastposupdate" in frame.columns else "time"
            t, _ = _seconds(frame[time], time)
            _check_datetime_range(t, frame, time, source)
            self.times = ("datetime", "UTC")
            columns["time"] = (time, t)
            for role in ("lat", "lon", "velocity", "heading", "vertrate", "baroaltitude",
                         "geoaltitude"):
                if role in frame.columns:
                    columns[role] = (role, _floats(frame, role))
            self.read_columns = {time, "lat", "lon", "velocity", "heading", "vertrate",
                                 "baroaltitude", "geoaltitude"}
        elif layout == "flight":
            for role in ("t_s", "lon_deg", "lat_deg", "alt_m", "speed_mps", "heading_deg",
                         "pitch_deg", "vrate_mps", "true_lon_deg", "true_lat_deg", "true_alt_m",
                         "true_speed_mps", "true_heading_deg", "true_pitch_deg",
                         "noise_sigma_h_m", "noise_sigma_v_m", "noise_sigma_vel_mps"):
                if role in frame.columns:
                    columns[role] = (role, _floats(frame, role))
            self.read_columns = {"t_s", "lon_deg", "lat_deg", "alt_m", "speed_mps",
                                 "heading_deg", "pitch_deg", "vrate_mps"}
        else:
            for role in CARTESIAN_COLUMNS + ("tx", "ty", "tz", "tvx", "tvy", "tvz"):
                if role in frame.columns:
                    columns[role] = (role, _floats(frame, role))
            self.read_columns = set(CARTESIAN_COLUMNS)
        self.columns = columns
        self.aircraft: Optional[np.ndarray] = None
        self.aircraft_names: List[str] = []
        if "icao24" in frame.columns and layout in ("flight", "cartesian"):
            _check_one_aircraft(frame["icao24"], layout)
        if "icao24" in frame.columns and layout != "cartesian":
            self.aircraft, self.aircraft_names = _aircraft(frame["icao24"])
        self.on_ground = None
        if "onground" in frame.columns and layout in ("traffic", "opensky"):
            self.on_ground = _on_ground(frame["onground"])
        # The callsign of each row, for the estimates' callsign column (the latest known).
        self.callsign: Optional[np.ndarray] = None
        self.callsign_names: List[str] = []
        if "callsign" in frame.columns and layout in ("traffic", "opensky"):
            codes, uniques = pd.factorize(frame["callsign"], use_na_sentinel=True)
            self.callsign = np.ascontiguousarray(codes, dtype=np.int32)
            self.callsign_names = [str(name) for name in uniques]
            self.read_columns.add("callsign")
        self.spec = {
            "layout": "feed" if layout in ("traffic", "opensky") else layout,
            "rows": len(frame),
            "source": source,
            "columns": columns,
            "aircraft": self.aircraft,
            "aircraft_names": self.aircraft_names,
            "aircraft_column": "icao24",
            "on_ground": self.on_ground,
            "on_ground_column": "onground",
            "callsign": self.callsign,
            "callsign_names": self.callsign_names,
            "merge_velocity_rows": layout == "traffic",
        }

    def row_order(self) -> np.ndarray:
        """The rows by time, ties in table order: a table has no arrival order, so the file
        ``input_text`` writes is one whose order a feed reader's clock takes for it (no step
        back); the C++ side takes each aircraft's rows in this order too."""
        key = "time" if "time" in self.columns else "t_s" if "t_s" in self.columns else "t"
        t = self.columns[key][1]
        return np.argsort(t, kind="stable")


# ---------------------------------------------------------------------------------------------
# Arrays -> the estimates DataFrame.

_ROW_MESSAGE = re.compile(r"^(DataFrame(?: \d+)?):(\d+): ")


_FIRST_BAD_ROW = re.compile(r"; the first bad row: (DataFrame(?: \d+)?):(\d+): ")


def _row_label(which: str, line: str, frames: Sequence[pd.DataFrame]) -> str:
    """"DataFrame row 17 (index L)" for the C++ side's 1-based row "DataFrame:18"."""
    frame = frames[int(which.split()[1])] if " " in which else frames[0]
    position = int(line) - 1
    label = frame.index[position] if 0 <= position < len(frame) else "?"
    return "%s row %d (index %r)" % (which, position, label)


def _row_error(error: ValueError, frames: Sequence[pd.DataFrame]) -> ValueError:
    """The C++ message "DataFrame:18: field: ..." (a 1-based row) as "DataFrame row 17
    (index L): field: ...", and so the first bad row a "no usable rows" message names."""
    text = str(error)
    text = _FIRST_BAD_ROW.sub(lambda m: "; the first bad row: %s: " % _row_label(
        m.group(1), m.group(2), frames), text)
    match = _ROW_MESSAGE.match(text)
    if not match:
        return error if text == str(error) else ValueError(text)
    return ValueError("%s: %s" % (_row_label(match.group(1), match.group(2), frames),
                                  text[match.end():]))


def _source(data: Any, name: str = "DataFrame") -> Tuple[Any, Optional[_Spec]]:
    """What the module reads for one table or path: (the table's spec, its _Spec) or (the
    path, None); anything else is a ValueError."""
    if isinstance(data, pd.DataFrame):
        spec = _Spec(data, name)
        return spec.spec, spec
    if isinstance(data, (str, os.PathLike)):
        return _existing(data), None
    raise ValueError("data: a pandas DataFrame or a file path, not " + type(data).__name__)


def _dropped(counts: Mapping[str, Any]) -> Dict[str, int]:
    return {reason: int(rows) for reason, rows in counts["dropped"]}


def _warn_dropped(what: str, counts: Mapping[str, Any], dropped: Mapping[str, int]) -> None:
    total = sum(dropped.values())
    if total == 0:
        return
    warnings.warn("%s: %d of %d rows gave no estimate (%s); the counts are in "
                  "attrs[\"dropped\"]" % (what, total, counts["rows"],
                                          ", ".join("%s %d" % item for item in dropped.items())),
                  DroppedRowsWarning, stacklevel=3)


def _timestamps(t_s: np.ndarray, times: Tuple[str, Any]) -> Any:
    kind, tz = times
    if kind == "seconds":
        return t_s
    if kind == "timedelta":
        return pd.to_timedelta(t_s, unit="s")
    stamps = pd.to_datetime(t_s, unit="s", utc=True)
    if tz is None:
        return stamps.tz_localize(None)
    return stamps.tz_convert(tz)


# The estimate CSV's text columns (core/io/ingest.h IsEstimateTextColumn).
_TEXT_COLUMNS = ("callsign", "time_utc")


def _estimates_frame(output: Mapping[str, Any], spec: Optional[_Spec]) -> pd.DataFrame:
    names = np.asarray(output["icao24_names"], dtype=object)
    columns: Dict[Any, Any] = {}
    for name, values in output["columns"]:
        if name == "icao24":
            columns[name] = names[values]
        elif name in _TEXT_COLUMNS:
            # Text as pandas reads the CSV: an empty field is missing (NaN).
            text = np.asarray(values, dtype=object)
            text[text == ""] = np.nan
            columns[name] = text
        else:
            columns[name] = values
    n = len(output["columns"][0][1]) if output["columns"] else 0
    if n and len(output["ground_speed_mps"]) == n:
        # The same estimates in traffic's units.
        columns["latitude"] = columns["lat_deg"]
        columns["longitude"] = columns["lon_deg"]
        columns["altitude"] = columns["alt_m"] / FOOT_M
        columns["groundspeed"] = output["ground_speed_mps"] / KNOT_MPS
        columns["track"] = output["track_deg"]
        columns["vertical_rate"] = output["vrate_mps"] / FOOT_PER_MINUTE_MPS
        if spec is not None and spec.layout in ("traffic", "opensky"):
            columns["timestamp"] = _timestamps(columns["t_s"], spec.times)
    index = None
    if spec is not None:
        rows = output["rows"]
        index = spec.frame.index[rows]
        # The input's other columns, from the row each estimate came from.
        for j, name in enumerate(spec.frame.columns):
            if name not in spec.read_columns and name not in columns:
                columns[name] = spec.frame.iloc[:, j].take(rows).array
    frame = pd.DataFrame(columns, index=index)
    counts = output["counts"]
    frame.attrs["metrics"] = json.loads(output["metrics_json"])
    frame.attrs["dropped"] = _dropped(counts)
    frame.attrs["rows"] = int(counts["rows"])
    frame.attrs["velocity_rows"] = int(counts["velocity_rows"])
    return frame


# ---------------------------------------------------------------------------------------------
# The public API.

def input_text(data: Data) -> Tuple[str, str]:
    """(text, format): the file the command line would read for ``data``.

    Its rows are the table's by time (ties in table order), in
    the CLI's units and columns: a traffic table becomes an OpenSky state-vector CSV (m, m/s);
    OpenSky, flight and Cartesian tables are written with their own columns. For a table
    whose rows each carry a position and a velocity, ``adsbtrack filter --input=FILE
    --format=FORMAT`` on that text gives the estimates ``adsbtrack.filter(data)`` gives (the
    command line's OpenSky reader does not merge rows that carry one of the two).
    """
    source, spec = _source(data)
    if spec is None:
        with open(source, "r", encoding="utf-8") as handle:
            return handle.read(), "auto"
    order = spec.row_order()
    if spec.layout in ("traffic", "opensky"):
        table = pd.DataFrame({role: values[order] for role, (_, values) in spec.columns.items()})
        table["icao24"] = (np.append(np.asarray(spec.aircraft_names, dtype=object), "")
                           [spec.aircraft][order] if spec.aircraft is not None else _NO_ICAO24)
        if spec.on_ground is not None:
            table["onground"] = np.where(spec.on_ground[order] == 1, "True",
                                         np.where(spec.on_ground[order] == 0, "False", "?"))
        if spec.callsign is not None:
            table["callsign"] = np.append(np.asarray(spec.callsign_names, dtype=object),
                                          "")[spec.callsign][order]
        return table.to_csv(index=False), "opensky"
    table = data.iloc[order].copy()
    for role, (_, values) in spec.columns.items():
        table[role] = values[order]
    return table.to_csv(index=False), spec.layout


def filter(data: Data, params: Optional[Params] = None, method: str = "imm",
           model: Optional[Model] = None, *, smooth: bool = False, gap_s: float = 30.0,
           altitude: str = "auto", max_velocity_age_s: float = MAX_VELOCITY_AGE_S,
           strict: bool = False, noise_estimate: bool = True,
           central_meridian_deg: Optional[float] = None, origin: str = "file",
           format: Optional[str] = None, kf6d_dt: str = "real",
           noise: str = "estimate") -> pd.DataFrame:
    """Filters every track of ``data``; returns the estimates as a DataFrame.

    One row per estimate, per aircraft and segment in time order, indexed by the label of
    the input row it came from (for a DataFrame), with the input's other columns (flight_id,
    ...) of that row. The columns are the estimate CSV's (t_s, x_m, ..., lon_deg, lat_deg,
    alt_m, mu_cv, mu_cj, the sigmas for rnn/adaptive, the truth when the input has it, then
    segment, sigma_x_m .. sigma_z_m, nis, innov_x_m .. innov_vz_mps, callsign (the
    aircraft's latest known, NaN when none), time_utc (ISO 8601 text, NaN unless t_s is UNIX
    time) and the grid's grid_origin_lat_deg, grid_origin_lon_deg,
    grid_central_meridian_deg), plus, for
    geodetic input, latitude, longitude, altitude [ft], groundspeed [kt], track [deg],
    vertical_rate [ft/min] and, for traffic and OpenSky tables, timestamp (as the input
    gave it: datetimes in its time zone, or UNIX seconds; UTC datetimes for OpenSky).
    ``attrs``: "metrics" (what ``filter --metrics`` writes), "dropped" ({reason: rows} of the
    rows that gave no estimate), "rows" and "velocity_rows" (rows whose velocity served other
    rows' positions).

    method: imm | adaptive | rnn | kf6d | kf6d-smoother | raw. params: a dict with the
    parameters JSON's keys (what ``tune`` returns) or a path; None: each track's own noise
    estimate (imm, adaptive).
    model: an ``adsbtrack.Model`` (load_model) for method rnn. smooth: the IMM smoother's
    estimates (imm, adaptive; ``filter --smooth``). gap_s [s]: a longer gap between an
    aircraft's messages starts a new segment (``--gap_s``, (0, 3.2e7]). altitude: "auto"
    (geometric where the row has it, else barometric), "geo" or "baro". max_velocity_age_s
    [s]: traffic tables, the longest time between a position and the velocity merged with it.
    strict: a bad value raises instead of dropping its row. central_meridian_deg: the grid's
    meridian ([-180, 180]; None: the first fix's). origin: "file" (one grid for every track)
    or "track" (each track's own grid at its first fix). format: a file's format (auto, flight,
    cartesian, opensky, sbs). kf6d_dt: kf6d and kf6d-smoother step by the "real" interval
    between messages or by traffic's "unit" 1 s (``--kf6d_dt``). noise: "estimate" (each
    track's own noise estimate) or "broadcast" (``--noise=broadcast``: the position and
    velocity sigmas of the accuracy categories the aircraft broadcast, NACp/NUCp and NACv, over
    the estimate; only raw Mode S files carry them, so a DataFrame keeps the estimate, which
    ``attrs["metrics"]`` says).
    """
    method = _text("method", method)
    smooth = _flag("smooth", smooth)
    gap_s = _real("gap_s", gap_s)
    altitude = _text("altitude", altitude)
    max_velocity_age_s = _real("max_velocity_age_s", max_velocity_age_s)
    strict = _flag("strict", strict)
    noise_estimate = _flag("noise_estimate", noise_estimate)
    central_meridian_deg = _optional_real("central_meridian_deg", central_meridian_deg)
    origin = _text("origin", origin)
    kf6d_dt = _text("kf6d_dt", kf6d_dt)
    noise = _text("noise", noise)
    fmt = _format(format, data)
    if model is not None and not isinstance(model, Model):
        raise ValueError("model must be an adsbtrack.Model (adsbtrack.load_model)")
    _call(_adsbtrack._check_filter_arguments, method, model is not None, smooth,
          central_meridian_deg, gap_s, origin, altitude, max_velocity_age_s, fmt, kf6d_dt, noise,
          params is not None, noise_estimate)
    params_json = _params_text(params, "params")
    source, spec = _source(data)
    try:
        output = _call(_adsbtrack._filter, source, fmt, method, params_json, model, gap_s,
                       strict, noise_estimate, smooth, central_meridian_deg,
                       origin, altitude, max_velocity_age_s, kf6d_dt, noise)
    except ValueError as error:
        raise _row_error(error, [data] if spec is not None else []) from None
    estimates = _estimates_frame(output, spec)
    _warn_dropped("adsbtrack.filter", output["counts"], estimates.attrs["dropped"])
    return estimates


def _has_truth(data: Data) -> bool:
    if isinstance(data, pd.DataFrame):
        return any(c in data.columns for c in ("true_lon_deg", "tx"))
    if not isinstance(data, (str, os.PathLike)):
        return False  # refused with the other arguments checked first
    with open(data, "r", encoding="utf-8") as handle:
        for line in handle:
            if not line.startswith("#"):
                return "true_lon_deg" in line or "tx" in line.split(",")
    return False


def tune(data: Union[Data, Sequence[Data]], objective: Optional[str] = None,
         params: Optional[Params] = None, init: Optional[Params] = None, *, starts: int = 0,
         threads: int = 2, max_iterations: int = 30, polish_iterations: int = 200,
         perturbation_rounds: int = 4, perturbation_samples: int = 64, kicks: int = 2,
         kick_factor: float = 1.5, final_cloud_samples: int = 256, gap_s: float = 30.0,
         strict: bool = False, format: Optional[str] = None,
         central_meridian_deg: Optional[float] = None, altitude: str = "auto",
         max_velocity_age_s: float = MAX_VELOCITY_AGE_S) -> Dict[str, Any]:
    """Ceres fit of the constant parameters (``adsbtrack tune``); returns them as a dict.

    data: one table or path (one flight: its oracle, or its likelihood fit) or a list of them
    (a joint fit), read as ``filter`` reads them. objective: "rmse" (needs truth columns) or
    "likelihood" (needs none); None picks rmse when every table has truth. starts=0: 8 for
    rmse, 2 for likelihood. The search arguments are ``tune``'s flags, with their bounds.
    Without params a likelihood fit starts from the track's own noise estimate (``filter``'s
    default). The dict has the parameters JSON's keys and a "comment" with the fit's record
    (its "at_bounds" names any sigma that ended on a bound); pass it to ``filter(params=...)``.
    """
    tables = list(data) if isinstance(data, (list, tuple)) else [data]
    if objective is None:
        objective = "rmse" if tables and all(_has_truth(t) for t in tables) else "likelihood"
    objective = _text("objective", objective)
    integers = {name: _integer(name, value) for name, value in (
        ("starts", starts), ("threads", threads), ("max_iterations", max_iterations),
        ("polish_iterations", polish_iterations), ("perturbation_rounds", perturbation_rounds),
        ("perturbation_samples", perturbation_samples), ("kicks", kicks),
        ("final_cloud_samples", final_cloud_samples))}
    kick_factor = _real("kick_factor", kick_factor)
    gap_s = _real("gap_s", gap_s)
    strict = _flag("strict", strict)
    central_meridian_deg = _optional_real("central_meridian_deg", central_meridian_deg)
    altitude = _text("altitude", altitude)
    max_velocity_age_s = _real("max_velocity_age_s", max_velocity_age_s)
    fmt = "auto" if format is None else _text("format", format)
    _call(_adsbtrack._check_tune_arguments, objective, *(float(integers[name]) for name in (
        "starts", "threads", "max_iterations", "polish_iterations", "perturbation_rounds",
        "perturbation_samples", "kicks", "final_cloud_samples")), kick_factor,
        central_meridian_deg, gap_s, fmt)
    _call(_adsbtrack._check_filter_arguments, "imm", False, False, central_meridian_deg, gap_s,
          "file", altitude, max_velocity_age_s, fmt, "real", "estimate", False, True)
    if not tables:
        raise ValueError("tune: no flight to tune on")
    sources: List[Any] = []
    names: List[str] = []
    frames: List[pd.DataFrame] = []
    layouts = set()
    for i, table in enumerate(tables):
        source, spec = _source(table, "DataFrame %d" % i)
        sources.append(source)
        if spec is not None:
            names.append("<DataFrame %d>" % i)
            layouts.add(spec.spec["layout"])
            frames.append(table)
        else:
            names.append(source)
            frames.append(pd.DataFrame())
    if len(layouts) > 1:
        raise ValueError("tune: every table must have the same layout")
    try:
        result = _call(_adsbtrack._tune, sources, names, fmt, objective,
                       _params_text(params, "params"), _params_text(init, "init"),
                       integers["starts"], integers["threads"], integers["max_iterations"],
                       integers["polish_iterations"], integers["perturbation_rounds"],
                       integers["perturbation_samples"], integers["kicks"], kick_factor,
                       integers["final_cloud_samples"], gap_s, strict, central_meridian_deg,
                       altitude, max_velocity_age_s)
    except ValueError as error:
        raise _row_error(error, frames) from None
    return json.loads(result)


def crossval(data: Union[Data, Sequence[Data]], params: Optional[Params] = None, *,
             all_phases: bool = False, hold_out_phase: int = 4, seed: int = 2024,
             bootstrap_resamples: int = 10000, single_aircraft_block_s: float = 120.0,
             gap_s: float = 30.0, strict: bool = False, altitude: str = "auto",
             noise: str = "estimate", names: Optional[Sequence[str]] = None,
             executable: Optional[str] = None) -> pd.DataFrame:
    """The held-out-fix cross-validation (``adsbtrack crossval``, docs/crossval.md) of
    recordings without truth; returns its scores as a DataFrame.

    Of each aircraft with at least 10 fixes every 5th fix is held out (all_phases: every fix
    once, in five runs, the scores pooled), every method runs on the others, and each is
    scored at the held-out fixes: raw interpolation, ``filter --smooth`` and kf6d-smoother
    (offline), raw extrapolation, ``filter`` and kf6d (online), and with ``params`` the
    methods params-smooth and params (``filter(params=...)``). data: one table or path, or a
    list of them; a DataFrame is the file ``input_text`` writes for it, named by ``names``
    (default "DataFrame 0", "DataFrame 1", ...). A traffic table whose positions and
    velocities are in separate rows is read as that OpenSky CSV: its velocity-only rows are
    left out (the command line's OpenSky reader does not merge rows), so the methods run on
    its positions alone. The other arguments are the command's flags.

    One row per file (then "pooled") and method: file, method, kind ("offline" |
    "online"), reference (the raw method it is judged against), scored (held-out fixes),
    rms_m, median_m, fallbacks, and against the reference the difference of mean squares
    difference_m2 with its paired 95 % bootstrap interval lo_m2, hi_m2 (NaN for the raw
    methods, and the interval NaN where there is none) and at_least_as_close_as_raw (the
    interval reaches zero; None for the raw methods). ``attrs["document"]`` is crossval.json
    as a dict and ``attrs["markdown"]`` crossval.md. Bad input raises ValueError with the
    command's message (the table's name, the line of the file ``input_text`` writes for it,
    the field); the run needs the ``adsbtrack`` executable
    (``adsbtrack.distributed.binary``: ``executable``, else $ADSBTRACK_BINARY, else the
    package's own).
    """
    import subprocess  # noqa: PLC0415 (only this function runs the executable)

    from .distributed import binary  # noqa: PLC0415 (the package imports it lazily)

    tables = list(data) if isinstance(data, (list, tuple)) else [data]
    if not tables:
        raise ValueError("crossval: no recording")
    if names is not None and len(names) != len(tables):
        raise ValueError("crossval: names must name every table (%d names for %d tables)" %
                         (len(names), len(tables)))
    flags = ["--seed=%d" % _integer("seed", seed),
             "--bootstrap_resamples=%d" % _integer("bootstrap_resamples", bootstrap_resamples),
             "--single_aircraft_block_s=%r" % _real("single_aircraft_block_s",
                                                     single_aircraft_block_s),
             "--gap_s=%r" % _real("gap_s", gap_s),
             "--strict=" + ("true" if _flag("strict", strict) else "false"),
             "--altitude=" + _text("altitude", altitude), "--noise=" + _text("noise", noise)]
    if _flag("all_phases", all_phases):
        flags.append("--all_phases")
    else:
        flags.append("--hold_out_phase=%d" % _integer("hold_out_phase", hold_out_phase))
    labels: Dict[str, str] = {}
    with tempfile.TemporaryDirectory(prefix="adsbtrack-crossval-") as work:
        inputs = []
        for i, table in enumerate(tables):
            if isinstance(table, pd.DataFrame):
                name = names[i] if names is not None else "DataFrame %d" % i
                text, _ = input_text(table)
                path = os.path.join(work, "table%d.csv" % i)
                with open(path, "w", encoding="utf-8") as handle:
                    handle.write(text)
            elif isinstance(table, (str, os.PathLike)):
                path = _existing(table)
                name = names[i] if names is not None else path
                if "," in path:
                    # --inputs is a comma-separated list: the file under a name without one.
                    extension = os.path.splitext(path)[1].replace(",", "")
                    link = os.path.join(work, "file%d%s" % (i, extension))
                    os.symlink(os.path.abspath(path), link)
                    path = link
            else:
                raise ValueError("crossval: data: a pandas DataFrame or a file path, not " +
                                 type(table).__name__)
            labels[path] = name
            inputs.append(path)
        params_source = _params_text(params, "params")
        if params_source is not None:
            params_path = os.path.join(work, "params.json")
            with open(params_path, "w", encoding="utf-8") as handle:
                handle.write(params_source[0])
            flags.append("--params=" + params_path)
        out = os.path.join(work, "out")
        done = subprocess.run([binary(executable), "crossval", "--inputs=" + ",".join(inputs),
                               "--out=" + out, *flags],
                              stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        if done.returncode != 0:
            # The command's own message is its last line "adsbtrack crossval: [error: ]TEXT"
            # (glog's lines come before it).
            prefix = "adsbtrack crossval: "
            lines = [line for line in done.stderr.splitlines() if line.startswith(prefix)]
            message = (lines[-1][len(prefix):] if lines
                       else (done.stderr.strip().splitlines() or ["exit %d" % done.returncode])[-1])
            if message.startswith("error: "):
                message = message[len("error: "):]
            for path, name in labels.items():
                message = message.replace(path, name)
            raise (ValueError if done.returncode == 2 else RuntimeError)("crossval: " + message)
        with open(os.path.join(out, "crossval.json"), "r", encoding="utf-8") as handle:
            document = json.load(handle)
        with open(os.path.join(out, "crossval.md"), "r", encoding="utf-8") as handle:
            markdown = handle.read()
    for path, name in labels.items():
        markdown = markdown.replace(os.path.basename(path), name)
    kinds = {m["name"]: (m["kind"], m["reference"]) for m in document["methods"]}
    rows = []
    for entry in document["files"] + [dict(document["pooled"], input=None)]:
        file = "pooled" if entry["input"] is None else labels.get(entry["input"], entry["input"])
        for method, scores in entry["methods"].items():
            versus = scores.get("vs_raw") or {}
            rows.append({
                "file": file, "method": method, "kind": kinds[method][0],
                "reference": kinds[method][1], "scored": int(scores["n"]),
                "rms_m": scores["rms_m"], "median_m": scores["median_m"],
                "fallbacks": int(scores["fallbacks"]),
                "difference_m2": versus.get("difference_m2", np.nan),
                "lo_m2": versus.get("lo_m2", np.nan), "hi_m2": versus.get("hi_m2", np.nan),
                "at_least_as_close_as_raw": versus.get("at_least_as_close_as_raw")})
    frame = pd.DataFrame(rows)
    for column in ("difference_m2", "lo_m2", "hi_m2"):
        frame[column] = pd.to_numeric(frame[column])
    frame.attrs["document"] = document
    frame.attrs["markdown"] = markdown
    return frame


def simulate(seed: int = 2024, count: int = 10, preset: str = "paper", noise_scale: float = 1.0,
             out_dir: Optional[Union[str, "os.PathLike[str]"]] = None) -> List[pd.DataFrame]:
    """Simulated flights (``adsbtrack simulate``; preset paper, harsh, light, airliner or
    broad): a list of DataFrames, one per flight, with the flight CSV's columns (truth and
    the noise sigmas included); ``frame.attrs`` holds its file name, split and mission (and,
    under light, airliner and broad, aircraft_class and noise_factor). With ``out_dir`` the dataset
    (dataset.json and the CSVs) is also kept there. seed in [0, 2^64), count in [1, 100000],
    noise_scale in (0, 1000]."""
    seed = _integer("seed", seed)
    if not 0 <= seed < 2**64:
        raise ValueError("seed must be in [0, 2^64) (got %d)" % seed)
    count = _integer("count", count)
    preset = _text("preset", preset)
    noise_scale = _real("noise_scale", noise_scale)
    _call(_adsbtrack._check_simulate_arguments, float(count), preset, noise_scale)

    def read(directory: str) -> List[pd.DataFrame]:
        manifest_path = _call(_adsbtrack._simulate, directory, seed, count, preset, noise_scale)
        with open(manifest_path, "r", encoding="utf-8") as handle:
            manifest = json.load(handle)
        flights = []
        for entry in manifest["flights"]:
            frame = pd.read_csv(os.path.join(directory, entry["file"]), comment="#",
                                float_precision="round_trip")
            frame.attrs.update(entry)
            flights.append(frame)
        return flights

    if out_dir is not None:
        return read(os.fspath(out_dir))
    with tempfile.TemporaryDirectory(prefix="adsbtrack_simulate_") as directory:
        return read(directory)


def load_model(path: Union[str, "os.PathLike[str]"]) -> Model:
    """An RNN model file (``adsbtrack train``), for ``filter(method="rnn", model=...)``."""
    return _call(_adsbtrack._load_model, _existing(path))
