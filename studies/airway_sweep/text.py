"""The ``airway-sweep`` report's "where we differ" prose (``differences.md.j2``),
chosen by the metrics it describes."""

from airway.analysis import DESIGN1_TREND_SWEEPS, MAP_SWEEPS
from airway.validation import VALIDATED_AT
from studies.airway_sweep.params import Params
from studies.prose import render


def differences(values: dict, params: Params) -> str:
    """Markdown bullets of how an airway-sweep run (``values``: metric key -> value; ``params``
    after ``--quick``) differs from the dissertation, each comparison chosen by its numbers."""
    levels = {name: list(factors.values())[0]
              for name, (_, factors) in DESIGN1_TREND_SWEEPS.items()}
    return render("airway_sweep/differences.md.j2", values=values, params=params,
                  params_collapse=levels["design1_vs_collapse"],
                  params_neck=levels["design1_vs_neck_mobility"],
                  maps=[*MAP_SWEEPS, "subgroups"], validated_at=VALIDATED_AT)
