"""adsbtrack.filter on frames shaped as traffic gives them: ordered by flight, positions and
velocities in separate rows, tz-aware timestamps, extra columns. Every row is accounted
for; the estimates are the CLI's on the same rows (its OpenSky reader for whole rows, its
SBS-1 reader, which merges as the package does, for separate ones). Run by CTest
(tests/python.cmake) with PYTHONPATH at build/python and ADSBTRACK_BINARY set."""

import logging
import os
import subprocess
import sys
import warnings

import numpy as np
import pandas as pd
import pytest

import adsbtrack
from adsbtrack_testing import (CALFIRE, SAMPLE, SHARED_SAMPLES, assert_same_estimates, by_flight,
                               calfire_traffic, cli_estimates, cli_filter, opensky_to_traffic,
                               sbs_text, split_rows, traffic_frame)

needs_calfire = pytest.mark.skipif(not os.path.exists(CALFIRE),
                                   reason="no ../shared/samples/traffic-calfire.csv here")


def quiet_filter(data, **kwargs):
    """filter, with its DroppedRowsWarning caught: (estimates, the warnings)."""
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        estimates = adsbtrack.filter(data, **kwargs)
    return estimates, [w for w in caught if issubclass(w.category, adsbtrack.DroppedRowsWarning)]


def accounted(estimates):
    attrs = estimates.attrs
    return len(estimates) + attrs["velocity_rows"] + sum(attrs["dropped"].values())


@needs_calfire
def test_a_frame_ordered_by_flight_or_shuffled_loses_no_row_to_its_order(tmp_path):
    by_aircraft = calfire_traffic()
    by_time = by_aircraft.sort_values("timestamp", kind="stable")
    shuffled = by_aircraft.sample(frac=1.0, random_state=3)
    estimates, caught = quiet_filter(by_aircraft)
    assert accounted(estimates) == len(by_aircraft) == 9955
    # The fire-fighters report every ~29 s: the gap follows their interval and a one-message
    # segment is kept, so what is left out is three impossible values, never a row for its
    # order.
    assert set(estimates.attrs["dropped"]) == {"out of range"}
    assert len(caught) == 1 and "out of range" in str(caught[0].message)
    assert len(estimates) > 0.99 * len(by_aircraft)
    for other in (by_time, shuffled):
        again, _ = quiet_filter(other)
        pd.testing.assert_frame_equal(again.sort_index(), estimates.sort_index())
        assert again.attrs["dropped"] == estimates.attrs["dropped"]
    # The CLI on the same rows, in the order the package takes them.
    expected, metrics = cli_filter(tmp_path, shuffled)
    assert_same_estimates(estimates, expected)
    assert estimates.attrs["metrics"] == metrics


def test_the_rows_of_a_shuffled_frame_are_sorted_per_aircraft_and_time(tmp_path):
    # Without repeated times: of two rows at one time the first in the table is kept.
    data = traffic_frame().drop_duplicates("timestamp")
    other = data.assign(icao24="abc123", latitude=data["latitude"] + 0.3)
    frame = by_flight(pd.concat([data, other], ignore_index=True))
    shuffled = frame.sample(frac=1.0, random_state=5)
    estimates, _ = quiet_filter(shuffled)
    ordered, _ = quiet_filter(frame)
    pd.testing.assert_frame_equal(estimates.sort_index(), ordered.sort_index())
    assert "out of order" not in estimates.attrs["dropped"]
    for _, track in estimates.groupby(["icao24", "segment"]):
        assert track["t_s"].is_monotonic_increasing
    expected, _ = cli_filter(tmp_path, shuffled)
    assert_same_estimates(estimates, expected)


def test_of_rows_at_one_time_the_first_in_the_table_is_kept():
    data = traffic_frame().drop_duplicates("timestamp").iloc[:100].reset_index(drop=True)
    repeat = data.iloc[[50]].assign(latitude=data["latitude"].iloc[50] + 0.01)
    first, _ = quiet_filter(pd.concat([data, repeat]).reset_index(drop=True))
    second, _ = quiet_filter(pd.concat([repeat, data]).reset_index(drop=True))
    assert first.attrs["dropped"] == second.attrs["dropped"] == {"duplicate time": 1}
    assert 100 not in first.index and 50 in first.index
    assert 0 in second.index and 51 not in second.index


def test_dropped_rows_are_counted_by_reason_and_warned_once():
    data = traffic_frame().iloc[:300].reset_index(drop=True)
    data["onground"] = False
    data.loc[10, "latitude"] = 95.0                      # out of range
    data.loc[20, "timestamp"] = pd.NaT                   # missing value
    data.loc[30, "onground"] = True                      # on the ground
    data.loc[40, ["latitude", "longitude", "altitude", "geoaltitude", "groundspeed", "track",
                  "vertical_rate"]] = np.nan             # neither position nor velocity
    estimates, caught = quiet_filter(data)
    dropped = estimates.attrs["dropped"]
    assert dropped["out of range"] == 1
    assert dropped["missing value"] >= 1
    assert dropped["on ground"] == 1
    assert dropped["no position or velocity"] == 1
    assert accounted(estimates) == len(data)
    assert len(caught) == 1
    message = str(caught[0].message)
    assert "%d of 300 rows" % sum(dropped.values()) in message
    assert "out of range 1" in message and "on ground 1" in message
    # Estimates are labelled by the rows they came from; no dropped row is among them.
    assert not {10, 20, 30, 40} & set(estimates.index)


def test_a_frame_without_a_dropped_row_warns_nothing():
    data = traffic_frame().drop_duplicates("timestamp").dropna().iloc[:200]
    estimates, caught = quiet_filter(data)
    assert estimates.attrs["dropped"] == {}
    assert caught == []
    assert len(estimates) == len(data)


def split_frame():
    """Separate position and velocity rows on whole seconds (SBS-1 writes milliseconds), by
    flight, without geoaltitude (SBS-1 has barometric altitude only)."""
    data = traffic_frame().drop(columns=["geoaltitude"])
    data["timestamp"] = data["timestamp"].dt.floor("s")
    data = data.drop_duplicates("timestamp").iloc[:400]
    other = data.assign(icao24="abc123", latitude=data["latitude"] + 0.3, callsign="OTHER")
    return by_flight(split_rows(pd.concat([data, other], ignore_index=True)))


def test_positions_and_velocities_in_separate_rows_merge_as_the_sbs_reader_merges(tmp_path):
    frame = split_frame()
    assert frame["groundspeed"].isna().mean() == pytest.approx(0.5)
    estimates, _ = quiet_filter(frame)
    # Every position row gives an estimate, with the velocity of the row 0.5 s before.
    positions = frame["latitude"].notna()
    assert len(estimates) == positions.sum() - sum(estimates.attrs["dropped"].values())
    assert estimates.attrs["velocity_rows"] == (~positions).sum()
    assert set(estimates.index) <= set(frame.index[positions])
    expected, _ = cli_estimates(tmp_path, sbs_text(frame), "sbs")
    assert_same_estimates(estimates, expected)


def test_a_velocity_older_than_max_velocity_age_s_is_not_merged():
    frame = split_frame()
    positions = frame["latitude"].notna()
    merged, _ = quiet_filter(frame, max_velocity_age_s=1.0)
    assert len(merged) > 0.9 * positions.sum()
    # The velocity rows are 0.5 s before their position and the next 0.5 s after it (the
    # sample's 1 s grid): a limit of 0.25 s leaves every position without one. Each is still
    # a fix: kept, its velocity unobserved, and counted.
    alone, _ = quiet_filter(frame, max_velocity_age_s=0.25)
    assert len(alone) == len(merged)
    assert alone.attrs["metrics"]["velocity_unavailable"] >= len(alone)
    assert merged.attrs["metrics"]["velocity_unavailable"] < 0.1 * len(merged)
    assert "position without velocity" not in alone.attrs["dropped"]
    assert np.isfinite(alone[["x_m", "y_m", "vx_mps", "vy_mps"]].to_numpy()).all()
    # One velocity row in eight: positions up to several seconds from the nearest one.
    velocities = frame.index[~positions]
    sparse = frame.drop(velocities.difference(velocities[::8]))
    five, _ = quiet_filter(sparse, max_velocity_age_s=5.0)
    two, _ = quiet_filter(sparse, max_velocity_age_s=1.5)
    assert len(two) == len(five)
    assert two.attrs["metrics"]["velocity_unavailable"] > \
        five.attrs["metrics"]["velocity_unavailable"]


def test_extra_columns_and_the_index_follow_each_estimate_to_its_row():
    frame = split_frame()
    frame.index = pd.Index(["r%05d" % i for i in range(len(frame))], name="row")
    frame["note"] = np.arange(len(frame))
    estimates, _ = quiet_filter(frame)
    assert estimates.index.name == "row"
    source = frame.loc[estimates.index]
    for column in ("callsign", "flight_id", "note"):
        assert (estimates[column].to_numpy() == source[column].to_numpy()).all(), column
    # The estimate's time is its position row's.
    assert (estimates["timestamp"] == source["timestamp"]).all()
    assert (estimates["icao24"] == source["icao24"]).all()


def test_smooth_and_gap_s_are_the_cli_flags(tmp_path):
    data = traffic_frame()
    for kwargs, flags in (({"smooth": True}, ["--smooth"]), ({"gap_s": 2.0}, ["--gap_s=2"]),
                          ({"smooth": True, "gap_s": 5.0}, ["--smooth", "--gap_s=5"])):
        estimates, _ = quiet_filter(data, **kwargs)
        expected, metrics = cli_filter(tmp_path, data, *flags)
        assert_same_estimates(estimates, expected)
        assert estimates.attrs["metrics"] == metrics
    smoothed, _ = quiet_filter(data, smooth=True)
    assert smoothed.attrs["metrics"]["smoothed"] is True
    assert quiet_filter(data, gap_s=2.0)[0]["segment"].max() > 0


def test_altitude_picks_the_geometric_or_the_barometric_column():
    data = traffic_frame().iloc[:400].copy()
    data.loc[data.index[::7], "geoaltitude"] = np.nan
    automatic, _ = quiet_filter(data)
    geo, _ = quiet_filter(data, altitude="geo")
    baro, _ = quiet_filter(data, altitude="baro")
    baro_only, _ = quiet_filter(data.drop(columns=["geoaltitude"]))
    pd.testing.assert_frame_equal(baro, baro_only)
    assert geo.attrs["dropped"]["missing value"] >= len(data.index[::7])
    assert len(automatic) > len(geo)
    # The sample's GNSS height is about 60 m (200 ft) from its pressure altitude.
    both = geo.index.intersection(baro.index)
    assert (geo.loc[both, "altitude"] - baro.loc[both, "altitude"]).abs().median() > 100
    with pytest.raises(ValueError, match="geoaltitude: missing column"):
        adsbtrack.filter(data.drop(columns=["geoaltitude"]), altitude="geo")


@pytest.mark.parametrize("unit", ["s", "ms", "us", "ns"])
def test_every_datetime_unit_and_time_zone_gives_the_same_unix_seconds(unit):
    per_second = {"s": 1, "ms": 10**3, "us": 10**6, "ns": 10**9}[unit]
    whole = [1527674457, 1527674458, 1527674459, 1599523201]
    quarters = [0, 0, 2, 1] if unit != "s" else [0, 0, 0, 0]
    ticks = np.array([w * per_second + q * per_second // 4 for w, q in zip(whole, quarters)],
                     dtype=np.int64)
    seconds = np.array([w + q / 4 for w, q in zip(whole, quarters)])
    stamps = ticks.astype("datetime64[%s]" % unit)
    got = adsbtrack._datetime_seconds(stamps)
    np.testing.assert_array_equal(got, seconds)
    with_nat = stamps.copy()
    with_nat[1] = np.datetime64("NaT")
    assert np.isnan(adsbtrack._datetime_seconds(with_nat)[1])
    naive = pd.Series(stamps)
    utc = naive.dt.tz_localize("UTC")
    paris = utc.dt.tz_convert("Europe/Paris")
    for series in (naive, utc, paris):
        t, _ = adsbtrack._seconds(series, "timestamp")
        np.testing.assert_array_equal(t, seconds)


def test_tz_aware_frames_filter_as_utc_and_come_back_in_their_zone():
    data = traffic_frame().iloc[:300]
    utc, _ = quiet_filter(data)
    paris = data.assign(timestamp=data["timestamp"].dt.tz_convert("Europe/Paris"))
    in_paris, _ = quiet_filter(paris)
    pd.testing.assert_frame_equal(utc.drop(columns=["timestamp"]),
                                  in_paris.drop(columns=["timestamp"]))
    assert str(in_paris["timestamp"].dt.tz) == "Europe/Paris"
    assert (in_paris["timestamp"] == utc["timestamp"]).all()
    naive = data.assign(timestamp=data["timestamp"].dt.tz_localize(None))
    as_naive, _ = quiet_filter(naive)
    assert as_naive["timestamp"].dt.tz is None
    assert (as_naive["t_s"] == utc["t_s"]).all()
    seconds = data.assign(timestamp=adsbtrack._seconds(data["timestamp"], "timestamp")[0])
    as_seconds, _ = quiet_filter(seconds)
    assert (as_seconds["timestamp"] == utc["t_s"]).all()


def test_importing_the_package_prints_nothing():
    done = subprocess.run([sys.executable, "-c", "import adsbtrack"], capture_output=True,
                          text=True, env=os.environ)
    assert done.returncode == 0, done.stderr
    assert done.stderr == ""
    assert done.stdout == ""


def test_the_c_plus_plus_log_goes_to_python_logging_not_to_stderr(tmp_path, caplog, capfd):
    lines = traffic_frame().iloc[:100]
    text, _ = adsbtrack.input_text(lines)
    bad = text.splitlines()
    fields = bad[5].split(",")
    fields[bad[0].split(",").index("lat")] = "95.0"  # a latitude out of range
    bad[5] = ",".join(fields)
    path = tmp_path / "bad.csv"
    path.write_text("\n".join(bad) + "\n")
    with caplog.at_level(logging.INFO, logger="adsbtrack"):
        quiet_filter(str(path))
    records = [r for r in caplog.records if r.name == "adsbtrack"]
    assert any(r.levelno == logging.WARNING and "bad.csv:6: lat" in r.getMessage()
               for r in records), [r.getMessage() for r in records]
    assert any(r.levelno == logging.INFO for r in records)
    captured = capfd.readouterr()
    assert "bad.csv:6" not in captured.err
    assert "InitGoogleLogging" not in captured.err


def test_the_estimates_carry_the_latest_callsign_and_the_utc_time():
    data = traffic_frame().iloc[:50].copy()
    data["callsign"] = data["callsign"].astype(object)
    data.loc[data.index[10:20], "callsign"] = np.nan      # unknown here: the latest carries
    data.loc[data.index[30:], "callsign"] = "TRA051B"     # a new one replaces it
    estimates, _ = quiet_filter(data)
    source = data.loc[estimates.index]
    expected = source["callsign"].ffill()
    assert (estimates["callsign"].to_numpy() == expected.to_numpy()).all()
    assert estimates["callsign"].iloc[-1] == "TRA051B"
    # time_utc is the estimate's UNIX t_s as ISO 8601 UTC, to the millisecond.
    stamps = pd.to_datetime(estimates["t_s"], unit="s", utc=True).dt.round("ms")
    assert (estimates["time_utc"] == stamps.dt.strftime("%Y-%m-%dT%H:%M:%S.%f").str[:-3] + "Z").all()
    assert estimates["time_utc"].iloc[0] == "2018-05-30T16:59:58.707Z"
    grid = estimates[["grid_origin_lat_deg", "grid_origin_lon_deg", "grid_central_meridian_deg"]]
    assert (grid.nunique() == 1).all()


VIENNA = os.path.join(SHARED_SAMPLES, "traffic-calibration-vienna.csv")


@pytest.mark.skipif(not os.path.exists(VIENNA), reason="no ../shared/samples here")
def test_a_traffic_frame_with_wrapped_headings_keeps_every_fix():
    # The calibration flight's heading column is wrapped to a signed byte: 789 of its 2,738
    # rows have a negative track. As traffic gives it, each row is still a fix, kept for its
    # position as the OpenSky layout keeps it, with the same estimates.
    raw = pd.read_csv(VIENNA, dtype={"icao24": str}, float_precision="round_trip")
    frame = by_flight(opensky_to_traffic(raw))
    merged, _ = quiet_filter(frame)
    whole, _ = quiet_filter(raw)
    assert len(merged) == len(frame) == len(whole)
    assert merged.attrs["dropped"] == {}
    assert merged.attrs["metrics"]["velocity_unavailable"] == 789
    np.testing.assert_array_equal(merged[["x_m", "y_m", "z_m"]].to_numpy(),
                                  whole[["x_m", "y_m", "z_m"]].to_numpy())


def test_unix_seconds_held_as_objects_or_text_are_seconds_not_nanoseconds():
    # A concat with None, a JSON load or a CSV with a repeated header gives seconds as
    # objects or text; parsed as datetimes they would be nanoseconds, 1e9 times too short.
    data = traffic_frame().iloc[:300]
    seconds = data.assign(timestamp=adsbtrack._seconds(data["timestamp"], "timestamp")[0])
    expected, _ = quiet_filter(seconds)
    as_objects = seconds.assign(timestamp=seconds["timestamp"].astype(object))
    as_objects.iloc[5, as_objects.columns.get_loc("timestamp")] = None
    as_text = seconds.assign(timestamp=seconds["timestamp"].map(repr))
    for frame in (as_objects, as_text):
        got, _ = quiet_filter(frame)
        assert got["t_s"].min() > 1e9
        common = got.index.intersection(expected.index)
        assert len(common) >= len(expected) - 1
        pd.testing.assert_series_equal(got.loc[common, "t_s"], expected.loc[common, "t_s"])
        assert (got["timestamp"] == got["t_s"]).all()
    # Durations are seconds from their zero, and come back as durations.
    start = data["timestamp"].iloc[0]
    durations = data.assign(timestamp=data["timestamp"] - start)
    got, _ = quiet_filter(durations)
    assert pd.api.types.is_timedelta64_dtype(got["timestamp"])
    np.testing.assert_allclose(got["t_s"].to_numpy(),
                               got["timestamp"].dt.total_seconds().to_numpy(), atol=1e-6)
    assert got["t_s"].min() == 0.0


def test_an_opensky_time_no_datetime_can_hold_names_its_row():
    raw = pd.read_csv(SAMPLE, dtype={"icao24": str}, float_precision="round_trip")
    raw.loc[7, "lastposupdate"] = 1.6e12  # milliseconds
    with pytest.raises(ValueError, match=r"row 7 \(index 7\): lastposupdate: .*milliseconds"):
        adsbtrack.filter(raw)


def test_a_flight_table_of_two_aircraft_is_refused_not_merged():
    flights = adsbtrack.simulate(seed=3, count=2)
    both = pd.concat([flights[0].assign(icao24="abc123"), flights[1].assign(icao24="abc124")],
                     ignore_index=True)
    with pytest.raises(ValueError, match="flight table is one aircraft.*holds 2"):
        adsbtrack.filter(both)
    one, _ = quiet_filter(flights[0].assign(icao24="ABC123"))
    assert len(one) > 0


def test_a_frame_whose_every_row_is_bad_names_the_first_bad_row():
    data = traffic_frame().iloc[:50].assign(onground="t")
    data.index = data.index + 100
    with pytest.raises(ValueError, match=r"no usable rows.*the first bad row: DataFrame row 0 "
                                         r"\(index 100\): onground: not a boolean"):
        adsbtrack.filter(data)


def test_every_message_of_a_raw_mode_s_file_is_accounted_for():
    path = os.path.join(SHARED_SAMPLES, "modes", "pymodes-df17-406b90.csv")
    if not os.path.exists(path):
        pytest.skip("no ../shared/samples/modes here")
    estimates, _ = quiet_filter(path)
    attrs = estimates.attrs
    assert attrs["velocity_rows"] > 0
    assert "no position or velocity" in attrs["dropped"]
    assert accounted(estimates) == attrs["rows"]


def test_a_missing_file_is_a_file_not_found_error(tmp_path):
    missing = str(tmp_path / "nope.csv")
    for call in (lambda: adsbtrack.filter(missing), lambda: adsbtrack.load_model(missing),
                 lambda: adsbtrack.crossval(missing)):
        with pytest.raises(FileNotFoundError, match="nope.csv"):
            call()


def test_crossval_takes_a_file_whose_name_has_a_comma(tmp_path):
    path = tmp_path / "a,b.csv"
    path.write_bytes(open(SAMPLE, "rb").read())
    scores = adsbtrack.crossval(str(path), bootstrap_resamples=20)
    assert set(scores["file"]) == {str(path), "pooled"}
    assert (scores["scored"] > 0).all()
