#!/usr/bin/env python3
"""Does a model of the position stamps' error bring a smoother closer to held-out real fixes?

usage: stamp_error_smoother.py OPENSKY.csv

One aircraft's OpenSky state vectors (the sample opensky-belevingsvlucht-head.csv), with the
held-out-fix protocol of docs/crossval.md: a fix is a distinct `lastposupdate` of a row in the
air, the fixes i mod 5 = 4 are held out, and a held-out fix is scored by the horizontal
distance to the linear interpolation between the smoothed estimates at its kept neighbours
(local east-north metres, R = 6,371,000 m).

The smoother is a constant-velocity Kalman filter and Rauch-Tung-Striebel pass over the kept
fixes, state (x, y, vx, vy), white-noise acceleration sigma_a = 1.6 m s^-3/2 (the track's fit),
the reported velocity observed with sigma_v = 0.46 m/s, and the position observed with
    R_pos = sigma_p^2 I + sigma_t^2 v v^T,
v the reported velocity: a stamp off by delta (s) puts the fix v delta along the track, so
sigma_t (s) is the stamps' error. Printed: raw interpolation and the smoother for several
(sigma_p, sigma_t), RMS / median (m).
"""
import sys

import numpy as np

from analysis_inputs import east_north_m, read_fixes

SIGMA_V_MPS = 0.46
SIGMA_A = 1.6


def load(path):
    g = read_fixes(path, ("heading",))
    xy = np.c_[east_north_m(g["lat"].to_numpy(), g["lon"].to_numpy(), g["lat"].mean(),
                            g["lon"].mean())]
    heading = np.radians(g["heading"].to_numpy())
    speed = g["velocity"].to_numpy()
    v = np.c_[speed * np.sin(heading), speed * np.cos(heading)]
    return g["lastposupdate"].to_numpy(), xy, v


def smooth(t, z, v, sigma_p, sigma_t):
    n = len(t)
    x, p = np.zeros((n, 4)), np.zeros((n, 4, 4))
    x_pred, p_pred = np.zeros((n, 4)), np.zeros((n, 4, 4))
    f = [None] * n
    for k in range(n):
        r = np.zeros((4, 4))
        r[:2, :2] = sigma_p**2 * np.eye(2) + sigma_t**2 * np.outer(v[k], v[k])
        r[2:, 2:] = SIGMA_V_MPS**2 * np.eye(2)
        obs = np.r_[z[k], v[k]]
        if k == 0:
            x[k], p[k] = obs, r
            x_pred[k], p_pred[k] = obs, r
            continue
        dt = t[k] - t[k - 1]
        fk = np.eye(4)
        fk[0, 2] = fk[1, 3] = dt
        q1 = SIGMA_A**2 * np.array([[dt**3 / 3, dt**2 / 2], [dt**2 / 2, dt]])
        q = np.zeros((4, 4))
        q[np.ix_([0, 2], [0, 2])] = q1
        q[np.ix_([1, 3], [1, 3])] = q1
        f[k] = fk
        x_pred[k] = fk @ x[k - 1]
        p_pred[k] = fk @ p[k - 1] @ fk.T + q
        gain = p_pred[k] @ np.linalg.inv(p_pred[k] + r)
        x[k] = x_pred[k] + gain @ (obs - x_pred[k])
        p[k] = (np.eye(4) - gain) @ p_pred[k]
    xs = x.copy()
    for k in range(n - 2, -1, -1):
        g = p[k] @ f[k + 1].T @ np.linalg.inv(p_pred[k + 1])
        xs[k] = x[k] + g @ (xs[k + 1] - x_pred[k + 1])
    return xs[:, :2]


def main(argv):
    if len(argv) != 1:
        print("usage: stamp_error_smoother.py OPENSKY.csv", file=sys.stderr)
        return 2
    t, xy, v = load(argv[0])
    held = np.arange(len(t)) % 5 == 4
    tk, zk, vk = t[~held], xy[~held], v[~held]
    th, zh = t[held], xy[held]
    at = np.searchsorted(tk, th)
    scored = (at > 0) & (at < len(tk))

    def score(estimate):
        ex = np.interp(th, tk, estimate[:, 0])
        ey = np.interp(th, tk, estimate[:, 1])
        e = np.hypot(ex - zh[:, 0], ey - zh[:, 1])[scored]
        return np.sqrt(np.mean(e**2)), np.median(e)

    print("| method | sigma_p (m) | sigma_t (s) | RMS / median (m) |")
    print("| --- | ---: | ---: | ---: |")
    print("| raw interpolation | | | %.1f / %.1f |" % score(zk))
    for sigma_p, sigma_t in [(18, 0), (6, 0), (3, 0), (3, 0.1), (3, 0.2), (3, 0.3), (3, 0.5)]:
        print("| smoother | %g | %g | %.1f / %.1f |" % ((sigma_p, sigma_t) +
                                                      score(smooth(tk, zk, vk, sigma_p, sigma_t))))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
