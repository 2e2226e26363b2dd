"""Parameters of the ``arm-koopman`` study, as loaded from YAML (units in the names)."""

import dataclasses as dc
from typing import Optional

from plants.arm.excitation import StepTraining, validate_step_training
from plants.arm.params import load_arms
from plants.arm.sensors import MarkerParams, validate_markers
from plants.common.validation import (
    each,
    field,
    in_range,
    integer_at_least,
    nonempty,
    positive,
    validate_fields,
)


@dc.dataclass
class Params:
    """The study's parameters (the rest are documented in studies/params/arm_koopman.yaml).

    Attributes:
        arms_file: the arms file (null: plants/arm/arms.yaml).
        arms: one or two arm names in ``arms_file``, the arms of Sec. 4.3,
            each trained on ``training``. The first takes Robot 1's part
            (App. A and Sec. 4.3: circles, delays vs training minutes,
            reconstruction, static operator, timing); the last is trained
            too, for its workspace coverage.
        sec42_arm: the arm of Sec. 4.2 (observables, modes, the reduced model
            and its LQR, the peer cross-checks); null: the last of ``arms``.
        markers: marker sets by arm name; an arm not listed gets
            ``plants.arm.params.default_markers`` at ``rate_hz``.
        training: the Sec. 4.3 steps of ``arms``.
        sec42_gaussian_s, sec42_steps: the Sec. 4.2 record, a Gaussian-sum
            run and a run of held steps; the first half of each trains, the
            second half validates.
    """

    arms_file: Optional[str] = None
    arms: list[str] = dc.field(default_factory=lambda: ["robot1", "robot2"])
    sec42_arm: Optional[str] = None
    rate_hz: float = field(60.0, check=positive)
    markers: dict[str, MarkerParams] = dc.field(default_factory=lambda: {
        "robot1": MarkerParams(), "robot2": MarkerParams(layout="muscles", count=5),
        "helical_sec42": MarkerParams(layout="muscles", count=5)})
    training: StepTraining = dc.field(default_factory=lambda: StepTraining(hold="settle"))
    robot1_training_episodes: int = field(2, check=integer_at_least(1))
    robot2_training_episodes: int = field(1, check=integer_at_least(1))
    sec42_gaussian_s: float = field(240.0, check=positive)
    sec42_steps: StepTraining = dc.field(default_factory=lambda: StepTraining(
        steps=40, co_contraction="independent"))
    step_floor_mm: float = field(2.0, check=positive)
    sample_counts: list[int] = field(default_factory=lambda: [1000, 4000, 18000],
                                     check=(nonempty, integer_at_least(1)))
    monomial_orders: list[int] = field(default_factory=lambda: [1, 2, 3, 4],
                                       check=(nonempty, integer_at_least(1)))
    delays: list[int] = field(default_factory=lambda: [0, 1, 2, 5, 10],
                              check=(nonempty, integer_at_least(0)))
    early_delays: int = field(10, check=integer_at_least(0))
    reduced_modes: int = field(35, check=integer_at_least(1))
    mode_counts: list[int] = field(default_factory=lambda: [5, 10, 20, 35, 50, 70, 100, 200],
                                   check=(nonempty, integer_at_least(1)))
    rom_lqr_s: float = field(8.0, check=positive)
    rom_lqr_q_tip: float = field(1.0, check=positive)
    rom_lqr_r: float = field(1.0, check=positive)
    minutes: list[float] = dc.field(default_factory=lambda: [1, 2, 5, 10])
    sweep_delays: list[int] = field(default_factory=lambda: [0, 1, 2, 5, 10],
                                    check=(nonempty, integer_at_least(0)))
    control_delays: int = field(2, check=integer_at_least(0))
    control_minutes: float = field(5.0, check=positive)
    converged_within: float = field(0.05, check=positive)
    circle_frequencies_hz: list[float] = field(
        default_factory=lambda: [0.1, 0.2, 0.4, 0.8, 1.0, 1.1], check=positive)
    circle_cycles: float = field(2.0, check=positive)
    circle_lead_s: float = field(3.0, check=in_range(0.0, 60.0))
    circle_amplitudes: dict[str, float] = field(
        default_factory=lambda: {"low": 0.155, "medium": 0.27, "high": 1.0},
        check=(nonempty, each(in_range(1e-6, 1.0, closed_high=True))))


def validate(params: Params) -> None:
    """Checks every parameter up front; errors name the YAML key, value and domain.

    The arms are loaded here, so a missing arms file, an arm it lacks or a key
    it should not have fails before any simulation.
    """
    if not 1 <= len(params.arms) <= 2:
        raise ValueError(f"arms must name one or two arms (Robot 1's part, then Robot 2's), "
                         f"got {params.arms}")
    validate_fields(params)
    validate_step_training(params.training)
    validate_step_training(params.sec42_steps, "sec42_steps")
    t = params.training
    if 1 not in params.monomial_orders:
        raise ValueError(f"monomial_orders must include 1 (the state-only model), "
                         f"got {params.monomial_orders}")
    if 0 not in params.delays or 0 not in params.sweep_delays:
        raise ValueError("delays and sweep_delays must include 0 (the state-only model)")
    budget = params.robot1_training_episodes * t.steps * t.hold_s / 60
    for key, values in (("minutes", params.minutes), ("control_minutes",
                                                      [params.control_minutes])):
        for v in values:
            if not 0 < v <= budget + 1e-9:
                raise ValueError(f"{key} entries must lie in (0, {budget:g}] (the Robot 1 "
                                 f"training minutes), got {v!r}")
    load_arms(params.arms, params.arms_file)
    if params.sec42_arm is not None:
        try:
            load_arms([params.sec42_arm], params.arms_file)
        except ValueError as err:
            raise ValueError(f"sec42_arm {params.sec42_arm!r}: {err} (null: the last of "
                             "arms)") from err
    for name in study_arms(params):
        if name not in params.markers:
            continue
        m = params.markers[name]
        if m.rate_hz != params.rate_hz:
            raise ValueError(f"markers.{name}.rate_hz must equal rate_hz ({params.rate_hz:g}), "
                             f"got {m.rate_hz:g}")
        validate_markers(m, f"markers.{name}")


def sec42_arm(params: Params) -> str:
    """The name of the Sec. 4.2 arm (``sec42_arm``, else the last of ``arms``)."""
    return params.sec42_arm if params.sec42_arm is not None else params.arms[-1]


def study_arms(params: Params) -> list[str]:
    """Every arm the study runs: ``arms`` and the Sec. 4.2 arm, each once."""
    return list(dict.fromkeys([*params.arms, sec42_arm(params)]))
