#!/usr/bin/env python3
"""How certain is one window's mean AoR? Reads a long run's series.csv (`repose run --out DIR`,
columns t_s, aor_deg) and, for windows of WINDOW_S seconds from FROM_S on, prints:

- the scatter of the means of consecutive windows (what a run of that window would report as
  its mean, run after run), next to the mean of each window's own standard error as the engine
  computes it (Sokal's windowed autocorrelation sum, `mean_standard_error`);
- the integrated autocorrelation time of the whole series from overlapping batch means, at
  batch lengths up to a third of the series, so a slow component shows as a tau that still grows.

Usage: series_error.py SERIES.csv FROM_S WINDOW_S [WINDOW_S ...]
"""
import math
import statistics
import sys


def read_series(path, from_s):
    with open(path) as f:
        next(f)
        rows = [line.split(",") for line in f if line.strip()]
    return [float(a) for t, a in rows if float(t) > from_s + 1e-9]


def sokal_tau(y):
    """The engine's estimate: 1 + 2 sum rho(k) up to the first lag M >= 5 tau(M), at least 1."""
    n = len(y)
    m = sum(y) / n
    d = [v - m for v in y]
    c0 = sum(v * v for v in d) / n
    if c0 <= 0.0:
        return 1.0
    tau = 1.0
    for lag in range(1, n // 2):
        tau += 2.0 * sum(d[i] * d[i + lag] for i in range(n - lag)) / n / c0
        if lag >= 5.0 * tau:
            break
    return max(1.0, tau)


def own_sem(y):
    return math.sqrt(statistics.variance(y) * sokal_tau(y) / len(y))


def obm_tau(y, b):
    """Integrated autocorrelation time [samples] from overlapping batch means of length b."""
    n = len(y)
    m = sum(y) / n
    s = sum(y[:b])
    total = (s / b - m) ** 2
    for i in range(b, n):
        s += y[i] - y[i - b]
        total += (s / b - m) ** 2
    var_of_mean = b * total / ((n - b) * (n - b + 1))
    return n * var_of_mean / statistics.variance(y)


def main():
    if len(sys.argv) < 4:
        sys.exit(__doc__)
    dt = 0.1
    y = read_series(sys.argv[1], float(sys.argv[2]))
    n = len(y)
    print(f"{n} samples ({n * dt:.1f} s) from t = {sys.argv[2]} s: mean {statistics.mean(y):.3f} "
          f"deg, series std {statistics.stdev(y):.3f} deg")
    for w in map(float, sys.argv[3:]):
        size = int(round(w / dt))
        blocks = [y[k:k + size] for k in range(0, n - size + 1, size)]
        if len(blocks) < 2:
            print(f"window {w:g} s: fewer than two windows")
            continue
        means = [statistics.mean(b) for b in blocks]
        sems = [own_sem(b) for b in blocks]
        print(f"window {w:g} s: {len(blocks)} windows, means "
              + " ".join(f"{m:.2f}" for m in means)
              + f"; their sd {statistics.stdev(means):.3f} deg, mean own standard error "
              f"{statistics.mean(sems):.3f} deg")
    print("batch length [s]  tau [s]  standard error of the whole series' mean [deg]")
    var = statistics.variance(y)
    b = 5
    while b <= n // 3:
        tau = obm_tau(y, b)
        print(f"{b * dt:16.1f}  {tau * dt:7.2f}  {math.sqrt(var * tau / n):.3f}")
        b *= 2


if __name__ == "__main__":
    main()
