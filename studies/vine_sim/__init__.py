"""Study ``vine-sim``: the Drake vine robot against the closed forms of Ch. 2-3."""

import sys
from pathlib import Path

from studies.cli import run_study
from studies.vine_sim.params import Params, validate
from studies.vine_sim.study import NAME, TITLE, run

DEFAULT_PARAMS = Path(__file__).parents[1] / "params" / "vine_sim.yaml"

__all__ = ["NAME", "TITLE", "DEFAULT_PARAMS", "Params", "validate", "run", "main"]


def main(argv=None) -> int:
    return run_study(sys.modules[__name__], argv)
