"""The ``airway-sweep`` report's "where we differ" prose, chosen by the metrics it describes."""

import math

from studies.airway_sweep.params import Params

FACTORS = ("male", "tall", "high_bmi", "old", "soiled")
NEAR_ONE = (0.8, 1.25)  # odds ratios read as "no effect" in the prose


def _value(values: dict, key: str) -> float:
    """The metric's value as a float; NaN when it is missing or None."""
    value = values.get(key)
    return float("nan") if value is None else float(value)


def _surrogate() -> str:
    return ("- The maps use the closed-form surrogate (airway/fast.py), whose thresholds come "
            "from the Drake model; its agreement with the Drake attempt on the outcome is "
            "measured in study airway-attempt (fast_vs_drake_agreement).")


def _settings(values: dict, params: Params) -> str:
    ours = _value(values, "device_weighted_fps")
    target = _value(values, "weighted_average_fps_target")
    stands = "; ".join(f"{name}: {who}, {where}" for name, (who, where)
                       in params.settings.items())
    text = ("- Settings are stood for by a provider and an airway condition (" + stands + "); "
            "the dissertation gives the shares and the target rates of eq. 5.1 but no device "
            "rate by setting. ")
    if math.isnan(ours) or math.isnan(target):
        return text + "This run has no weighted rate to set against the target."
    if ours >= target:
        return text + (f"Weighted by those shares, design 2's {ours:.3f} meets the target "
                       f"{target:.3f}.")
    return text + (f"Weighted by those shares, design 2's {ours:.3f} falls short of the target "
                   f"{target:.3f} by {100 * (target - ours):.1f} points.")


def _soiling(values: dict) -> str:
    clean = _value(values, "fps_design2_clean")
    soiled = _value(values, "fps_design2_soiled")
    text = (f"- Soiling (the condition's friction and neck factors) takes design 2's map rate "
            f"from {clean:.3f} clean to {soiled:.3f} soiled: ")
    if soiled < clean:
        return text + "the device loses first passes in a soiled airway, as eq. 5.1's rates do."
    return text + ("no loss at this sample size, where eq. 5.1's rates assume one (0.95 in "
                   "the operating room against 0.85 in hospital).")


def _odds(values: dict) -> str:
    ratios = {f: _value(values, f"odds_ratio_{f}") for f in FACTORS}
    lo, hi = NEAR_ONE
    near = [f for f, r in ratios.items() if lo <= r <= hi]
    away = [f"{f} ({r:.2f})" for f, r in ratios.items() if not math.isnan(r)
            and not lo <= r <= hi]
    text = ("- The anatomy odds ratios come from the model's mechanics only; the data-driven "
            "risks of traditional intubation (male, age, BMI) are not built in. ")
    if near:
        text += (f"Near 1 ({lo:g}-{hi:g}) here: {', '.join(near)}, factors the surrogate "
                 "barely meets for design 2 (within the assembly's throw). ")
    if away:
        text += f"Away from 1: {', '.join(away)}; their 95 % intervals are in the table above."
    return text.rstrip()


def _speedup(values: dict) -> str:
    speedup = _value(values, "dask_speedup_2_workers")
    text = "- The speed-up from 1 to 2 workers includes the cluster's start-up and is bounded "
    if math.isnan(speedup):
        return text + "by the machine's cores; it was not measured in this run."
    if speedup < 1:
        return text + (f"by the machine's cores: here 2 workers were slower ({speedup:.2f}x), "
                       "the start-up outweighing what the second worker saved.")
    return text + f"by the machine's cores: here {speedup:.2f}x of at most 2."


def differences(values: dict, params: Params) -> str:
    """Markdown bullets of how an airway-sweep run (``values``: metric key -> value; ``params``
    after ``--quick``) differs from the dissertation, each comparison chosen by its numbers."""
    return "\n".join([_surrogate(), _settings(values, params), _soiling(values), _odds(values),
                      _speedup(values)])
