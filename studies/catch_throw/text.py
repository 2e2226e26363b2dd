"""The ``catch-throw`` report's "where we differ" prose, generated from the metric values.

Each claim is chosen by a condition on the numbers it sits next to, so the
text cannot contradict them; a claim whose number the run did not produce is
left out.
"""

import math

# Below this tip speed (m/s) at capture the arm is waiting at the intercept.
WAITING_MPS = 0.2


def _finite(v) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)


def _share(v) -> str:
    return f"{v:.0%}"


def _ball(params) -> str:
    b = params.ball
    return (f"- **Ball and magnet.** A {b.mass_g:g} g, {b.diameter_cm:g} cm ball (ping pong "
            "ball and a chosen magnet) is a free body in the arm's plant. The magnet captures "
            f"it within {b.capture_radius_cm:g} cm of the tip and holds it on a spring-damper; "
            "nothing else touches: the ball passes through the arm's body, which the real ball "
            "could not.")


def _catch(values, params) -> str:
    rates = [values.get(f"catch_success_rate_dir{d}") for d in (1, 2)]
    if not all(_finite(r) for r in rates):
        return ""
    method = ("The arm holds the neutral pose until it sees the ball, predicts the pendulum "
              "from one tracked ball state and goes to the first point of the swing it can "
              "reach with the lead time.")
    if max(rates) == 0:
        outcome = (f"None of the {params.catch_trials} swings per direction is caught. ")
    else:
        outcome = (f"{_share(rates[0])} and {_share(rates[1])} of the {params.catch_trials} "
                   "swings per direction are caught. ")
    return (f"- **Catch.** {outcome}{method} The dissertation shows catches (Fig. 4.11, "
            "Movie S3) without a success rate.")


def _throw(values) -> str:
    rates = [values.get(f"throw_success_rate_bin{b}") for b in (1, 2)]
    if not all(_finite(r) for r in rates):
        return ""
    text = ("- **Throw.** Planned on the Koopman model with CasADi and IPOPT, run open loop on "
            "the Drake arm, the magnet letting go at the planned step. ")
    first = [values.get(f"throw_first_success_rate_bin{b}") for b in (1, 2)]
    if all(_finite(r) for r in first):
        text += (f"First throws land in the bin {_share(first[0])} and {_share(first[1])} of "
                 "the time. ")
    corrections = values.get("throw_correction_iterations")
    landed = (f"{_share(rates[0])} and {_share(rates[1])} of the throws land within the bin "
              "radius")
    if max(rates) == 0:
        text += ("Correcting the aim by the miss lands none within the bin radius"
                 + (f" (median miss {values['throw_landing_error_mm_median']:.0f} mm)."
                    if _finite(values.get("throw_landing_error_mm_median")) else "."))
    elif _finite(corrections) and corrections > 0:
        text += (f"Model mismatch makes some first throws miss; with the aim corrected by the "
                 f"miss, {landed}, after {corrections:.1f} corrections on average.")
    else:
        text += f"{landed} without a correction."
    return text + (" The bins sit where this arm can throw: while choosing them, a bin 0.55 m "
                   "out along x stayed about 0.3 m short after six corrections, and one 0.5 m "
                   "out along +y failed for a reason not yet run down, though -y works.")


def _catch_speed(values) -> str:
    speeds = [values.get(f"catch_tip_speed_median_dir{d}_mps") for d in (1, 2)]
    speeds = [s for s in speeds if _finite(s)]
    if not speeds:
        rates = [values.get(f"catch_success_rate_dir{d}") for d in (1, 2)]
        if all(_finite(r) for r in rates) and max(rates) == 0:
            return ("- **Catch speed.** Nothing was caught, so there is no tip speed at "
                    "capture.")
        return ""
    speed = max(speeds)
    text = f"- **Catch speed.** The tip moves at {speed:.2f} m/s at capture (median)"
    if speed < WAITING_MPS:
        return text + (": the arm reaches the intercept before the ball and waits there, so "
                       "these catches test the prediction and the placement more than the "
                       "arm's speed.")
    return text + ": the arm is still moving when the ball arrives."


def differences(values: dict, params) -> str:
    """Markdown bullets: where the catches and throws differ from the dissertation, and why.

    Args:
        values: {metric key: value} of a ``catch-throw`` run.
        params: the parameters the run used (after ``--quick`` shrinking).
    """
    parts = [_ball(params), _catch(values, params), _throw(values), _catch_speed(values)]
    return "\n".join(p for p in parts if p)
