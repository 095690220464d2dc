# swimFoam: bio-inspired swimmer simulation on OpenFOAM
# Copyright (C) 2026 swimFoam developers
# License: GPL-3.0-or-later (see LICENSE)
"""Time means over the kinematic periods of a sampled signal."""


def mean_over(ts, values, t0, t1):
    """Trapezoidal time mean of the samples with t0 <= t <= t1 (nan if
    fewer than two)."""
    pairs = [(t, v) for t, v in zip(ts, values) if t0 <= t <= t1]
    if len(pairs) < 2:
        return float("nan")
    area = sum(0.5*(va + vb)*(tb - ta)
               for (ta, va), (tb, vb) in zip(pairs[:-1], pairs[1:]))
    return area/(pairs[-1][0] - pairs[0][0])


def period_means(ts, values, period):
    """(start, end, mean) of every full period [n T, (n + 1) T] the samples
    cover. A history starts one time step after its start time, so a period
    counts when the samples cover all of it but that first step."""
    ts = list(ts)
    values = list(values)
    if len(ts) < 2:
        return []
    first_step = ts[1] - ts[0]
    means = []
    n = 0
    while (n + 1)*period <= ts[-1] + 1e-9*period:
        t0, t1 = n*period, (n + 1)*period
        if t0 >= ts[0] - first_step - 1e-9*period:
            means.append((t0, t1, mean_over(ts, values, t0, t1)))
        n += 1
    return means


def trailing_means(ts, values, windows):
    """Time mean of the signal over the window [t - w, t] ending at every
    sample t (w per sample: e.g. the period of a gait whose frequency
    changes); the trapezoidal integral, interpolated linearly at t - w.
    nan where the window starts before the first sample."""
    import numpy as np
    ts = np.asarray(ts, dtype=float)
    values = np.asarray(values, dtype=float)
    windows = np.broadcast_to(np.asarray(windows, dtype=float), ts.shape)
    integral = np.concatenate(
        ([0.0], np.cumsum(0.5*(values[1:] + values[:-1])*np.diff(ts))))
    start = ts - windows
    means = (integral - np.interp(start, ts, integral))/windows
    means[start < ts[0]] = np.nan
    return means


def step_noise(ts, values, t0, t1, window=11):
    """Step-to-step noise of a sampled signal: the rms of the samples with
    t0 <= t <= t1 minus their centred moving average over `window` samples
    (odd), each average taken over samples of that range only (so the
    residual is over the samples window//2 from either end of it)."""
    import numpy as np
    if window < 1 or window % 2 == 0:
        raise ValueError(f"step_noise: window {window} must be a positive odd number")
    ts = np.asarray(ts, dtype=float)
    v = np.asarray(values, dtype=float)[(ts >= t0) & (ts <= t1)]
    if v.size < window:
        return float("nan")
    average = np.convolve(v, np.ones(window)/window, mode="valid")
    half = window//2
    residual = v[half:v.size - half] - average
    return float(np.sqrt(np.mean(residual**2)))
