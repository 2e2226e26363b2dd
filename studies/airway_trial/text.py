"""The ``airway-trial`` report's "where we differ" prose, chosen by the metrics it describes."""

import math

from studies.airway_trial.params import Params

# Sci Transl Med 2025, prehospital providers in cadavers: first pass, device vs video
# laryngoscopy.
FOLLOW_UP = (0.87, 0.63)
POWER_GOAL = 0.8
_ARMS = ("- The traditional arm is a statistical model from literature anchors, not a "
         "simulation; its rates by provider and airway are chosen in anchors.yaml.\n"
         "- The device arm uses the closed-form surrogate of the Drake attempt so that "
         "hundreds of trials can be replicated.")


def _value(values: dict, key: str) -> float:
    """The metric's value as a float; NaN when it is missing or None."""
    value = values.get(key)
    return float("nan") if value is None else float(value)


def _headline(values: dict) -> str:
    device = _value(values, "trial_device_fps")
    trad = _value(values, "trial_traditional_fps")
    paper_device, paper_trad = FOLLOW_UP
    text = ("- The trial has not been run in the dissertation (Sec. 5.2.6 is a protocol); every "
            "number here is an emulation. The follow-up paper (Sci Transl Med 2025) reports, "
            f"for prehospital providers in cadavers, {paper_device:.0%} first pass with the "
            f"device against {paper_trad:.0%} with video laryngoscopy. Our one emulated trial "
            f"gives {device:.0%} against {trad:.0%}: ")
    if device > trad:
        return text + "the device ahead, as there."
    if device == trad:
        return text + "a tie, where the follow-up found the device ahead."
    return text + "traditional tools ahead, unlike the follow-up."


def _power(values: dict, params: Params) -> str:
    power = _value(values, "trial_power_32v32")
    needed = _value(values, "trial_attempts_for_80pct_power")
    text = (f"- Over the replicated trials the 32 + 32 design shows the device better "
            f"(McNemar, alpha {params.alpha:g}) with power {power:.2f}, ")
    text += ("enough for the protocol's purpose. " if power >= POWER_GOAL else
             f"short of {POWER_GOAL:.0%}. ")
    largest = 32 * max(params.scale_factors)
    if math.isnan(needed):
        return text + (f"None of the sizes tried (up to {largest} attempts per arm) reaches "
                       f"{POWER_GOAL:.0%}.")
    return text + f"{needed:.0f} attempts per arm reach {POWER_GOAL:.0%}."


def _gap(values: dict) -> str:
    trad = _value(values, "provider_gap_traditional_pp")
    device = _value(values, "provider_gap_device_pp")
    text = (f"- Anesthesiologists lead paramedics by {trad:.1f} points with traditional tools "
            f"and by {device:.1f} with the device: ")
    if abs(device) < abs(trad):
        return text + "the gap narrows, the device's expected value proposition."
    return text + "the gap does not narrow in this emulation."


def differences(values: dict, params: Params) -> str:
    """Markdown bullets of how an airway-trial run (``values``: metric key -> value; ``params``
    after ``--quick``) differs from the dissertation, each comparison chosen by its numbers."""
    return "\n".join([
        _headline(values),
        _power(values, params),
        _gap(values),
        _ARMS,
    ])
