"""Study ``arm-control``: Koopman-LQR with the static pregain on the arms (Haggerty 2023, Ch. 4)."""

import sys
from pathlib import Path

from studies.arm_control.params import Params, validate
from studies.arm_control.study import NAME, TITLE, run
from studies.cli import run_study

DEFAULT_PARAMS = Path(__file__).parents[1] / "params" / "arm_control.yaml"

__all__ = ["NAME", "TITLE", "DEFAULT_PARAMS", "Params", "validate", "run", "main"]


def main(argv=None) -> int:
    return run_study(sys.modules[__name__], argv)
