"""The ``airway-sweep`` report's "where we differ" prose (``differences.md.j2``),
chosen by the metrics it describes."""

from studies.airway_sweep.params import Params
from studies.prose import render


def differences(values: dict, params: Params) -> str:
    """Markdown bullets of how an airway-sweep run (``values``: metric key -> value; ``params``
    after ``--quick``) differs from the dissertation, each comparison chosen by its numbers."""
    return render("airway_sweep/differences.md.j2", values=values, params=params)
