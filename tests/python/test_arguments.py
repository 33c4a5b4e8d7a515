"""Every argument of filter, tune and simulate is refused exactly where the command line
refuses its flag: each value below goes to both, and the two agree on accepting it. Run by
CTest (tests/python.cmake) with PYTHONPATH at build/python and ADSBTRACK_BINARY set."""

import json
import math
import os

import pandas as pd
import pytest

import adsbtrack
from adsbtrack_testing import SOURCE, cli

FLIGHT = os.path.join(SOURCE, "data", "uav10", "flight10.csv")


@pytest.fixture(scope="module")
def small_flight(tmp_path_factory):
    """The first 40 rows of a committed flight: the CLI filters it in milliseconds."""
    path = tmp_path_factory.mktemp("arguments") / "small.csv"
    with open(FLIGHT, "r", encoding="utf-8") as handle:
        lines = [line for line in handle if not line.startswith("#")][:41]
    path.write_text("".join(lines))
    return str(path)


def flag_text(value):
    if isinstance(value, float) and math.isnan(value):
        return "nan"
    if isinstance(value, float) and math.isinf(value):
        return "inf" if value > 0 else "-inf"
    return repr(value) if isinstance(value, float) else str(value)


def python_refuses(call, name):
    """True when `call` raises ValueError naming the argument `name`; False when it gets
    past the checks (it then fails on the data, which every call here makes bad)."""
    with pytest.raises(ValueError) as raised:
        call()
    message = str(raised.value)
    if message.startswith("data:"):
        return False
    assert name.split("=")[0] in message, message
    return True


NOT_A_TABLE = 42  # every argument is checked before the data


# (argument, value, flags that come with it in the CLI): the flag is --argument=value.
FILTER_CASES = [
    ("gap_s", 0.0), ("gap_s", -1.0), ("gap_s", 1e-3), ("gap_s", 3.2e7), ("gap_s", 3.2e7 + 1),
    ("gap_s", float("nan")), ("gap_s", float("inf")),
    ("central_meridian_deg", 500.0), ("central_meridian_deg", -180.5),
    ("central_meridian_deg", 180.0), ("central_meridian_deg", -180.0),
    ("central_meridian_deg", 5.0), ("central_meridian_deg", float("inf")),
    ("central_meridian_deg", float("nan")),
    ("origin", "file"), ("origin", "track"), ("origin", "aircraft"),
    ("method", "ekf"), ("method", "raw"), ("method", "kf6d"), ("method", "kf6d-smoother"),
    ("method", "adaptive"),
    ("format", "csv"), ("format", "flight"), ("format", "auto"),
    ("kf6d_dt", "real"), ("kf6d_dt", "unit"), ("kf6d_dt", "1s"),
    ("noise", "estimate"), ("noise", "broadcast"), ("noise", "nacp"),
]


@pytest.mark.parametrize("flags,refused", [
    ({"method": "kf6d"}, True), ({"method": "raw"}, True), ({"noise_estimate": False}, True),
    ({"method": "adaptive"}, False), ({}, False),
])
def test_broadcast_noise_is_refused_where_the_cli_refuses_it(small_flight, tmp_path, flags,
                                                              refused):
    done = cli("filter", "--input=" + small_flight, "--output=%s" % (tmp_path / "o.csv"),
               "--noise=broadcast", *["--%s=%s" % (k, str(v).lower()) for k, v in flags.items()])
    assert (done.returncode == 2) == refused, done.stderr
    assert python_refuses(lambda: adsbtrack.filter(NOT_A_TABLE, noise="broadcast", **flags),
                          "noise") == refused


@pytest.mark.parametrize("name,value", FILTER_CASES)
def test_a_filter_argument_is_refused_where_the_cli_refuses_its_flag(small_flight, tmp_path,
                                                                     name, value):
    done = cli("filter", "--input=" + small_flight, "--output=%s" % (tmp_path / "o.csv"),
               "--%s=%s" % (name, flag_text(value)))
    cli_refuses = done.returncode == 2
    if not cli_refuses:
        assert done.returncode == 0, done.stderr
    assert python_refuses(lambda: adsbtrack.filter(NOT_A_TABLE, **{name: value}), name) == \
        cli_refuses, done.stderr


@pytest.mark.parametrize("method,refused", [("imm", False), ("adaptive", False),
                                            ("kf6d", True), ("raw", True)])
def test_smooth_is_refused_where_the_cli_refuses_it(small_flight, tmp_path, method, refused):
    done = cli("filter", "--input=" + small_flight, "--output=%s" % (tmp_path / "o.csv"),
               "--smooth", "--method=" + method)
    assert (done.returncode == 2) == refused, done.stderr
    assert python_refuses(lambda: adsbtrack.filter(NOT_A_TABLE, smooth=True, method=method),
                          "smooth") == refused


def test_rnn_needs_a_model_as_the_cli_needs_model(small_flight, tmp_path):
    done = cli("filter", "--input=" + small_flight, "--output=%s" % (tmp_path / "o.csv"),
               "--method=rnn")
    assert done.returncode == 2 and "--model" in done.stderr
    assert python_refuses(lambda: adsbtrack.filter(NOT_A_TABLE, method="rnn"), "model")
    with pytest.raises(ValueError, match="adsbtrack.Model"):
        adsbtrack.filter(NOT_A_TABLE, method="rnn", model="tiny_lstm.json")


@pytest.mark.parametrize("name,value,refused", [
    ("altitude", "auto", False), ("altitude", "geo", False), ("altitude", "baro", False),
    ("altitude", "gps", True),
    ("max_velocity_age_s", 10.0, False), ("max_velocity_age_s", 1e-3, False),
    ("max_velocity_age_s", 0.0, True), ("max_velocity_age_s", -1.0, True),
    ("max_velocity_age_s", float("nan"), True), ("max_velocity_age_s", float("inf"), True),
])
def test_the_arguments_the_cli_has_no_flag_for_are_checked_as_the_sbs_reader_checks(
        name, value, refused):
    # The SBS-1 reader's ValidateSbsReadOptions: a positive, finite number of seconds.
    assert python_refuses(lambda: adsbtrack.filter(NOT_A_TABLE, **{name: value}), name) == \
        refused


@pytest.mark.parametrize("name,value", [
    ("gap_s", "30"), ("gap_s", True), ("strict", 1), ("smooth", "yes"), ("noise_estimate", None),
    ("central_meridian_deg", "5"), ("method", None),
    ("origin", 1),
])
def test_an_argument_of_the_wrong_type_is_refused(name, value):
    assert python_refuses(lambda: adsbtrack.filter(NOT_A_TABLE, **{name: value}), name)


TUNE_CASES = [
    ("objective", "mse"), ("objective", "rmse"), ("objective", "likelihood"),
    ("starts", -1), ("starts", 0), ("starts", 1000), ("starts", 1001),
    ("threads", 0), ("threads", 1), ("threads", 1024), ("threads", 1025),
    ("max_iterations", 0), ("max_iterations", 1), ("max_iterations", 10000),
    ("max_iterations", 10001),
    ("polish_iterations", 0), ("polish_iterations", 100000), ("polish_iterations", 100001),
    ("perturbation_rounds", -1), ("perturbation_rounds", 0), ("perturbation_rounds", 100),
    ("perturbation_rounds", 101),
    ("perturbation_samples", 0), ("perturbation_samples", 1), ("perturbation_samples", 100001),
    ("kicks", -1), ("kicks", 0), ("kicks", 100), ("kicks", 101),
    ("final_cloud_samples", -1), ("final_cloud_samples", 0), ("final_cloud_samples", 100000),
    ("final_cloud_samples", 100001),
    ("kick_factor", 1.0), ("kick_factor", 0.5), ("kick_factor", 1.0001), ("kick_factor", 1e6),
    ("kick_factor", 1e6 + 1), ("kick_factor", float("nan")),
    ("gap_s", 0.0), ("gap_s", 3.2e7), ("gap_s", 3.3e7),
    ("central_meridian_deg", 500.0), ("central_meridian_deg", 180.0),
]


@pytest.mark.parametrize("name,value", TUNE_CASES)
def test_a_tune_argument_is_refused_where_the_cli_refuses_its_flag(tmp_path, name, value):
    # Every flag is checked before the input is opened: a missing input is what an accepted
    # flag fails on.
    missing = str(tmp_path / "missing.csv")
    done = cli("tune", "--input=" + missing, "--output=%s" % (tmp_path / "p.json"),
               "--%s=%s" % (name, flag_text(value)))
    assert done.returncode == 2
    cli_refuses = "missing.csv" not in done.stderr
    kwargs = {name: value} if name == "objective" else {name: value, "objective": "rmse"}
    assert python_refuses(lambda: adsbtrack.tune([NOT_A_TABLE], **kwargs), name) == \
        cli_refuses, done.stderr


@pytest.mark.parametrize("name,value,refused", [
    ("count", 0, True), ("count", 1, False), ("count", 100000, False), ("count", 100001, True),
    ("noise_scale", 0.0, True), ("noise_scale", -1.0, True), ("noise_scale", 1e-3, False),
    ("noise_scale", 1000.0, False), ("noise_scale", 1000.5, True),
    ("noise_scale", float("nan"), True),
    ("preset", "paper", False), ("preset", "broad", False), ("preset", "fast", True),
    ("seed", -1, True), ("seed", 0, False), ("seed", 2**64 - 1, False), ("seed", 2**64, True),
])
def test_a_simulate_argument_is_refused_where_the_cli_refuses_its_flag(tmp_path, name, value,
                                                                       refused):
    if refused:
        done = cli("simulate", "--out=%s" % (tmp_path / "out"), "--count=1",
                   "--%s=%s" % (name, flag_text(value)))
        assert done.returncode == 2, done.stderr
    # An out_dir that is a file: accepted arguments fail on it, after the checks.
    blocker = tmp_path / "a_file"
    blocker.write_text("")
    kwargs = {"count": 1, name: value}
    with pytest.raises(Exception) as raised:
        adsbtrack.simulate(out_dir=str(blocker), **kwargs)
    names_it = isinstance(raised.value, ValueError) and str(raised.value).startswith(name)
    assert names_it == refused, str(raised.value)


@pytest.mark.parametrize("params", [{"sigma_vw": -1.0}, {"sigma_vw": [1.0, 2.0]},
                                    {"r_sigma": "large"}])
def test_parameters_the_cli_refuses_in_a_file_are_refused_as_a_dict(small_flight, tmp_path,
                                                                    params):
    path = tmp_path / "p.json"
    path.write_text(json.dumps(params))
    done = cli("filter", "--input=" + small_flight, "--output=%s" % (tmp_path / "o.csv"),
               "--params=%s" % path)
    assert done.returncode == 2, done.stderr
    with pytest.raises(ValueError, match="params"):
        adsbtrack.filter(small_flight, params=params)
    with pytest.raises(ValueError, match="p.json"):
        adsbtrack.filter(small_flight, params=str(path))
