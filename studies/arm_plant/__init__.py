"""Study ``arm-plant``: the pneumatic soft arms in Drake, Robot 1, Robot 2 or your own (Ch. 4)."""

import sys
from pathlib import Path

from studies.arm_plant.params import Params, validate
from studies.arm_plant.study import NAME, TITLE, run
from studies.cli import run_study

DEFAULT_PARAMS = Path(__file__).parents[1] / "params" / "arm_plant.yaml"

__all__ = ["NAME", "TITLE", "DEFAULT_PARAMS", "Params", "validate", "run", "main"]


def main(argv=None) -> int:
    return run_study(sys.modules[__name__], argv)
