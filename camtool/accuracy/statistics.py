"""The error analysis of measurements (book chapter 10): the mean and Bessel's sigma, Grubbs'
outlier rejection, Abbe's and Malikov's criteria for systematic error, the chi-square test of
normality with the bins of 10.2.3, skewness and kurtosis, and confidence intervals.

Each function takes the measurements (or their residuals) in the order they were measured, as a
numpy array; scipy.stats gives the t, chi-square and normal distributions.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike


def mean(x: ArrayLike) -> float:
    """The arithmetic mean, the estimate of the true value (Eq 10-1, 10-16; Eq 10-5 prints
    1/(n-1), a misprint: docs/errata.md)."""
    return float(np.mean(np.asarray(x, dtype=float)))


def bessel_sigma(x: ArrayLike) -> float:
    """sigma = sqrt(sum (x_i - mean)^2 / (n - 1)), Bessel's formula (Eq 10-6, 10-18)."""
    return float(np.std(np.asarray(x, dtype=float), ddof=1))


def grubbs_critical(n: int, alpha: float) -> float:
    """Grubbs' critical T for the one-sided test of the largest (or the smallest) of n values at
    the risk alpha (10.2.1 (2)): ((n - 1)/sqrt n) sqrt(t^2 / (n - 2 + t^2)), t the upper alpha/n
    point of Student's t with n - 2 degrees of freedom (the book reads it from Grubbs' table)."""
    from scipy import stats

    t = stats.t.isf(alpha / n, n - 2)
    return (n - 1) / math.sqrt(n) * math.sqrt(t * t / (n - 2 + t * t))


@dataclass(frozen=True)
class GrubbsResult:
    kept: np.ndarray  # indices of the values kept, in order
    rejected: list[int]  # indices rejected, in the order they were found
    criticals: list[float]  # the critical T at each rejection


def grubbs(x: ArrayLike, alpha: float = 0.05, max_share: float = 0.25) -> GrubbsResult:
    """Grubbs' criterion iterated (10.2.1 (2), Eq 10-5..10-8): T_1 = (x_max - mean)/sigma and
    T_2 = (mean - x_min)/sigma against the one-sided critical value; the value of the larger T
    beyond it is removed, and the test is made again on the rest until neither end is beyond.
    Stops at max_share of the values removed (the book asks whether 1-5 % were)."""
    x = np.asarray(x, dtype=float)
    keep = np.arange(len(x))
    rejected: list[int] = []
    criticals: list[float] = []
    while len(keep) >= 3 and len(rejected) < max_share * len(x):
        v = x[keep]
        m, s = mean(v), bessel_sigma(v)
        if s == 0.0:
            break
        hi, lo = int(np.argmax(v)), int(np.argmin(v))
        T1, T2 = (v[hi] - m) / s, (m - v[lo]) / s
        g = grubbs_critical(len(v), alpha)
        if max(T1, T2) <= g:
            break
        j = hi if T1 >= T2 else lo
        rejected.append(int(keep[j]))
        criticals.append(g)
        keep = np.delete(keep, j)
    return GrubbsResult(keep, rejected, criticals)


@dataclass(frozen=True)
class Criterion:
    """A criterion for systematic error: its statistic, the bound at the risk alpha and the
    verdict, with the book's bound and verdict beside them."""

    value: float
    bound: float
    present: bool
    book_bound: float
    book_present: bool


def abbe(residuals: ArrayLike, alpha: float = 0.05) -> Criterion:
    """Abbe's criterion for a periodic systematic error (Eq 10-9): with the residuals u_i in the
    order measured, C = |1 - sum (u_i - u_(i+1))^2 / (2 sum u_i^2)|. The book finds an error when
    C > 1/sqrt n; but 1/sqrt n is the standard deviation of 1 - C's ratio for independent normal
    errors (von Neumann's ratio), so that bound flags 32 % of pure noise. camtool's verdict takes
    C > z_(1 - alpha/2) / sqrt n; the book's is beside it (docs/errata.md)."""
    from scipy import stats

    u = np.asarray(residuals, dtype=float)
    value = abs(1.0 - float(np.sum(np.diff(u) ** 2)) / (2.0 * float(np.sum(u * u))))
    book = 1.0 / math.sqrt(len(u))
    bound = float(stats.norm.isf(alpha / 2.0)) * book
    return Criterion(value, bound, value > bound, book, value > book)


def malikov(residuals: ArrayLike, alpha: float = 0.05) -> Criterion:
    """Malikov's criterion for a progressive (drifting) systematic error (Eq 10-10): D, the sum
    of the first half's residuals less the second half's (for odd n the middle value in both),
    'significantly not zero'. The usual reading, |D| >= max |u_i|, is no test of significance:
    for n independent errors D has the standard deviation sigma sqrt n, larger than max |u_i|
    from a handful of values on, so the rule finds a drift in 62 % of pure noise at n = 10 and
    83 % at n = 200. camtool's verdict takes |D| > z_(1 - alpha/2) sigma sqrt n; the rule
    |D| >= max |u_i| is the book's verdict beside it."""
    from scipy import stats

    u = np.asarray(residuals, dtype=float)
    n = len(u)
    k = (n + 1) // 2
    D = float(np.sum(u[:k]) - np.sum(u[n - k :]))
    book = float(np.max(np.abs(u)))
    bound = float(stats.norm.isf(alpha / 2.0)) * float(np.std(u, ddof=1)) * math.sqrt(n)
    return Criterion(D, bound, abs(D) > bound, book, abs(D) >= book)


def bin_count(n: int) -> int:
    """K, the histogram's intervals for n values (10.2.3 (6)): n/5 + 1 up to 50, n/8 + 1 up to
    100, and above it n/12 (10.3.3; 10.2.3 prints n/2, a misprint: docs/errata.md)."""
    if n <= 50:
        return n // 5 + 1
    if n <= 100:
        return n // 8 + 1
    return n // 12


@dataclass(frozen=True)
class ChiSquare:
    chi2: float
    dof: int
    p_value: float
    critical: float  # the chi-square of the risk alpha at dof
    normal: bool
    edges: np.ndarray  # the bins after merging, outer edges at the data's extremes
    observed: np.ndarray
    expected: np.ndarray


#: The least expected count of a bin in the chi-square test (Cochran's rule).
MIN_EXPECTED = 5.0


def chi_square_normality(x: ArrayLike, alpha: float = 0.05) -> ChiSquare:
    """Pearson's chi-square test that x is normal with its own mean and sigma (10.2.3 (6) 3),
    Eq 10-20): K equal intervals over [min, max] (`bin_count`), the outer two open to infinity,
    the expected counts n (F(b_(i+1)) - F(b_i)) of the fitted normal; neighbouring intervals are
    merged until each expects at least MIN_EXPECTED. k - 3 degrees of freedom
    (the mean and sigma are estimated). The book's Eq 10-20 writes it in frequencies f_i = n_i/n,
    which divides the statistic by n; its program's f_i0 = n/k are the counts of a uniform
    distribution: docs/errata.md."""
    from scipy import stats

    x = np.asarray(x, dtype=float)
    n = len(x)
    m, s = mean(x), bessel_sigma(x)
    K = max(bin_count(n), 4)
    edges = np.linspace(x.min(), x.max(), K + 1)
    observed = np.histogram(x, edges)[0].astype(float)
    cdf = stats.norm.cdf(edges, m, s)
    cdf[0], cdf[-1] = 0.0, 1.0
    expected = n * np.diff(cdf)
    edges, observed, expected = _merge_small(edges, observed, expected)
    dof = len(observed) - 3
    if dof < 1:
        raise ValueError(f"{n} values make too few intervals for the chi-square test (need at least 4 of "
                         f"{MIN_EXPECTED:g} expected values each)")
    chi2 = float(np.sum((observed - expected) ** 2 / expected))
    p = float(stats.chi2.sf(chi2, dof))
    return ChiSquare(chi2, dof, p, float(stats.chi2.isf(alpha, dof)), p >= alpha, edges, observed, expected)


def _merge_small(edges: np.ndarray, observed: np.ndarray, expected: np.ndarray):
    """Group neighbouring intervals from the left until each group expects at least
    MIN_EXPECTED values; a short group left at the right end joins the one before it (one pass,
    so a long file's thousands of intervals stay cheap)."""
    e, o, x = [float(edges[0])], [], []
    acc_o = acc_x = 0.0
    for k in range(len(expected)):
        acc_o += observed[k]
        acc_x += expected[k]
        if acc_x >= MIN_EXPECTED:
            e.append(float(edges[k + 1]))
            o.append(acc_o)
            x.append(acc_x)
            acc_o = acc_x = 0.0
    if acc_x > 0.0 or acc_o > 0.0:
        if x:
            o[-1] += acc_o
            x[-1] += acc_x
            e[-1] = float(edges[-1])
        else:
            e.append(float(edges[-1]))
            o.append(acc_o)
            x.append(acc_x)
    return np.array(e), np.array(o), np.array(x)


def skewness_kurtosis(x: ArrayLike) -> dict[str, float]:
    """The shape of the distribution (10.2.3 (6) 4)): the skewness g1 = (1/n) sum z^3 and the
    excess kurtosis g2 = (1/n) sum z^4 - 3 (z = (x - mean)/sigma, sigma with 1/n), both zero for
    a normal distribution, and their standard normal statistics g1/sqrt(6/n) and g2/sqrt(24/n)
    (the book's Eq 10-21 and 10-22 print these with the square root misplaced: docs/errata.md)."""
    from scipy import stats

    x = np.asarray(x, dtype=float)
    n = len(x)
    g1 = float(stats.skew(x, bias=True))
    g2 = float(stats.kurtosis(x, fisher=True, bias=True))
    return {"skewness": g1, "excess_kurtosis": g2, "skewness_z": g1 / math.sqrt(6.0 / n),
            "kurtosis_z": g2 / math.sqrt(24.0 / n)}


#: The confidence levels of 10.2.3 (4) [%]; the book's coefficients 1, 2, 2.58 and 3 are these
#: rounded.
CONFIDENCE_LEVELS = (68.0, 95.0, 99.0, 99.73)


def confidence_coefficient(level_pct: float) -> float:
    """k of Delta = k sigma (Eq 10-15): the two-sided normal quantile of the level, k = z at
    (1 + p)/2 (Table 10-1: 1.95996 at 95 %, 2.57583 at 99 %)."""
    from scipy import stats

    return float(stats.norm.isf((1.0 - level_pct / 100.0) / 2.0))


def confidence_intervals(x: ArrayLike) -> list[dict[str, float]]:
    """mean +- k sigma at each of CONFIDENCE_LEVELS (10.3.1 (2)): the range of the measurements."""
    m, s = mean(x), bessel_sigma(x)
    out = []
    for level in CONFIDENCE_LEVELS:
        k = confidence_coefficient(level)
        out.append({"level_pct": level, "k": k, "half_width": k * s, "low": m - k * s, "high": m + k * s})
    return out
