"""Study ``airway-sweep``: first-pass success over device, anatomy and setting (Ch. 5)."""

import sys
from pathlib import Path

from studies.airway_sweep.params import Params, validate
from studies.airway_sweep.study import NAME, TITLE, run
from studies.cli import run_study

DEFAULT_PARAMS = Path(__file__).parents[1] / "params" / "airway_sweep.yaml"

__all__ = ["NAME", "TITLE", "DEFAULT_PARAMS", "Params", "validate", "run", "main"]


def main(argv=None) -> int:
    return run_study(sys.modules[__name__], argv)
