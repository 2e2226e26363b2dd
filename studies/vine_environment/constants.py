"""The Ch. 2 constants that later studies reuse, computed from the default fits.

The Ch. 3 robots' own capstan and yield constants are not given in the
dissertation; the ``srm`` and ``vine-sim`` studies take them from the Ch. 2
wrap-test fit and yield data, recomputed here from the ``vine-environment``
defaults so that they never go stale.
"""

from pathlib import Path

import numpy as np
from pydrake.common.yaml import yaml_load_typed

from plants.common.units import CM, GRAM, KPA, STANDARD_GRAVITY
from plants.vine.calibration import calibrate_wrap_test
from studies.vine_environment.params import Params

DEFAULT_PARAMS = Path(__file__).parents[1] / "params" / "vine_environment.yaml"


def tail_constants() -> tuple[float, float, float]:
    """(mu_c, C in N, yield force F_y = Y A in N) from the Ch. 2 defaults."""
    ch2 = yaml_load_typed(schema=Params, filename=str(DEFAULT_PARAMS))
    w = ch2.wrap_test
    y = ch2.yield_pressure.mean_kpa * KPA
    fit = calibrate_wrap_test(
        np.asarray(w.wrap_angle_pi) * np.pi, np.asarray(w.loaded_pressure_kpa) * KPA,
        np.asarray(w.loaded_mass_g) * GRAM * STANDARD_GRAVITY,
        np.asarray(w.unloaded_pressure_kpa) * KPA, y,
        radius=None if w.diameter_cm is None else w.diameter_cm * CM / 2)
    yield_force = y * np.pi * (ch2.robot.diameter_cm * CM / 2) ** 2
    return fit.mu_mean, fit.hold_tension, yield_force
