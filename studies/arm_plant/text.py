"""The ``arm-plant`` report's "where we differ" prose, generated from the metric values.

The words and the conditions that choose them are in ``differences.md.j2``:
each claim is chosen by a condition on the numbers it sits next to, so the
text cannot contradict them.
"""

from plants.arm.params import display_name, load_arms, short_name
from studies.prose import render
from studies.report import load_dissertation_numbers


def differences(values: dict, params) -> str:
    """Markdown bullets: where the simulated arms differ from the dissertation, and why.

    Args:
        values: {metric key: value} of an ``arm-plant`` run.
        params: the run's ``studies.arm_plant.Params`` (for the arms).
    """
    arms = [dict(key=short_name(name), who=display_name(name), arm=arm)
            for name, arm in load_arms(params.arms, params.arms_file).items()]
    return render("arm_plant/differences.md.j2", values=values, arms=arms,
                  stated=load_dissertation_numbers("arm-plant"))
