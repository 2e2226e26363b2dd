"""Study ``catch-throw``: catching a swinging ball and throwing it into bins (Ch. 4)."""

import sys
from pathlib import Path

from studies.catch_throw.params import Params, validate
from studies.catch_throw.study import NAME, TITLE, run
from studies.cli import run_study

DEFAULT_PARAMS = Path(__file__).parents[1] / "params" / "catch_throw.yaml"

__all__ = ["NAME", "TITLE", "DEFAULT_PARAMS", "Params", "validate", "run", "main"]


def main(argv=None) -> int:
    return run_study(sys.modules[__name__], argv)
