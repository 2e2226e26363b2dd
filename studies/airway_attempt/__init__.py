"""Study ``airway-attempt``: sizes, and first passes of the two devices (Ch. 5)."""

import sys
from pathlib import Path

from studies.airway_attempt.params import Params, validate
from studies.airway_attempt.study import NAME, TITLE, run
from studies.cli import run_study

DEFAULT_PARAMS = Path(__file__).parents[1] / "params" / "airway_attempt.yaml"

__all__ = ["NAME", "TITLE", "DEFAULT_PARAMS", "Params", "validate", "run", "main"]


def main(argv=None) -> int:
    return run_study(sys.modules[__name__], argv)
