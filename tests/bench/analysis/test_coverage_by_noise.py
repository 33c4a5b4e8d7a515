"""bench/analysis/coverage_by_noise.py: the coverage of the sigma columns per quarter of the
generator's noise level, read from filter output."""
import os
import subprocess
import sys

import numpy as np
import pandas as pd

SCRIPT = os.path.join(os.environ.get("ADSBTRACK_SOURCE_DIR", os.path.join(
    os.path.dirname(__file__), "..", "..", "..")), "bench", "analysis", "coverage_by_noise.py")


def run(*paths):
    return subprocess.run([sys.executable, SCRIPT, *map(str, paths)], capture_output=True,
                          text=True, check=False)


def estimates(noise_m, error_in_sigmas):
    """Rows whose x and y errors are error_in_sigmas times a sigma of 10 m."""
    n = len(noise_m)
    return pd.DataFrame({
        "t_s": np.arange(n, dtype=float),
        "x_m": 100.0 + 10.0 * np.asarray(error_in_sigmas),
        "y_m": -10.0 * np.asarray(error_in_sigmas),
        "true_x_m": np.full(n, 100.0), "true_y_m": np.zeros(n),
        "sigma_x_m": np.full(n, 10.0), "sigma_y_m": np.full(n, 10.0),
        "noise_sigma_h_m": np.asarray(noise_m, dtype=float),
    })


def test_each_quarter_of_the_noise_gets_its_own_coverage(tmp_path):
    noise = np.arange(1.0, 41.0)  # 40 rows, 10 per quarter, given shuffled
    error = np.where(noise > 30, 3.0, 0.5)  # the noisiest quarter is outside its interval
    order = np.random.default_rng(1).permutation(40)
    path = tmp_path / "flight.csv"
    estimates(noise[order], error[order]).to_csv(path, index=False)
    result = run(path)
    assert result.returncode == 0, result.stderr
    header, rule, row = result.stdout.splitlines()
    assert header.startswith("| flight | quarter 1:") and rule.startswith("| --- |")
    cells = [c.strip() for c in row.strip("|").split("|")]
    assert cells[0] == "flight"
    assert cells[1] == "1-10, 10, 100 / 100"
    assert cells[3] == "21-30, 10, 100 / 100"
    assert cells[4] == "31-40, 10, 0 / 0"


def test_a_file_without_the_columns_is_named_and_nothing_is_printed(tmp_path):
    good = tmp_path / "good.csv"
    estimates(np.arange(1.0, 9.0), np.zeros(8)).to_csv(good, index=False)
    bad = tmp_path / "bad.csv"
    estimates(np.arange(1.0, 9.0), np.zeros(8)).drop(columns="noise_sigma_h_m").to_csv(
        bad, index=False)
    result = run(good, bad)
    assert result.returncode == 1
    assert result.stdout == ""
    assert str(bad) in result.stderr and "noise_sigma_h_m" in result.stderr


def test_a_field_that_is_not_a_number_is_named_by_file_line_and_column(tmp_path):
    frame = estimates(np.arange(1.0, 9.0), np.zeros(8)).astype(object)
    frame.loc[5, "sigma_y_m"] = "ten"
    path = tmp_path / "words.csv"
    # Two comment lines before the header: data row 5 is line 9 of the file.
    path.write_text("# adsbtrack filter\n# estimates\n" + frame.to_csv(index=False))
    result = run(path)
    assert result.returncode == 1
    assert result.stdout == ""
    assert result.stderr.strip() == f"{path}:9: sigma_y_m: not a number: 'ten'"


def test_without_files_it_prints_its_usage():
    result = run()
    assert result.returncode == 2
    assert result.stderr.startswith("usage: coverage_by_noise.py")
