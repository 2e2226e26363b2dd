"""The ``arm-control`` report's "where we differ" prose, generated from the metric values.

The words and the conditions that choose them are in ``differences.md.j2``:
each claim is chosen by a condition on the numbers it sits next to, so the
text cannot contradict them; a claim whose number the run did not produce is
left out. Robot 1's metric keys are plain, Robot 2's start with ``r2_``.
"""

from studies.prose import render


def differences(values: dict, params) -> str:
    """Markdown bullets: where the closed loop differs from the dissertation, and why.

    Args:
        values: {metric key: value} of an ``arm-control`` run.
        params: the parameters the run used (after ``--quick`` shrinking).
    """
    return render("arm_control/differences.md.j2", values=values, params=params)
