"""The ``arm-koopman`` report's "where we differ" prose, generated from the metric values.

Each claim is chosen by a condition on the numbers it sits next to, so the
text cannot contradict them.
"""

import math

from plants.arm.params import default_markers, display_name, load_arms, short_name
from plants.arm.plant import first_mode

# Two errors closer than this share count as the same level (the one-step floor).
SAME_LEVEL = 0.05
# Above this condition number the mode matrix V is called ill-conditioned.
ILL_CONDITIONED = 1e3
# The dissertation's timing (abstract of Sec. 4.3, Movie S4).
TEXT_FIT_S, TEXT_PIPELINE_S = 1.0, 3.0
# The study fits and times its pipeline on at most this many samples.
TIMED_SAMPLES = 18000
# A steady tip height error (cm) above this shows the even height the linear model misses.
HEIGHT_MISS_CM = 1.0


def _pct(x: float) -> str:
    return f"{x:.3g} %"


def _delays_robot2(values, params) -> str:
    """Sec. 4.2.6 sweep on the arm in Robot 2's part."""
    name = params.arms[-1]
    key, who = short_name(name), display_name(name)
    most = max(params.delays)
    state = values.get(f"{key}_erms_state_only")
    delayed = values.get(f"{key}_erms_delay{most}")
    mono = values.get(f"{key}_erms_best_monomial")
    if state is None or delayed is None or mono is None:
        return ""
    delays_help, mono_help = delayed < state, mono < state
    text = (f"- **Observables ({who}, Figs. 4.4-4.5).** On the Gaussian-sum validation run, "
            f"{most} delays {'lower' if delays_help else 'raise'} e_RMS from {state:.3g} to "
            f"{delayed:.3g} and the best monomial order {'lowers' if mono_help else 'raises'} it "
            f"to {mono:.3g}")
    if delays_help and not mono_help:
        return text + ": delays help and monomials do not, as in the dissertation."
    return text + ("; the dissertation found that delays help" if not delays_help else
                   "; the dissertation found no gain from monomials") + "."


def _delays_robot1(values, params, arm) -> str:
    """Fig. 4.13A on the arm in Robot 1's part: one-step error on the circles."""
    who = display_name(params.arms[0])
    errors = {d: values.get(key) for d, key in ((0, "erms_state_only_pct"),
                                                (2, "erms_delay2_pct"), (5, "erms_delay5_pct"),
                                                (10, "erms_delay10_pct"))}
    if any(v is None for v in errors.values()):
        return ""
    best = min(errors, key=errors.get)
    text = (f"- **Delays vs monomials ({who}, Fig. 4.13A).** The one-step error on the circles "
            f"is {_pct(errors[0])} of the arm length with the state only, {_pct(errors[2])} with "
            f"2 delays, {_pct(errors[5])} with 5 and {_pct(errors[10])} with 10. ")
    if best == 0:
        text += ("Here delays do not help at all: the state only is best, unlike the "
                 "dissertation, which found the error falling with every delay up to 5. ")
    elif values.get("delay_error_monotone_to_5"):
        text += "It falls with every delay up to 5, as in the dissertation. "
    elif errors[2] < errors[0] and errors[2] <= (1 + SAME_LEVEL) * min(errors[5], errors[10]):
        text += ("Here 2 delays already reach the floor, which the one-step noise sets; the "
                 "dissertation found improvement up to 5. ")
        mode_hz = first_mode(arm)[0] / (2 * math.pi)
        nyquist = params.rate_hz / 2
        if mode_hz < nyquist / 2:
            text += (f"The plant's first bending mode ({mode_hz:.1f} Hz) is well inside the "
                     f"{nyquist:g} Hz that {params.rate_hz:g} Hz sampling resolves, so a short "
                     "history already carries the momentum. ")
    else:
        text += (f"The error is lowest with {best} delays but does not fall with every delay "
                 "up to 5, as the dissertation found. ")
    gain = values.get("monomial_best_gain_pct")
    if gain is not None:
        text += ("The best monomial order (2-4) " + (f"raises it by {-gain:.1f} %" if gain <= 0
                                                      else f"lowers it by {gain:.1f} %")
                 + "; the dissertation found no gain" + (", as here." if gain <= 0 else "."))
    return text


def _minutes(values, params) -> str:
    minutes = values.get("minutes_to_converge")
    if minutes is None:
        return ""
    d = max(d for d in params.sweep_delays if d <= 5)
    text = (f"- **Training minutes.** The {d}-delay error settles within "
            f"{100 * params.converged_within:g} % of its best after {minutes:g} minutes")
    if minutes >= max(params.minutes):
        text += (" (the longest run tried, so it may still be falling; the dissertation: "
                 "about 1).")
    else:
        text += " (the dissertation: about 1)."
    return text


def _reduced(values, params) -> str:
    ratio = values.get("rom35_error_ratio")
    lsq = values.get("rom35_lsq_error_ratio")
    recon = values.get("rom35_state_reconstruction_pct")
    condition = values.get("rom35_mode_matrix_condition")
    if ratio is None:
        return ""
    text = (f"- **Reduced model.** With the dissertation's modal coordinates (V^-1 z), the "
            f"{params.reduced_modes}-mode model's one-step error is {ratio:.3g} times the full "
            "model's. ")
    if ratio > 1 and condition is not None and condition > ILL_CONDITIONED:
        text += (f"The reason is the mode matrix: its condition number is {condition:.2g}, so "
                 "the dropped low-power modes still cancel to a large part of z")
        text += (f", and x rebuilt from the kept modes misses by {recon:.3g} % of the arm "
                 "length. " if recon is not None else ". ")
    elif condition is not None:
        text += f"The mode matrix's condition number is only {condition:.2g}. "
    if lsq is not None:
        text += ("Lifting by least squares onto the same modes "
                 + (f"cuts the ratio to {lsq:.3g}. " if lsq < ratio else
                    f"does not help ({lsq:.3g}). "))
    return text + ("The dissertation reports no error for its reduced model, only that it held "
                   "a static pose.")


def _reconstruction(values, params, arm) -> str:
    swing = values.get("reconstruction_amplitude_ratio_fastest")
    height = values.get("model_straight_tip_height_error_cm")
    if swing is None or height is None:
        return ""
    fastest = params.circle_frequencies_hz[-1]
    if abs(swing - 1) <= SAME_LEVEL:
        text = (f"- **Reconstruction (Fig. A.2).** The multi-step rollouts follow the tip's "
                f"swing (predicted over measured {swing:.2f} at {fastest:g} Hz)")
    else:
        text = ("- **Reconstruction (Fig. A.2).** The multi-step rollouts "
                + ("miss part of" if swing < 1 else "overshoot")
                + f" the swing of the tip (predicted over measured swing {swing:.2f} at "
                f"{fastest:g} Hz)")
    text += " and drift. "
    causes = []
    if arm.valve == "flow_pair":
        causes.append("The valves' sigmoid (see `arm-plant`) is steepest near the middle of the "
                      "duty range, where the circles run, while one global linear B averages "
                      "its slope over the whole training range.")
    if abs(height) > HEIGHT_MISS_CM:
        causes.append("The tip rises as the arm bends either way, so its height is an even "
                      "function of the inputs, which no linear model follows: the model's "
                      "steady state for the input that holds the arm straight puts the tip "
                      f"{abs(height):.1f} cm too {'high' if height > 0 else 'low'}.")
    if len(causes) == 2:
        text += "Two causes, both in the plant's physics. "
    text += " ".join(causes)
    return text + (" The dissertation's figure shows a closer reconstruction; it gives no "
                   "number.")


def _timing(values, params, arm) -> str:
    fit, pipe = values.get("fit_time_s"), values.get("pipeline_time_s")
    if fit is None or pipe is None:
        return ""
    t = params.training
    samples = min(TIMED_SAMPLES, params.robot1_training_episodes * t.steps
                  * round(t.hold_s * params.rate_hz))
    markers = params.markers.get(params.arms[0]) or default_markers(arm, params.rate_hz)
    coords = 3 * markers.count * (len(arm.muscles) if markers.layout == "muscles" else 1)
    faster = fit < TEXT_FIT_S and pipe < TEXT_PIPELINE_S
    return (f"- **Timing.** The fit takes {fit:.3f} s and the whole pipeline {pipe:.3f} s here "
            f"for {samples:,} samples of {coords} marker coordinates (the dissertation: under "
            f"{TEXT_FIT_S:g} s and about {TEXT_PIPELINE_S:g} s)"
            + ("; both are faster here." if faster else "."))


def differences(values: dict, params) -> str:
    """Markdown bullets: where the Koopman models differ from the dissertation, and why.

    Args:
        values: {metric key: value} of an ``arm-koopman`` run.
        params: the parameters the run used (after ``--quick`` shrinking).
    """
    arms = load_arms(params.arms, params.arms_file)
    first = params.arms[0]
    noise = (params.markers.get(first) or default_markers(arms[first], params.rate_hz)).noise_mm
    parts = [
        ("- **Data.** Every sample comes from the Drake arm plants with "
         f"{noise:g} mm marker noise, not from motion capture. "
         f"{display_name(params.arms[-1])}'s validation run is the smooth Gaussian-sum regime of "
         f"Sec. 4.2.5. {display_name(first)}'s error is measured on open-loop circle runs; "
         "Fig. 4.13A measured it on closed-loop circles, which need the controller of the next "
         "study."),
        ("- **Sec. 4.2.6 error.** It divides by the step the arm took. Where the arm barely "
         f"moves, that step is noise, so samples that moved less than {params.step_floor_mm:g} "
         "mm are left out (the text does not say how it handled them)."),
        _delays_robot2(values, params),
        _delays_robot1(values, params, arms[first]),
        _minutes(values, params),
        _reduced(values, params),
        _reconstruction(values, params, arms[first]),
        _timing(values, params, arms[first]),
    ]
    return "\n".join(p for p in parts if p)
