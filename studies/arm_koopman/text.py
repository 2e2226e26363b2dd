"""The ``arm-koopman`` report's "where we differ" prose, generated from the metric values.

The words and the conditions that choose them are in ``differences.md.j2``:
each claim is chosen by a condition on the numbers it sits next to, so the
text cannot contradict them.
"""

import math

from plants.arm.params import default_markers, display_name, load_arms, short_name
from plants.arm.plant import first_mode
from studies.arm_koopman.params import sec42_arm
from studies.prose import render

# The study fits and times its pipeline on at most this many samples.
TIMED_SAMPLES = 18000


def differences(values: dict, params) -> str:
    """Markdown bullets: where the Koopman models differ from the dissertation, and why.

    Args:
        values: {metric key: value} of an ``arm-koopman`` run.
        params: the parameters the run used (after ``--quick`` shrinking).
    """
    first, last = params.arms[0], sec42_arm(params)
    arm = load_arms(params.arms, params.arms_file)[first]
    markers = params.markers.get(first) or default_markers(arm, params.rate_hz)
    t = params.training
    samples = min(TIMED_SAMPLES, params.robot1_training_episodes * t.steps
                  * round(t.hold_s * params.rate_hz))
    coords = 3 * markers.count * (len(arm.muscles) if markers.layout == "muscles" else 1)
    return render("arm_koopman/differences.md.j2", values=values, params=params,
                  first=dict(who=display_name(first), arm=arm),
                  last=dict(key=short_name(last), who=display_name(last)),
                  noise_mm=markers.noise_mm, mode_hz=first_mode(arm)[0] / (2 * math.pi),
                  samples=samples, coords=coords)
