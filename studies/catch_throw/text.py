"""The ``catch-throw`` report's "where we differ" prose, generated from the metric values.

The words and the conditions that choose them are in ``differences.md.j2``:
each claim is chosen by a condition on the numbers it sits next to, so the
text cannot contradict them; a claim whose number the run did not produce is
left out.
"""

from studies.prose import render


def differences(values: dict, params) -> str:
    """Markdown bullets: where the catches and throws differ from the dissertation, and why.

    Args:
        values: {metric key: value} of a ``catch-throw`` run.
        params: the parameters the run used (after ``--quick`` shrinking).
    """
    return render("catch_throw/differences.md.j2", values=values, params=params)
