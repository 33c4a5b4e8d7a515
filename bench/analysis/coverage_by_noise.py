#!/usr/bin/env python3
"""Where the sigma columns' 95 % intervals miss the truth: by the level of the added noise.

usage: coverage_by_noise.py ESTIMATES.csv [ESTIMATES.csv ...]

Each file is `filter` (or `filter --smooth`) output for one development flight, with its truth
and its generator's noise columns (true_x_m, true_y_m, sigma_x_m, sigma_y_m, noise_sigma_h_m;
docs/interfaces.md). The rows are split into four quarters by noise_sigma_h_m, the standard
deviation the generator drew the horizontal noise with (for `real-dev`, 3 m + 1 m per km of
range to its station). Printed per flight and quarter: the range of noise_sigma_h_m (m), the
median of the filter's sigma_x_m (m), and the share of rows whose truth lies within
+-1.96 sigma of the estimate on x and on y (%).

A filter with one observation-noise level per track (the default's estimate) reports sigmas
that hardly change with the noise level, so its intervals are too wide where the noise is small
and too narrow where it is large; the per-flight coverage is the mixture. The noise columns
are read here to explain a figure, never to choose anything.
"""
import sys

import numpy as np

from analysis_inputs import read_csv_with

COLUMNS = ("x_m", "y_m", "true_x_m", "true_y_m", "sigma_x_m", "sigma_y_m", "noise_sigma_h_m")
QUARTERS = 4
Z95 = 1.96


def quarters(path):
    d = read_csv_with(path, COLUMNS, "filter output with truth and noise columns", COLUMNS,
                      comment="#")
    d = d.dropna(subset=list(COLUMNS))
    if len(d) < QUARTERS:
        sys.exit(f"{path}: {len(d)} rows with truth, sigmas and noise columns: too few to split")
    noise = d["noise_sigma_h_m"].to_numpy()
    order = np.argsort(noise, kind="stable")
    inside_x = np.abs(d["x_m"] - d["true_x_m"]).to_numpy() <= Z95 * d["sigma_x_m"].to_numpy()
    inside_y = np.abs(d["y_m"] - d["true_y_m"]).to_numpy() <= Z95 * d["sigma_y_m"].to_numpy()
    sigma_x = d["sigma_x_m"].to_numpy()
    rows = []
    for part in np.array_split(order, QUARTERS):
        rows.append({
            "noise_min": float(noise[part].min()),
            "noise_max": float(noise[part].max()),
            "sigma_x": float(np.median(sigma_x[part])),
            "inside_x": float(inside_x[part].mean()),
            "inside_y": float(inside_y[part].mean()),
        })
    return rows


def main(paths):
    if not paths:
        print(__doc__.strip().splitlines()[2], file=sys.stderr)
        return 2
    results = [quarters(path) for path in paths]  # every file read before anything is printed
    header = " | ".join(f"quarter {q + 1}: noise (m), sigma_x (m), x / y in 95 %"
                        for q in range(QUARTERS))
    print(f"| flight | {header} |")
    print("| --- |" + " ---: |" * QUARTERS)
    for path, rows in zip(paths, results):
        name = path.rsplit("/", 1)[-1].rsplit(".", 1)[0]
        cells = " | ".join(
            f"{r['noise_min']:.0f}-{r['noise_max']:.0f}, {r['sigma_x']:.0f},"
            f" {100 * r['inside_x']:.0f} / {100 * r['inside_y']:.0f}" for r in rows)
        print(f"| {name} | {cells} |")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
