"""Study ``airway-trial``: the head-to-head cadaver trial of Sec. 5.2.6, emulated."""

import sys
from pathlib import Path

from studies.airway_trial.params import Params, validate
from studies.airway_trial.study import NAME, TITLE, run
from studies.cli import run_study

DEFAULT_PARAMS = Path(__file__).parents[1] / "params" / "airway_trial.yaml"

__all__ = ["NAME", "TITLE", "DEFAULT_PARAMS", "Params", "validate", "run", "main"]


def main(argv=None) -> int:
    return run_study(sys.modules[__name__], argv)
