"""Parameters of the Chapter 2 closed forms: the bench data and the Sec. 2.5 design cases.

The measured data sets the fits in ``plants.vine.calibration`` are made to and
checked against (yield pressure, the wrap test of Table 2.1, axial buckling of
Table 2.2, the Fig. 2.5 transverse grid), and the design cases that
``plants.vine.design`` evaluates (a path case, the scale sweep, rolled vs
inverted tail, fabric compliance). Loaded from YAML; units are in the field
names. Each dataclass declares its fields' domains
(``plants.common.validation.field``); a ``validate_*`` function adds the
relations between fields.
"""

import dataclasses as dc
from typing import Optional

import numpy as np

from plants.common.validation import (
    field,
    friction,
    in_range,
    integer_at_least,
    nonnegative,
    positive,
    validate_fields,
)
from plants.vine.path import PathSpec, compile_path
from plants.vine.scenes import TransverseTest, validate_transverse_test


@dc.dataclass
class YieldStats:
    """The measured yield (growth-onset) pressure over ``trials`` trials, in kPa."""

    mean_kpa: float = field(3.210, check=positive)
    sd_kpa: float = field(0.509, check=positive)
    min_kpa: float = field(2.301, check=positive)
    max_kpa: float = field(4.036, check=positive)
    trials: int = field(27, check=integer_at_least(1))


def validate_yield_stats(y: YieldStats, prefix: str = "yield_pressure.") -> None:
    """Raises ValueError naming the YAML key of a bad entry."""
    validate_fields(y, prefix)
    if not y.min_kpa <= y.mean_kpa <= y.max_kpa:
        raise ValueError(f"{prefix.rstrip('.')}: need min_kpa <= mean_kpa <= max_kpa, got "
                         f"{y.min_kpa}, {y.mean_kpa}, {y.max_kpa}")


@dc.dataclass
class WrapTestData:
    """Table 2.1: growth pressure with the body wrapped around a cylinder.

    Attributes:
        wrap_angle_pi: wrap angles, in multiples of pi.
        loaded_mass_g: the hanging masses of the loaded rows.
        loaded_pressure_kpa: one row per loaded mass, one column per wrap angle.
        unloaded_pressure_kpa: one value per wrap angle.
        diameter_cm: the tested robot's diameter (null: the study's robot).
    """

    wrap_angle_pi: list[float] = field(default_factory=list, check=positive)
    loaded_mass_g: list[float] = field(default_factory=list, check=positive)
    loaded_pressure_kpa: list[list[float]] = field(default_factory=list, check=positive)
    unloaded_pressure_kpa: list[float] = field(default_factory=list, check=positive)
    diameter_cm: Optional[float] = field(None, check=positive)


def validate_wrap_test(w: WrapTestData, prefix: str = "wrap_test.") -> None:
    """Raises ValueError naming the YAML key of a bad entry or a table of the wrong shape."""
    validate_fields(w, prefix)
    if np.shape(w.loaded_pressure_kpa) != (len(w.loaded_mass_g), len(w.wrap_angle_pi)):
        raise ValueError(f"{prefix}loaded_pressure_kpa must have one row per loaded_mass_g and "
                         "one column per wrap_angle_pi, got shape "
                         f"{np.shape(w.loaded_pressure_kpa)}")
    if len(w.unloaded_pressure_kpa) != len(w.wrap_angle_pi):
        raise ValueError(f"{prefix}unloaded_pressure_kpa needs one value per wrap_angle_pi, "
                         f"got {len(w.unloaded_pressure_kpa)}")


@dc.dataclass
class ClosedFormTransverse(TransverseTest):
    """The Fig. 2.5 grid for eq. 2.6, with the tested robot's diameter and wall friction."""

    diameter_cm: float = field(2.4, check=positive)
    wall_mu: float = field(0.3, check=friction)


def validate_closed_form_transverse(t: ClosedFormTransverse,
                                    prefix: str = "transverse.") -> None:
    """Raises ValueError naming the YAML key of a bad entry."""
    validate_fields(t, prefix)
    validate_transverse_test(t, prefix)


@dc.dataclass
class AxialTest:
    """Table 2.2: axial buckling pressure vs buckle length, with the text's predictions.

    Attributes:
        diameter_cm: tested robot's diameter.
        youngs_modulus_mpa, shear_modulus_mpa: the skin's moduli.
        buckle_length_cm: the buckle lengths tested (at least two).
        measured_kpa: measured buckling pressure per length.
        printed_predicted_kpa: the text's predicted pressure per length.
    """

    diameter_cm: float = field(2.4, check=positive)
    youngs_modulus_mpa: float = field(303.0, check=positive)
    shear_modulus_mpa: float = field(206.0, check=positive)
    buckle_length_cm: list[float] = field(default_factory=list, check=positive)
    measured_kpa: list[float] = field(default_factory=list, check=positive)
    printed_predicted_kpa: list[float] = field(default_factory=list, check=positive)


def validate_axial_test(a: AxialTest, prefix: str = "axial.") -> None:
    """Raises ValueError naming the YAML key of a bad entry or a row of the wrong length."""
    validate_fields(a, prefix)
    for key in ("buckle_length_cm", "measured_kpa", "printed_predicted_kpa"):
        values = getattr(a, key)
        if len(values) != len(a.buckle_length_cm) or len(values) < 2:
            raise ValueError(f"{prefix}{key} needs one value per buckle length (>= 2), "
                             f"got {len(values)}")


@dc.dataclass
class PathCase:
    """A body of ``material_length_cm`` grown along ``path``, evaluated every ``step_cm``."""

    material_length_cm: float = field(200.0, check=positive)
    step_cm: float = field(1.0, check=positive)
    path: PathSpec = dc.field(default_factory=PathSpec)


def validate_path_case(case: PathCase, prefix: str) -> None:
    """Raises ValueError naming the YAML key of a bad entry or a path that does not compile."""
    validate_fields(case, prefix)
    compile_path(case.path)


@dc.dataclass
class ScaleSweep:
    """Robot diameters of the scale sweep; yield pressure scales as D^-exponent."""

    diameters_cm: list[float] = field(default_factory=list, check=positive)
    yield_scaling_exponent: float = field(2.0, check=nonnegative)


@dc.dataclass
class TailCase:
    """Rolled vs inverted tail (Fig. 2.11): a body wrapped on concentric cylinders.

    Attributes:
        mean_radius_cm: mean radius of the wrap.
        revolutions: revolutions of the path.
        bends_per_revolution: discrete bends each revolution is cut into.
        inverted_material_revolutions: the inverted tail's stored material, in revolutions.
        rolled_inverted_length_cm: inverted length behind the rolled tail's reel.
        rolled_extra_pressure_kpa: extra pressure to unroll the rolled tail.
    """

    mean_radius_cm: float = field(10.0, check=positive)
    revolutions: float = field(6.0, check=positive)
    bends_per_revolution: int = field(16, check=integer_at_least(1))
    inverted_material_revolutions: float = field(12.0, check=positive)
    rolled_inverted_length_cm: float = field(15.0, check=positive)
    rolled_extra_pressure_kpa: float = field(1.0, check=nonnegative)


@dc.dataclass
class ComplianceCase:
    """Rigid vs bias-cut compliant fabric (Fig. 2.8) on the all-axial path.

    Attributes:
        diameter_cm: body diameter.
        thread_stiffness_n_per_m: fabric stiffness along the threads (E_1 t).
        weave_shear_stiffness_n_per_m: in-plane shear stiffness (G_12 t).
        poisson_ratio: the fabric's nu_12.
        rigid_thread_angle_deg, compliant_thread_angle_deg: thread angle to the body axis.
        shear_ratio_sweep: G_12 / E_1 values swept.
    """

    diameter_cm: float = field(2.4, check=positive)
    thread_stiffness_n_per_m: float = field(25000.0, check=positive)
    weave_shear_stiffness_n_per_m: float = field(300.0, check=positive)
    poisson_ratio: float = field(0.3, check=in_range(0.0, 0.5, closed_high=True))
    rigid_thread_angle_deg: float = field(0.0, check=in_range(0.0, 90.0, closed_high=True))
    compliant_thread_angle_deg: float = field(45.0, check=in_range(0.0, 90.0, closed_high=True))
    shear_ratio_sweep: list[float] = field(default_factory=list, check=positive)
