"""Study ``srm``: the steering-reeling mechanism's closed-form models (Haggerty 2023, Ch. 3)."""

import sys
from pathlib import Path

from studies.cli import run_study
from studies.srm.params import Params, validate
from studies.srm.study import NAME, TITLE, run

DEFAULT_PARAMS = Path(__file__).parents[1] / "params" / "srm.yaml"

__all__ = ["NAME", "TITLE", "DEFAULT_PARAMS", "Params", "validate", "run", "main"]


def main(argv=None) -> int:
    return run_study(sys.modules[__name__], argv)
