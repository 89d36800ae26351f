"""Rates from time series with their uncertainty (block averaging)."""
import math


def slope(t, y):
    """least-squares slope of y against t (nan with fewer than two distinct times)"""
    n = len(t)
    if n < 2:
        return float("nan")
    tm, ym = sum(t) / n, sum(y) / n
    den = sum((x - tm) ** 2 for x in t)
    return sum((x - tm) * (v - ym) for x, v in zip(t, y)) / den if den > 0 else float("nan")


def mean_stderr(values):
    """mean and standard error of the mean of independent values (stderr nan for one value)"""
    n = len(values)
    if n == 0:
        raise ValueError("no values")
    mean = sum(values) / n
    if n < 2:
        return mean, float("nan")
    return mean, math.sqrt(sum((x - mean) ** 2 for x in values) / (n - 1) / n)


def window(t, y, t0, t1):
    """the samples (t, y) with t0 <= t <= t1"""
    sel = [(a, b) for a, b in zip(t, y) if t0 <= a <= t1]
    return [a for a, _ in sel], [b for _, b in sel]


def discharge_rate(rows, t0=None, t1=None, blocks=5):
    """rate of a mass-against-time record (rows of (t, m, ...)): the least-squares slope over
    [t0, t1] (default: from a third of the record to its end) and the standard error of the
    mean of the blocks' end-to-end rates (the window cut into `blocks` equal runs of samples).
    Returns (rate, stderr, t0, t1)."""
    t = [r[0] for r in rows]
    m = [r[1] for r in rows]
    if not t:
        raise ValueError("no data")
    t0 = t[-1] / 3.0 if t0 is None else t0
    t1 = t[-1] if t1 is None else t1
    ts, ms = window(t, m, t0, t1)
    if len(ts) < 2 * blocks:
        raise ValueError("too few samples in [%g, %g] for %d blocks" % (t0, t1, blocks))
    per = len(ts) // blocks
    rb = [(ms[(k + 1) * per - 1] - ms[k * per]) / (ts[(k + 1) * per - 1] - ts[k * per]) for k in range(blocks)]
    return slope(ts, ms), mean_stderr(rb)[1], t0, t1


def block_slope(t, y, blocks=5):
    """least-squares slope of the whole series and the standard error of the mean of the
    least-squares slopes of `blocks` equal runs of samples"""
    per = len(t) // blocks
    if per < 2:
        raise ValueError("too few samples (%d) for %d blocks" % (len(t), blocks))
    sb = [slope(t[k * per:(k + 1) * per], y[k * per:(k + 1) * per]) for k in range(blocks)]
    return slope(t, y), mean_stderr(sb)[1]
