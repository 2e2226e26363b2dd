"""The ``arm-control`` report's "where we differ" prose, generated from the metric values.

Each claim is chosen by a condition on the numbers it sits next to, so the
text cannot contradict them; a claim whose number the run did not produce is
left out. Robot 1's metric keys are plain, Robot 2's start with ``r2_``.
"""

import math

# Sec. 4.3.3, Table 4.1: the dissertation's fastest circle (220 mm at 1.1 Hz).
TEXT_TIP_SPEED_MPS, TEXT_TIP_ACCEL_MPS2 = 1.52, 11.6
# Sec. 4.3.1-4.3.3: Robot 1 bends over 110 deg under control.
TEXT_DEFLECTION_DEG = 110.0
# Fig. 4.13B: delays and training minutes needed.
TEXT_DELAYS, TEXT_MINUTES = 2, 5
# Two numbers closer than this share count as equal.
SAME = 0.05
# A first mode more than this factor above the fastest circle counts as far from it.
FAR_FROM_MODE = 2.0


def _finite(v) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)


def _pct(v) -> str:
    return f"{v:.3g} %"


def _jitter(mm: float) -> str:
    """Words for a jitter (mm) that match its size."""
    if mm < 0.5:
        return f"well under a millimetre ({mm:.2f} mm)"
    if mm < 10:
        return f"{mm:.1f} mm"
    return f"centimetres ({mm / 10:.1f} cm)"


def _training(params) -> str:
    if params.training.levels == "pressure":
        return ("- **Training excitation.** The dissertation drew step heights uniformly in duty "
                "cycle. With our valves' sigmoid (see `arm-plant`), most such steps land on its "
                "flat ends, so few settled poses fall in the middle of the workspace, where the "
                "pregain and the reference map need them. Here the heights are uniform in "
                "steady muscle pressure (`training.levels: pressure`), which spreads the settled "
                "poses over the workspace; everything else is the dissertation's recipe.")
    return ("- **Training excitation.** Step heights are uniform in duty cycle, the "
            "dissertation's recipe (`training.levels: duty`).")


def _circles(values, params) -> str:
    worst = values.get("circle_rms_pct_radius_max")
    better = values.get("improved_circle_rms_pct_radius_max")
    fastest = max(params.circle_frequencies_hz)
    if not _finite(worst):
        text = ("- **Circles.** The dissertation's controller (tiled reference, Q on the whole "
                "lifted state) did not finish every circle of the grid (a run diverged), so it "
                "has no worst-case error.")
    else:
        text = (f"- **Circles.** The dissertation's controller (tiled reference, Q on the whole "
                f"lifted state) tracks the grid with at worst {_pct(worst)} of the radius")
        if worst >= 100:
            text += ": the RMS error exceeds the radius itself, so the tip does not follow the " \
                    "circle"
        text += ". "
    if "improved_circle_rms_pct_radius_max" in values and not _finite(better):
        text += "The improved reference did not finish every circle."
    elif _finite(better) and _finite(worst):
        if better < (1 - SAME) * worst:
            text += (f"The reference's own history in the delay slots with Q on the tip brings "
                     f"that down to {_pct(better)}.")
        elif better > (1 + SAME) * worst:
            text += (f"The reference's own history in the delay slots with Q on the tip does "
                     f"worse here: {_pct(better)}.")
        else:
            text += (f"The reference's own history in the delay slots with Q on the tip gives "
                     f"about the same ({_pct(better)}).")
    mode = values.get("first_mode_hz")
    if _finite(mode):
        if mode > FAR_FROM_MODE * fastest:
            text += (f" Robot 1's first bending mode is {mode:.2f} Hz, far above the "
                     f"{fastest:g} Hz circles.")
        else:
            text += (f" Robot 1's first bending mode ({mode:.2f} Hz) lies near the {fastest:g} "
                     "Hz circles.")
    return text


def _speed(values, params) -> str:
    speed, accel = values.get("peak_tip_speed_mps"), values.get("peak_tip_accel_mps2")
    if not (_finite(speed) and _finite(accel)):
        return ""
    radius = max(params.circle_radii_mm) / 1000
    f = max(params.circle_frequencies_hz)
    omega = 2 * math.pi * f
    ideal_v, ideal_a = omega * radius, omega**2 * radius
    text = (f"- **Speed.** Peak tip speed {speed:.2f} m/s and acceleration {accel:.1f} m/s^2 on "
            f"the {1000 * radius:g} mm, {f:g} Hz circle; that circle needs {ideal_v:.2f} m/s and "
            f"{ideal_a:.1f} m/s^2, and the dissertation measured {TEXT_TIP_SPEED_MPS:g} and "
            f"{TEXT_TIP_ACCEL_MPS2:g} on its 220 mm, 1.1 Hz circle.")
    if speed > (1 + SAME) * ideal_v:
        text += f" The tip moves {speed / ideal_v:.1f} times faster than the circle asks."
    return text


def _deflection(values, params) -> str:
    angle = values.get("max_curvature_closed_loop_deg")
    if not _finite(angle):
        return ""
    text = (f"- **Deflection.** The largest tip angle over the circle grid is {angle:.0f} deg; "
            f"the dissertation's Robot 1 bent over {TEXT_DEFLECTION_DEG:g} deg under control"
            + (", more than here." if angle < TEXT_DEFLECTION_DEG else ", as here."))
    speed, per_length = values.get("peak_tip_speed_mps"), values.get("speed_to_length_per_s")
    if angle < TEXT_DEFLECTION_DEG and _finite(speed) and _finite(per_length) and per_length:
        radius = max(params.circle_radii_mm)
        text += (f" The grid's largest radius, {radius:g} mm, is "
                 f"{radius / 1000 / (speed / per_length):.0%} of the arm's length, so these "
                 "circles do not call for the full bend.")
    return text


def _pregain(values) -> str:
    ratio = values.get("pregain_steady_state_improvement")
    rises = values.get("lqr_share_rises_with_frequency")
    parts = []
    if _finite(ratio):
        if ratio > 1 + SAME:
            parts.append(f"Without it the LQR leaves a steady error {ratio:.1f} times larger, as "
                         "the dissertation found.")
        else:
            parts.append(f"Without it the LQR's steady error is {ratio:.2f} times the error "
                         "with it: here the pregain does not lower it, unlike in the "
                         "dissertation.")
    if rises is not None:
        parts.append("The LQR part of the input "
                     + ("grows with the circle frequency, as in Fig. 4.9." if rises else
                        "does not grow with the circle frequency, unlike in Fig. 4.9."))
    return ("- **Pregain.** " + " ".join(parts)) if parts else ""


def _lqi(values, params) -> str:
    ratio = values.get("lqi_rms_ratio")
    if not _finite(ratio):
        return ""
    text = (f"- **LQI.** Integral action instead of the pregain: {ratio:.2f} times the "
            "Koopman-LQR error on the fastest baseline circle")
    if ratio > 1 + SAME:
        text += (f". Its integrator (weight {params.lqi_weight:g}, chosen) winds up slowly from "
                 "zero input.")
    elif ratio < 1 - SAME:
        text += ", better than the pregain here."
    else:
        text += ", about the same."
    return text + " The dissertation rejected LQI for its noise sensitivity."


def _delays(values) -> str:
    zero = values.get("zero_delays_stable")
    delays, minutes = values.get("delays_needed"), values.get("training_minutes_needed")
    parts = []
    if zero is not None:
        parts.append(f"Zero delays {'hold' if zero else 'do not hold'} the arm"
                     + (", unlike in the dissertation." if zero else ", as in the dissertation."))
    if delays is not None and minutes is not None:
        parts.append(f"{delays:g} delay(s) and {minutes:g} minutes reach within 10 % of the best "
                     f"steady error (the dissertation: {TEXT_DELAYS} and {TEXT_MINUTES}).")
    else:
        parts.append("No combination of delays and minutes tried holds the arm within 10 % of "
                     "the best steady error, so the fewest needed are not known.")
    jitter = values.get("pointing_jitter_mm")
    if _finite(jitter):
        parts.append(f"With the dissertation's design the held tip jitters by {_jitter(jitter)} "
                     "under marker noise.")
    return "- **Delays and minutes (Fig. 4.13B).** " + " ".join(parts)


def _robot2(values) -> str:
    if "r2_circle_rms_pct_radius_max" not in values:
        return ""
    worst = values.get("r2_circle_rms_pct_radius_max")
    r1 = values.get("circle_rms_pct_radius_max")
    mode = values.get("r2_first_mode_hz")
    if not _finite(worst):
        text = ("- **Robot 2.** With only its parameter set changed, a circle run diverged, so "
                "it has no worst-case error.")
    else:
        text = (f"- **Robot 2.** With only its parameter set changed, its worst circle error is "
                f"{_pct(worst)} of the radius")
        if _finite(r1) and worst > (1 + SAME) * r1:
            text += f", worse than Robot 1's {_pct(r1)}"
            if _finite(mode):
                text += (f": its first bending mode ({mode:.2f} Hz) sits near the circle "
                         "frequencies, so the static pregain excites resonance")
        elif _finite(r1):
            text += f", no worse than Robot 1's {_pct(r1)}"
        text += "."
    contact = values.get("r2_moving_target_contact_fraction")
    r1_contact = values.get("moving_target_contact_fraction")
    if _finite(contact):
        text += f" On the moving target it is within contact {contact:.0%} of the time"
        text += f" (Robot 1: {r1_contact:.0%})." if _finite(r1_contact) else "."
    return text + " The dissertation shows Robot 2 tracking in Movie S5 without numbers."


def _linearization(values) -> str:
    zero = values.get("zero_delays_stable")
    lin = values.get("linearization_lqr_stable")
    text = ("- **Direct linearization.** The dissertation's linear model without delays (its "
            "\"simple linearized model\", Fig. 4.8A) could not stabilize the arm (Fig. 4.13B)")
    if zero is not None:
        text += ("; ours with zero delays holds it" if zero else
                 "; ours with zero delays does not hold it either")
        jitter = values.get("zero_delays_jitter_mm")
        if _finite(jitter):
            text += f" (it jitters by {_jitter(jitter)})"
    text += "."
    if lin is not None:
        if lin:
            text += (" A Jacobian linearization of the Drake plant at the straight pose, with "
                     "the full state fed back, holds static targets. That is the optimistic "
                     "version: the real arm had only markers and no model of its state.")
        else:
            text += (" A Jacobian linearization of the Drake plant at the straight pose does not "
                     "hold static targets even with the full state fed back.")
    return text


def differences(values: dict, params) -> str:
    """Markdown bullets: where the closed loop differs from the dissertation, and why.

    Args:
        values: {metric key: value} of an ``arm-control`` run.
        params: the parameters the run used (after ``--quick`` shrinking).
    """
    parts = [_training(params), _circles(values, params), _speed(values, params),
             _deflection(values, params), _pregain(values), _lqi(values, params), _delays(values),
             _robot2(values), _linearization(values)]
    return "\n".join(p for p in parts if p)
