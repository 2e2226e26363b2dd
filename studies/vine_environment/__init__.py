"""Study ``vine-environment``: vine robots in constrained paths (Haggerty 2023, Ch. 2)."""

import sys
from pathlib import Path

from studies.cli import run_study
from studies.vine_environment.params import Params, validate
from studies.vine_environment.study import NAME, TITLE, run

DEFAULT_PARAMS = Path(__file__).parents[1] / "params" / "vine_environment.yaml"

__all__ = ["NAME", "TITLE", "DEFAULT_PARAMS", "Params", "validate", "run", "main"]


def main(argv=None) -> int:
    return run_study(sys.modules[__name__], argv)
