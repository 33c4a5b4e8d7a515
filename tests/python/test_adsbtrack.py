"""The Python module (python/adsbtrack): the CLI's results to the last bit, traffic's
columns and units, the CLI's error messages, the GIL released. Run by CTest
(tests/python.cmake) with PYTHONPATH at build/python and ADSBTRACK_BINARY set."""

import json
import os
import threading
import time

import numpy as np
import pandas as pd
import pytest

import adsbtrack
from adsbtrack_testing import (SAMPLE, SOURCE, assert_same_estimates, cli, cli_filter,
                               opensky_to_traffic, traffic_frame)

TINY_MODEL = os.path.join(SOURCE, "tests", "fuzz", "corpus", "model_file", "tiny_lstm.json")


@pytest.fixture(scope="module")
def flight():
    return adsbtrack.simulate(seed=7, count=1)[0]


def test_simulate_is_the_cli_simulator(flight, tmp_path):
    again = adsbtrack.simulate(seed=7, count=1)[0]
    assert again.equals(flight)
    assert {"t_s", "lon_deg", "lat_deg", "true_lon_deg", "noise_sigma_h_m"} <= set(flight.columns)
    done = cli("simulate", "--out=%s" % tmp_path, "--seed=7", "--count=1")
    assert done.returncode == 0, done.stderr
    from_cli = pd.read_csv(tmp_path / "flight01.csv", comment="#", float_precision="round_trip")
    assert from_cli.equals(flight)


@pytest.mark.parametrize("method", ["imm", "adaptive", "kf6d", "raw"])
def test_filter_gives_the_cli_estimates_to_the_last_bit(flight, tmp_path, method):
    estimates = adsbtrack.filter(flight, method=method)
    expected, metrics = cli_filter(tmp_path, flight, "--method=" + method)
    assert_same_estimates(estimates, expected)
    assert estimates.attrs["metrics"] == metrics
    # Truth columns: the error figures (raw ADS-B is several times the filters' error).
    assert estimates.attrs["metrics"]["rmse_total_m"] < (40.0 if method == "raw" else 10.0)


def test_kf6d_dt_is_the_cli_flag_and_matters_on_sparse_data(flight, tmp_path):
    sparse = flight.iloc[::10].reset_index(drop=True)  # one message every 10 s
    for dt in ("real", "unit"):
        estimates = adsbtrack.filter(sparse, method="kf6d", kf6d_dt=dt)
        expected, metrics = cli_filter(tmp_path, sparse, "--method=kf6d", "--kf6d_dt=" + dt)
        assert_same_estimates(estimates, expected)
        assert estimates.attrs["metrics"] == metrics
        assert metrics["kf6d_dt"] == dt
    real = adsbtrack.filter(sparse, method="kf6d").attrs["metrics"]["rmse_total_m"]
    unit = adsbtrack.filter(sparse, method="kf6d", kf6d_dt="unit").attrs["metrics"]["rmse_total_m"]
    assert real < unit / 3
    with pytest.raises(ValueError, match="kf6d_dt must be real or unit"):
        adsbtrack.filter(sparse, method="kf6d", kf6d_dt="1s")


REAL_DEV = os.path.join(SOURCE, "..", "shared", "real-dev", "dev07_pymodes_df17_406b90.csv")


@pytest.mark.skipif(not os.path.exists(REAL_DEV), reason="no ../shared/real-dev here")
def test_a_real_track_filters_as_the_cli_does(tmp_path):
    """A real track with truth: the module's estimates and metrics are filter's."""
    frame = pd.read_csv(REAL_DEV, comment="#", float_precision="round_trip")
    estimates = adsbtrack.filter(frame)
    expected, metrics = cli_filter(tmp_path, frame)
    assert_same_estimates(estimates, expected)
    assert estimates.attrs["metrics"] == metrics


def test_filter_with_params_from_tune_matches_the_cli(flight, tmp_path):
    short = flight.iloc[:300].copy()
    params = adsbtrack.tune(short, starts=1, max_iterations=3, polish_iterations=2,
                            perturbation_rounds=0, kicks=0, final_cloud_samples=0, threads=1)
    assert params["comment"]["objective"] == "rmse"  # truth columns: the oracle
    text, _ = adsbtrack.input_text(short)
    (tmp_path / "short.csv").write_text(text)
    done = cli("tune", "--input=%s" % (tmp_path / "short.csv"), "--output=%s" % (tmp_path / "p.json"),
               "--starts=1", "--max_iterations=3", "--polish_iterations=2",
               "--perturbation_rounds=0", "--kicks=0", "--final_cloud_samples=0", "--threads=1")
    assert done.returncode == 0, done.stderr
    from_cli = json.loads((tmp_path / "p.json").read_text())
    for key in ("sigma_vw", "sigma_jw", "r_sigma"):
        assert params[key] == from_cli[key]
    estimates = adsbtrack.filter(short, params=params)
    expected, metrics = cli_filter(tmp_path, short, "--params=%s" % (tmp_path / "p.json"))
    assert_same_estimates(estimates, expected)
    assert estimates.attrs["metrics"]["parameters"] == "given"
    # The file itself: the same estimates, and the metrics name it as the CLI does.
    from_file = adsbtrack.filter(short, params=str(tmp_path / "p.json"))
    assert_same_estimates(from_file, expected)
    assert from_file.attrs["metrics"] == metrics


def test_traffic_columns_and_units(tmp_path):
    data = traffic_frame()
    estimates = adsbtrack.filter(data)
    expected, metrics = cli_filter(tmp_path, data)
    assert_same_estimates(estimates, expected)
    assert metrics["tracks"] == estimates.attrs["metrics"]["tracks"]
    for column in ("timestamp", "latitude", "longitude", "altitude", "groundspeed", "track",
                   "vertical_rate", "icao24"):
        assert column in estimates.columns
    assert pd.api.types.is_datetime64_any_dtype(estimates["timestamp"])
    # The estimates follow the reports, in the reports' units (kt, ft, deg).
    merged = estimates.merge(data, on="timestamp", suffixes=("", "_in"))
    assert len(merged) > 0.9 * len(estimates)
    assert np.median(np.abs(merged["groundspeed"] - merged["groundspeed_in"])) < 5.0
    assert np.nanmedian(np.abs(merged["altitude"] - merged["geoaltitude"])) < 100.0
    turn = (merged["track"] - merged["track_in"] + 180.0) % 360.0 - 180.0
    assert np.median(np.abs(turn)) < 3.0


def test_one_track_per_aircraft():
    data = traffic_frame().iloc[:200].copy()
    other = data.copy()
    other["icao24"] = "abc123"
    other["latitude"] += 0.5
    estimates = adsbtrack.filter(pd.concat([data, other]))
    assert estimates.attrs["metrics"]["tracks"] == 2
    assert sorted(estimates["icao24"].unique()) == sorted(["abc123", data["icao24"].iloc[0]])


def test_bad_input_raises_value_error_with_the_cli_message(flight, tmp_path):
    bad = flight.iloc[:50].copy()
    bad.index = bad.index + 100
    bad.loc[bad.index[3], "lat_deg"] = 95.0
    with pytest.raises(ValueError) as raised:
        adsbtrack.filter(bad, strict=True)
    text, fmt = adsbtrack.input_text(bad)
    (tmp_path / "bad.csv").write_text(text)
    done = cli("filter", "--input=%s" % (tmp_path / "bad.csv"), "--format=" + fmt,
               "--output=%s" % (tmp_path / "o.csv"), "--strict")
    assert done.returncode == 2
    # The row by position and index label, then the reader's field and reason.
    message = str(raised.value)
    assert message.startswith("DataFrame row 3 (index 103): lat_deg: "), message
    reason = message[len("DataFrame row 3 (index 103): "):]
    assert "%s:5: %s" % (tmp_path / "bad.csv", reason) in done.stderr
    with pytest.raises(ValueError, match="got t_s"):
        adsbtrack.filter(flight[["t_s"]])
    with pytest.raises(ValueError, match="method must be"):
        adsbtrack.filter(flight, method="ekf")
    with pytest.raises(ValueError, match="needs model"):
        adsbtrack.filter(flight, method="rnn")


def test_rnn_with_a_loaded_model(flight, tmp_path):
    model = adsbtrack.load_model(TINY_MODEL)
    assert model.path == TINY_MODEL
    estimates = adsbtrack.filter(flight, method="rnn", model=model)
    expected, _ = cli_filter(tmp_path, flight, "--method=rnn", "--model=" + TINY_MODEL)
    assert_same_estimates(estimates, expected)
    with pytest.raises(ValueError):
        adsbtrack.load_model(os.path.join(SOURCE, "README.md"))
    assert model.sigma_base == "model"


def test_a_track_centred_model_filters_as_the_command_line(flight, tmp_path):
    with open(TINY_MODEL, "r", encoding="utf-8") as handle:
        document = json.load(handle)
    document["training"]["sigma_base"] = "track"
    path = str(tmp_path / "track.json")
    with open(path, "w", encoding="utf-8") as handle:
        json.dump(document, handle)
    model = adsbtrack.load_model(path)
    assert model.sigma_base == "track"
    estimates = adsbtrack.filter(flight, method="rnn", model=model)
    expected, _ = cli_filter(tmp_path, flight, "--method=rnn", "--model=" + path)
    assert_same_estimates(estimates, expected)
    assert len(estimates.attrs["metrics"]["estimated_noise"]) == 1


def test_the_gil_is_released_while_tuning(flight):
    done = threading.Event()

    def work():
        adsbtrack.tune(flight, starts=1, max_iterations=8, polish_iterations=2,
                       perturbation_rounds=0, kicks=0, final_cloud_samples=0, threads=1)
        done.set()

    worker = threading.Thread(target=work)
    start = time.monotonic()
    worker.start()
    spins = 0
    while not done.is_set():
        spins += 1
    worker.join()
    elapsed = time.monotonic() - start
    # Holding the GIL for the whole fit would leave this loop a few iterations per switch
    # interval (5 ms); free, it runs millions of times a second.
    assert elapsed > 0.2
    assert spins / elapsed > 100000


def test_an_opensky_frame_gives_the_cli_estimates_on_the_original_file(tmp_path):
    # As a user reads the export: icao24 as text, the round-trip float parser.
    frame = pd.read_csv(SAMPLE, dtype={"icao24": str}, float_precision="round_trip")
    estimates = adsbtrack.filter(frame)
    out = tmp_path / "est.csv"
    done = cli("filter", "--input=" + SAMPLE, "--output=%s" % out)
    assert done.returncode == 0, done.stderr
    expected = pd.read_csv(out, float_precision="round_trip", dtype={"icao24": str})
    assert_same_estimates(estimates, expected)
    assert (estimates["icao24"] == "484506").all()


def test_icao24_read_as_numbers_is_refused_with_the_dtype_to_pass(tmp_path):
    # "4e0001" reads as the float 40.0 and "484506" as an integer: neither says its text.
    path = tmp_path / "numbers.csv"
    frame = pd.read_csv(SAMPLE, dtype={"icao24": str}).iloc[:50]
    for address in ("4e0001", "484506"):
        frame.assign(icao24=address).to_csv(path, index=False)
        guessed = pd.read_csv(path)
        assert pd.api.types.is_numeric_dtype(guessed["icao24"])
        with pytest.raises(ValueError, match=r'dtype=\{"icao24": str\}'):
            adsbtrack.filter(guessed)
        with pytest.raises(ValueError, match="icao24 holds numbers"):
            adsbtrack.filter(opensky_to_traffic(guessed))
        as_text = pd.read_csv(path, dtype={"icao24": str})
        assert (adsbtrack.filter(as_text)["icao24"] == address).all()


def test_origin_track_gives_the_cli_estimates_and_local_grids(tmp_path):
    data = traffic_frame().iloc[:200].copy()
    other = data.copy()
    other["icao24"] = "abc123"
    other["latitude"] += 7.0  # 780 km north: x_m, y_m of the shared grid are far from 0
    both = pd.concat([data, other])
    estimates = adsbtrack.filter(both, origin="track")
    expected, _ = cli_filter(tmp_path, both, "--origin=track")
    assert_same_estimates(estimates, expected)
    first = estimates.groupby(["icao24", "segment"]).head(1)
    assert (first[["x_m", "y_m"]].abs() < 100.0).all().all()
    shared = adsbtrack.filter(both)
    assert shared.groupby("icao24")["y_m"].first().abs().max() > 7e5
    with pytest.raises(ValueError, match="origin"):
        adsbtrack.filter(both, origin="aircraft")


def test_malformed_frames_raise_value_error():
    data = traffic_frame().iloc[:100].copy()
    with pytest.raises(ValueError, match="traffic's columns"):
        adsbtrack.filter(data.drop(columns=["track"]))
    no_time = data.copy()
    no_time.loc[no_time.index[7], "timestamp"] = pd.NaT
    with pytest.warns(adsbtrack.DroppedRowsWarning, match="missing value 1"):
        estimates = adsbtrack.filter(no_time)
    assert estimates.attrs["dropped"]["missing value"] == 1
    # A missing value is skipped even under strict, as the CLI's feed readers skip it.
    assert len(adsbtrack.filter(no_time, strict=True)) == len(estimates)
    text = data.copy()
    text["groundspeed"] = text["groundspeed"].astype(object)
    text.loc[text.index[3], "groundspeed"] = "fast"
    with pytest.raises(ValueError, match="column groundspeed"):
        adsbtrack.filter(text)
    flight = adsbtrack.simulate(seed=7, count=1)[0].iloc[:50].copy()
    flight["lat_deg"] = flight["lat_deg"].astype(object)
    flight.loc[flight.index[2], "lat_deg"] = "north"
    with pytest.raises(ValueError, match="column lat_deg"):
        adsbtrack.filter(flight)
    with pytest.raises(ValueError, match="latitude appear more than once"):
        adsbtrack.filter(pd.concat([data, data[["latitude"]]], axis=1))
    with pytest.raises(ValueError, match="no usable rows"):
        adsbtrack.filter(data.iloc[:0])
    with pytest.raises(ValueError, match="DataFrame or a file path"):
        adsbtrack.filter([1, 2, 3])


MODES_TWO_AIRCRAFT = os.path.join(SOURCE, "tests", "core", "io", "data", "modes_two_aircraft.avr")


def test_broadcast_noise_on_a_mode_s_file_is_the_cli_flag(tmp_path):
    """noise="broadcast" on a raw Mode S file: the categories each aircraft broadcast (NACp 9
    and NACv 2; NACp 10 without NACv) over its estimate, to the CLI's last bit."""
    estimates = adsbtrack.filter(MODES_TWO_AIRCRAFT, noise="broadcast")
    out, metrics_path = tmp_path / "e.csv", tmp_path / "m.json"
    done = cli("filter", "--input=" + MODES_TWO_AIRCRAFT, "--output=%s" % out,
               "--metrics=%s" % metrics_path, "--noise=broadcast")
    assert done.returncode == 0, done.stderr
    expected = pd.read_csv(out, float_precision="round_trip", dtype={"icao24": str})
    assert_same_estimates(estimates, expected)
    metrics = json.loads(metrics_path.read_text())
    assert estimates.attrs["metrics"] == metrics
    sources = sorted(entry["r_sigma_source"][0] + "/" + entry["r_sigma_source"][3]
                     for entry in metrics["estimated_noise"])
    assert sources == ["NACp 10/estimate", "NACp 9/NACv 2"]
    plain = adsbtrack.filter(MODES_TWO_AIRCRAFT)
    assert "noise_source" not in plain.attrs["metrics"]
    assert not np.array_equal(plain["x_m"].to_numpy(), estimates["x_m"].to_numpy())


def test_broadcast_noise_on_a_frame_says_it_is_the_estimate(flight):
    estimates = adsbtrack.filter(flight, noise="broadcast")
    assert estimates.attrs["metrics"]["noise_source"] == "broadcast"
    assert "as with --noise=estimate" in estimates.attrs["metrics"]["noise_source_note"]
    plain = adsbtrack.filter(flight)
    assert np.array_equal(plain["x_m"].to_numpy(), estimates["x_m"].to_numpy())
    with pytest.raises(ValueError, match="noise must be estimate or broadcast"):
        adsbtrack.filter(flight, noise="nacp")
    with pytest.raises(ValueError, match="needs method imm or adaptive"):
        adsbtrack.filter(flight, noise="broadcast", method="kf6d")
    with pytest.raises(ValueError, match="needs method imm or adaptive"):
        adsbtrack.filter(flight, noise="broadcast", noise_estimate=False)


def test_crossval_of_a_frame_is_the_command_on_its_file(tmp_path):
    frame = pd.read_csv(SAMPLE, dtype={"icao24": str}, float_precision="round_trip")
    scores = adsbtrack.crossval(frame, bootstrap_resamples=200, names=["B737"])
    done = cli("crossval", "--inputs=" + SAMPLE, "--out=%s" % (tmp_path / "out"),
               "--bootstrap_resamples=200")
    assert done.returncode == 0, done.stderr
    expected = json.loads((tmp_path / "out" / "crossval.json").read_text())
    assert list(scores["file"].unique()) == ["B737", "pooled"]
    methods = ["raw-interp", "filter-smooth", "kf6d-smoother", "raw-extrap", "filter", "kf6d"]
    assert sorted(scores["method"].unique()) == sorted(methods)
    for method in methods:
        row = scores[(scores["file"] == "B737") & (scores["method"] == method)].iloc[0]
        want = expected["files"][0]["methods"][method]
        assert row["rms_m"] == want["rms_m"] and row["scored"] == want["n"]
        if method.startswith("raw"):
            assert np.isnan(row["difference_m2"]) and row["at_least_as_close_as_raw"] is None
        else:
            assert row["difference_m2"] == want["vs_raw"]["difference_m2"]
            assert row["reference"] == ("raw-interp" if row["kind"] == "offline" else "raw-extrap")
    assert "| B737 |" in scores.attrs["markdown"]
    assert scores.attrs["document"]["hold_out_phase"] == 4


def test_crossval_all_phases_scores_every_fix_and_params_add_their_methods():
    frame = pd.read_csv(SAMPLE, dtype={"icao24": str}, float_precision="round_trip")
    one = adsbtrack.crossval(SAMPLE, bootstrap_resamples=200)
    every = adsbtrack.crossval(SAMPLE, bootstrap_resamples=200, all_phases=True)
    scored = lambda s: s[(s["file"] == "pooled") & (s["method"] == "filter")]["scored"].iloc[0]
    assert scored(every) > 4 * scored(one)
    assert every.attrs["document"]["hold_out_phase"] == "all"
    params = adsbtrack.tune(frame, starts=1, max_iterations=3)
    with_params = adsbtrack.crossval(frame, params, bootstrap_resamples=200)
    assert {"params", "params-smooth"} <= set(with_params["method"])


def test_crossval_refuses_bad_input_with_the_tables_name(tmp_path):
    with pytest.raises(ValueError, match="names must name every table"):
        adsbtrack.crossval([SAMPLE, SAMPLE], names=["one"])
    with pytest.raises(ValueError, match="no recording"):
        adsbtrack.crossval([])
    bad = pd.read_csv(SAMPLE, dtype={"icao24": str}).iloc[:5]  # too few fixes to hold one out
    with pytest.raises(ValueError, match="short: no held-out fix can be scored"):
        adsbtrack.crossval(bad, names=["short"])
    with pytest.raises(ValueError, match="bootstrap_resamples"):
        adsbtrack.crossval(SAMPLE, bootstrap_resamples=0)
    malformed = tmp_path / "malformed.csv"
    malformed.write_text(open(SAMPLE).readline() +
                         "1527699601,484506,52.4,north,136.4,174.6,0,TRA051,FALSE,FALSE,FALSE,"
                         "7051,1828.8,1889.8,1527699598.7,1527699600.9,1527699600\n")
    with pytest.raises(ValueError, match="^crossval: mine:2: lon: not a number$"):
        adsbtrack.crossval([malformed], strict=True, names=["mine"])
