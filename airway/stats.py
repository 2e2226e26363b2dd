"""Statistics of success-rate studies, on statsmodels and scipy.

Intervals (Wilson, Clopper-Pearson), logistic regression with a penalized
fallback when outcomes separate, the weighted first-pass success of eq. 5.1,
time-to-intubate exceedance (180 s and BMI-dependent safe apnoea), power and
sample size for two proportions, and the paired McNemar test; the literature
anchors they are compared with (``load_anchors``).
"""

import warnings
from pathlib import Path

import numpy as np
import yaml
from scipy import stats as sps
from scipy.optimize import brentq
from statsmodels.stats.contingency_tables import mcnemar
from statsmodels.stats.proportion import power_proportions_2indep, proportion_confint

from plants.common.validation import require_in_range, require_nonnegative

ANCHORS = Path(__file__).parent / "params" / "anchors.yaml"


def load_anchors(path: str | Path | None = None) -> dict:
    """The literature anchors: setting shares and first-pass rates of eq. 5.1, traditional
    intubation and the trial's traditional arm (``airway/params/anchors.yaml`` by default)."""
    return yaml.safe_load(Path(path or ANCHORS).read_text())


def wilson(successes: int, n: int, alpha: float = 0.05) -> tuple[float, float]:
    """Wilson score interval of a binomial proportion."""
    _check_counts(successes, n)
    lo, hi = proportion_confint(successes, n, alpha=alpha, method="wilson")
    return float(lo), float(hi)


def clopper_pearson(successes: int, n: int, alpha: float = 0.05) -> tuple[float, float]:
    """Exact (Clopper-Pearson) interval of a binomial proportion."""
    _check_counts(successes, n)
    lo, hi = proportion_confint(successes, n, alpha=alpha, method="beta")
    return float(lo), float(hi)


def _check_counts(successes, n):
    if int(n) != n or n < 1:
        raise ValueError(f"n must be an integer >= 1, got {n!r}")
    if int(successes) != successes or not 0 <= successes <= n:
        raise ValueError(f"successes must be an integer in [0, n = {n}], got {successes!r}")


def weighted_fps(shares: dict[str, float], first_pass: dict[str, float]) -> float:
    """Eq. 5.1: sum over settings of (share of intubations) x (first-pass success)."""
    if set(shares) != set(first_pass):
        raise ValueError(f"shares and first_pass must name the same settings, got "
                         f"{sorted(shares)} and {sorted(first_pass)}")
    for k in shares:
        require_in_range(f"shares.{k}", shares[k], 0.0, 1.0, closed_high=True)
        require_in_range(f"first_pass.{k}", first_pass[k], 0.0, 1.0, closed_high=True)
    total = sum(shares.values())
    if not np.isclose(total, 1.0, atol=1e-6):
        raise ValueError(f"shares must sum to 1, got {total:g}")
    return float(sum(shares[k] * first_pass[k] for k in shares))


def safe_apnoea_s(bmi, normal=(595.0, 25.0), obese=(196.0, 45.0)) -> np.ndarray:
    """Time (s) to SpO2 90 % after preoxygenation, interpolated in BMI.

    Berthoud MC et al., Br J Anaesth 1991;67:464: 595 +- 142 s at normal weight
    and 196 +- 80 s in morbid obesity; taken at BMI 25 and 45 and held beyond.
    """
    bmi = np.asarray(bmi, float)
    (t0, b0), (t1, b1) = normal, obese
    return np.interp(bmi, [b0, b1], [t0, t1])


def exceedance(times_s, limit_s) -> float:
    """Share of times above a limit (a scalar or one limit per time)."""
    t = np.asarray(times_s, float)
    return float(np.mean(t > np.broadcast_to(np.asarray(limit_s, float), t.shape)))


def power_two_proportions(p1: float, p2: float, n_per_arm: float, alpha: float = 0.05) -> float:
    """Power of the two-sided z test of two independent proportions (statsmodels)."""
    require_in_range("p1", p1, 0.0, 1.0, closed_high=True)
    require_in_range("p2", p2, 0.0, 1.0, closed_high=True)
    require_nonnegative("n_per_arm", n_per_arm)
    if p1 == p2:
        return float(alpha)
    return float(power_proportions_2indep(p1 - p2, p2, n_per_arm, ratio=1.0, alpha=alpha,
                                          alternative="two-sided").power)


def n_for_power(p1: float, p2: float, power: float = 0.8, alpha: float = 0.05) -> float:
    """Attempts per arm for ``power`` with that test (inf when the rates are equal)."""
    if p1 == p2:
        return float("inf")
    return float(brentq(lambda n: power_two_proportions(p1, p2, n, alpha) - power,
                       2.0, 1e7))


def mcnemar_p(device: np.ndarray, traditional: np.ndarray) -> float:
    """Exact McNemar p-value of paired successes (one attempt pair per cadaver-provider)."""
    a = np.asarray(device, bool)
    b = np.asarray(traditional, bool)
    table = [[np.sum(a & b), np.sum(a & ~b)], [np.sum(~a & b), np.sum(~a & ~b)]]
    return float(mcnemar(table, exact=True).pvalue)


def logistic_odds_ratios(frame, outcome: str, predictors: list[str], alpha: float = 0.05,
                         ridge: float = 0.1) -> dict:
    """Odds ratios (with intervals) of ``outcome`` on 0/1 or numeric ``predictors``.

    A maximum-likelihood logit (statsmodels); when the outcomes separate (or
    nearly so) the fit falls back to a ridge-penalized binomial GLM, whose
    odds ratios carry no intervals. Returns {predictor: (OR, low, high)} and
    ``method``.
    """
    import statsmodels.api as sm

    y = np.asarray(frame[outcome], float)
    X = sm.add_constant(np.column_stack([np.asarray(frame[p], float) for p in predictors]),
                        has_constant="add")
    if y.min() == y.max():
        return {"method": "constant outcome"} | {p: (np.nan, np.nan, np.nan) for p in predictors}
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        try:
            fit = sm.Logit(y, X).fit(disp=0, maxiter=200)
            conf = np.asarray(fit.conf_int(alpha))
            bse = np.asarray(fit.bse)
            if np.all(np.isfinite(bse)) and bse.max() < 20:
                params = np.asarray(fit.params)
                out = {p: (float(np.exp(params[i + 1])), float(np.exp(conf[i + 1, 0])),
                           float(np.exp(conf[i + 1, 1]))) for i, p in enumerate(predictors)}
                return {"method": "logit"} | out
        except Exception:  # separation, singular Hessian, or a convergence warning
            pass
    glm = sm.GLM(y, X, family=sm.families.Binomial())
    params = np.asarray(glm.fit_regularized(alpha=ridge, L1_wt=0.0).params)
    return {"method": f"ridge-penalized GLM (alpha {ridge:g})"} | {
        p: (float(np.exp(params[i + 1])), np.nan, np.nan) for i, p in enumerate(predictors)}


def binomial_test_p(successes: int, n: int, p0: float) -> float:
    """Two-sided exact binomial test of a rate against ``p0``."""
    _check_counts(successes, n)
    return float(sps.binomtest(int(successes), int(n), p0).pvalue)
