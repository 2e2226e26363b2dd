"""The ``airway-attempt`` report's "where we differ" prose, chosen by the metrics it describes."""

import math

from studies.airway_attempt.params import Params

# Printed in the dissertation (Sec. 5.2.3-5.2.4, Table 5.2).
PAPER_WINDOW_HALF_CM = 1.5
PAPER_CADAVER_DESIGN1 = (4, 6)
PAPER_CADAVER_DESIGN2 = (27, 31)
PAPER_FASTEST_S = 6.0
PAPER_DEPLOYMENT_S = 30.0

_CHAIN = ("- **Chain hand-over.** The Drake body grows in 1 cm segments; each full segment idles "
          "a step before the next moves, so growth on the pump runs below Q / A and the "
          "pressure above the closed form Y + C / A + v / phi.")


def _value(values: dict, key: str) -> float:
    """The metric's value as a float; NaN when it is missing or None."""
    value = values.get(key)
    return float("nan") if value is None else float(value)


def _compare(ours: float, paper: float, tolerance: float) -> str:
    """"below", "about" or "above": ``ours`` against ``paper``, within ``tolerance``."""
    if math.isnan(ours):
        return "none"
    if abs(ours - paper) <= tolerance:
        return "about"
    return "below" if ours < paper else "above"


def _window(values: dict, params: Params) -> str:
    half = _value(values, "branch_window_half_cm")
    text = (f"- **Depth window.** Our design 1 intubates trucorp_normal within +/-{half:.2f} cm "
            f"of its size's ITG; the dissertation found +/-{PAPER_WINDOW_HALF_CM:g} cm on "
            "average over its mannequins. Our window is set by the proxy's inlet: the branch "
            "must leave below the epiglottis hinge and cross the hypopharynx above the "
            "arytenoid step, about one inlet length less the branch's width. ")
    if math.isnan(half) or half == 0:
        return text + ("No offset of the sweep intubated, so the sizes' windows of "
                       f"+/-{params.window_half_cm:g} cm are not backed by the model here.")
    if half < params.window_half_cm:
        return text + (f"The sizes are built on +/-{params.window_half_cm:g} cm, so the "
                       "narrower measured window costs first-pass success wherever a subject "
                       "falls between sizes.")
    return text + (f"That is at least the +/-{params.window_half_cm:g} cm the sizes are built "
                   "on, so a subject within a size's window is within the device's reach.")


def _mannequins(values: dict) -> str:
    mean = _value(values, "mannequin_fps_mean")
    half = _value(values, "branch_window_half_cm")
    text = ("- **Mannequin rates** come from placement scatter (providers.yaml), the "
            "lubricant's friction rising between renewals and each mannequin's geometry against "
            "the size picked for it; the dissertation's 20/19/18/18/19 are single samples of 20 "
            "(chi-square across mannequins p = 0.65: no evidence that they differ). The "
            "mannequin geometry is ours (the device was designed for these mannequins), and "
            "nothing else can go wrong in the model (no user error, no device defects). ")
    if math.isnan(mean):
        text += "This run has no mannequin rate."
    elif mean >= 0.95:
        text += (f"So an expert's placement scatter inside the measured +/-{half:.2f} cm window "
                 f"gives near-perfect rates (mean {mean:.2f} against the paper's 0.94).")
    elif mean >= 0.85:
        text += (f"Our mean rate {mean:.2f} is close to the paper's 0.94: the scatter reaches "
                 f"past the measured +/-{half:.2f} cm window in a few attempts.")
    else:
        text += (f"Our mean rate {mean:.2f} is well below the paper's 0.94: the expert's "
                 f"scatter often leaves the measured +/-{half:.2f} cm window, which is "
                 "narrower than the one the mannequins were designed for.")
    return text + (" With the 3.8 cm epiglottis we first gave trucorp_difficult2, the flap "
                   "reached the oral axis and design 1 landed in front of it every time; its "
                   "file now uses 3.3 cm.")


def _cadavers_design1(values: dict) -> str:
    rate = _value(values, "cadaver_fps_design1")
    k, n = PAPER_CADAVER_DESIGN1
    text = ("- **Cadavers, design 1.** The dissertation reports only an early "
            f"{k}/{n} for the mannequin design in cadavers and says the design did not carry "
            "over. Our cadaver proxy (collapsed pharynx, floppy epiglottis, rigor) resists the "
            "primary body at the oropharyngeal turn and can fold the epiglottis over the inlet "
            f"(the failure modes are counted in the table above); our rate is {rate:.2f}, ")
    verdict = {"below": f"worse than {k}/{n}",
               "about": f"about the paper's {k}/{n}",
               "above": f"better than {k}/{n}",
               "none": "not measured in this run"}[_compare(rate, k / n, 0.1)]
    return text + (verdict + ". The numbers behind it (tongue preload and stiffness, "
                   "epiglottis modulus and tilt, the locked-neck turn) are chosen, not measured "
                   "(cadaver.yaml).")


def _cadavers_design2(values: dict) -> str:
    rate = _value(values, "cadaver_fps_design2")
    k, n = PAPER_CADAVER_DESIGN2
    verdict = {"below": "below", "about": "close to", "above": "above",
               "none": "not measured against"}[_compare(rate, k / n, 0.05)]
    return ("- **Cadavers, design 2.** Table 5.2 prints 16/18 full bodies but its dated rows "
            f"sum to 20/22, and only 20/22 gives the {k}/{n} total; we use 22 full bodies. Its "
            "'success' is broadened (small modifications allowed); ours is a strict first "
            f"pass, and our {rate:.2f} is {verdict} its {k / n:.2f}.")


def _pressure(values: dict) -> str:
    count = _value(values, "successes_over_35kpa")
    text = ("- **Pressure.** The pump cannot exceed 35 kPa here, so 'successes over 35 kPa' "
            "counts successes that needed the whole pump; the paper had no gauge. ")
    if math.isnan(count):
        return text + "This run had no mannequin success to count."
    if count == 0:
        return text + "None of our mannequin successes needed it."
    return text + f"{count:.0f} of our mannequin successes needed it."


def _time(values: dict) -> str:
    fastest = _value(values, "fastest_time_s_mannequin")
    deploy = _value(values, "median_time_s_design2")
    words = {"below": "faster than", "about": "about", "above": "slower than",
             "none": "not measured against"}
    return ("- **Time** is handling (chosen in providers.yaml) plus simulated eversion on a "
            "hand pump of 40 cm3/s; the paper tracked only the fastest mannequin success "
            f"({PAPER_FASTEST_S:g} s) and a < {PAPER_DEPLOYMENT_S:g} s average deployment for "
            f"design 2. Our fastest mannequin success ({fastest:.1f} s) is "
            f"{words[_compare(fastest, PAPER_FASTEST_S, 0.5)]} the paper's; "
            + (f"our median design-2 cadaver success ({deploy:.1f} s) is "
               + ("within" if deploy < PAPER_DEPLOYMENT_S else "longer than")
               + " its deployment time." if not math.isnan(deploy)
               else "design 2 had no cadaver success to time."))


def _surrogate(values: dict) -> str:
    agree = _value(values, "fast_vs_drake_agreement")
    text = ("- **Surrogate.** Its branch window, corner shortening and re-entrant-corner rule "
            "are read off the Drake model (airway/params/fast.yaml), not the dissertation. "
            "Eq. 2.6 alone lets design 1 past the turn of a locked neck, where the Drake chain "
            "buckles at its proximal joints against a wall that leans into it; the rule (turn "
            "above 92 deg with the tongue collapsed) stands in for that. ")
    if agree == 1:
        return text + "In this run the two agree on the outcome of every attempt."
    return text + (f"They agree on {agree:.0%} of this run's attempts; the rest are in the "
                   "confusion matrix above (the ones we traced were locked-neck cadavers in "
                   "which the Drake body does pass the turn and then folds the epiglottis).")


def differences(values: dict, params: Params) -> str:
    """Markdown bullets of how an airway-attempt run (``values``: metric key -> value; ``params``
    after ``--quick``) differs from the dissertation, each comparison chosen by its numbers."""
    return "\n".join([
        _window(values, params),
        _mannequins(values),
        _cadavers_design1(values),
        _cadavers_design2(values),
        _pressure(values),
        _time(values),
        _surrogate(values),
        _CHAIN,
    ])
