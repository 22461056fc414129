"""Paired statistics for intervote experiments: every method meets the same worlds (the runs of a
(rate, run) share a world seed), so methods are compared on per-(rate, run) differences.

- paired(): the two methods' values on the (rate, run) keys both have, checking the world seeds;
- wilcoxon(), ttest(): the signed-rank and the paired t test of the differences (two-sided);
- mcnemar(): the exact McNemar test of paired successes;
- kendall(): Kendall's tau of a value against the change rate (a trend over rates);
- holm(): Holm's step-down adjustment of a family of p-values;
- km_median(), restricted_mean(): steps to the target over all runs, the step limit censoring
  the runs that did not arrive.
Uses SciPy (Debian's python3-scipy) for the distributions.
"""

import math
import warnings

from scipy import stats


class WorldMismatch(Exception):
    pass


def paired(a, b, value):
    """a, b: {(rate, run): row}; value(row) -> number. Returns two aligned lists over the keys both
    have. Raises WorldMismatch when a shared key's rows do not share a world seed (an unpaired
    database)."""
    keys = sorted(set(a) & set(b))
    for k in keys:
        if a[k]["world_seed"] != b[k]["world_seed"]:
            raise WorldMismatch(f"rate {k[0]:g}, run {k[1]}: different world seeds")
    return [value(a[k]) for k in keys], [value(b[k]) for k in keys]


def wilcoxon(x, y):
    """Two-sided Wilcoxon signed-rank p of x - y (zero differences dropped); 1 when all are
    zero."""
    d = [p - q for p, q in zip(x, y)]
    if not any(d):
        return 1.0
    with warnings.catch_warnings():  # a few non-zero differences: SciPy warns, the p stands
        warnings.simplefilter("ignore", UserWarning)
        return float(stats.wilcoxon(d, zero_method="wilcox", alternative="two-sided").pvalue)


def ttest(x, y):
    d = [p - q for p, q in zip(x, y)]
    if len(d) < 2 or all(v == d[0] for v in d):
        return 1.0 if not any(d) else 0.0
    return float(stats.ttest_rel(x, y).pvalue)


def mcnemar(x, y):
    """x, y: paired booleans. Exact two-sided McNemar p (binomial on the discordant pairs), and
    the discordant counts (x only, y only)."""
    only_x = sum(1 for p, q in zip(x, y) if p and not q)
    only_y = sum(1 for p, q in zip(x, y) if q and not p)
    if only_x + only_y == 0:
        return 1.0, only_x, only_y
    return float(stats.binomtest(min(only_x, only_y), only_x + only_y, 0.5).pvalue), only_x, only_y


def kendall(rates, values):
    """Kendall's tau-b of values against rates and its two-sided p."""
    if len(set(rates)) < 2 or len(set(values)) < 2:
        return 0.0, 1.0
    r = stats.kendalltau(rates, values)
    return float(r.statistic), float(r.pvalue)


def holm(pvalues):
    """Holm-adjusted p-values, in the order given."""
    m = len(pvalues)
    order = sorted(range(m), key=lambda i: pvalues[i])
    adjusted = [0.0] * m
    running = 0.0
    for rank, i in enumerate(order):
        running = max(running, min(1.0, (m - rank) * pvalues[i]))
        adjusted[i] = running
    return adjusted


def km_median(steps, success):
    """The Kaplan-Meier median of the steps to the target, a run that did not arrive censored at
    its (last) step; None when fewer than half the runs arrive. With every run followed to the
    same step limit this is the smallest t by which half the runs have arrived."""
    n = len(steps)
    at_risk = n
    survival = 1.0
    times = sorted(set(s for s, ok in zip(steps, success) if ok))
    for t in times:
        events = sum(1 for s, ok in zip(steps, success) if ok and s == t)
        at_risk = sum(1 for s in steps if s >= t)
        survival *= 1 - events / at_risk
        if survival <= 0.5:
            return t
    return None


def restricted_mean(steps):
    """The restricted mean of the steps to the target up to the step limit: a run that did not
    arrive counts the limit (its steps). Every run is followed to the limit, so this is the plain
    mean of the runs' steps."""
    return sum(steps) / len(steps) if steps else math.nan


def fmt_p(p):
    if p is None or math.isnan(p):
        return "–"
    if p < 1e-4:
        return f"{p:.0e}".replace("e-0", "e-")
    return f"{p:.3g}" if p < 0.01 else f"{p:.2f}"
