"""Parameters of the ``arm-koopman`` study, as loaded from YAML (units in the names)."""

import dataclasses as dc
from typing import Optional

from plants.arm.excitation import StepTraining, validate_step_training
from plants.arm.params import load_arms
from plants.arm.sensors import MarkerParams
from plants.common.validation import require_in_range, require_positive


@dc.dataclass
class Params:
    """The study's parameters (the rest are documented in studies/params/arm_koopman.yaml).

    Attributes:
        arms_file: the arms file (null: plants/arm/arms.yaml).
        arms: one or two arm names in ``arms_file``. The first takes Robot 1's
            part (App. A and Sec. 4.3: circles, delays vs training minutes,
            reconstruction, static operator, timing), the last Robot 2's
            (Sec. 4.2: observables on a Gaussian-sum validation run, modes,
            the reduced model, the peer cross-checks).
        markers: marker sets by arm name; an arm not listed gets
            ``plants.arm.params.default_markers`` at ``rate_hz``.
    """

    arms_file: Optional[str] = None
    arms: list[str] = dc.field(default_factory=lambda: ["robot1", "robot2"])
    rate_hz: float = 60.0
    markers: dict[str, MarkerParams] = dc.field(default_factory=lambda: {
        "robot1": MarkerParams(), "robot2": MarkerParams(layout="muscles", count=5)})
    training: StepTraining = dc.field(default_factory=StepTraining)
    robot1_training_episodes: int = 2
    robot2_training_episodes: int = 1
    robot2_validation_s: float = 150.0
    step_floor_mm: float = 2.0
    sample_counts: list[int] = dc.field(default_factory=lambda: [1000, 4000, 18000])
    monomial_orders: list[int] = dc.field(default_factory=lambda: [1, 2, 3, 4])
    delays: list[int] = dc.field(default_factory=lambda: [0, 1, 2, 5, 10])
    early_delays: int = 10
    reduced_modes: int = 35
    minutes: list[float] = dc.field(default_factory=lambda: [1, 2, 5, 10])
    sweep_delays: list[int] = dc.field(default_factory=lambda: [0, 1, 2, 5, 10])
    control_delays: int = 2
    control_minutes: float = 5.0
    converged_within: float = 0.05
    circle_frequencies_hz: list[float] = dc.field(
        default_factory=lambda: [0.1, 0.2, 0.4, 0.8, 1.0, 1.1])
    circle_cycles: float = 2.0
    circle_lead_s: float = 3.0
    circle_amplitudes: dict[str, float] = dc.field(
        default_factory=lambda: {"low": 0.08, "medium": 0.13, "high": 0.5})


def _integers(key, values, low):
    if not values:
        raise ValueError(f"{key} must list at least one value")
    for v in values:
        if int(v) != v or v < low:
            raise ValueError(f"{key} entries must be integers >= {low}, got {v!r}")


def validate(params: Params) -> None:
    """Checks every parameter up front; errors name the YAML key, value and domain.

    The arms are loaded here, so a missing arms file, an arm it lacks or a key
    it should not have fails before any simulation.
    """
    if not 1 <= len(params.arms) <= 2:
        raise ValueError(f"arms must name one or two arms (Robot 1's part, then Robot 2's), "
                         f"got {params.arms}")
    for key in ("rate_hz", "robot2_validation_s", "step_floor_mm", "control_minutes",
                "converged_within", "circle_cycles"):
        require_positive(key, getattr(params, key))
    require_in_range("circle_lead_s", params.circle_lead_s, 0.0, 60.0)
    validate_step_training(params.training)
    t = params.training
    _integers("robot1_training_episodes", [params.robot1_training_episodes], 1)
    _integers("robot2_training_episodes", [params.robot2_training_episodes], 1)
    _integers("sample_counts", params.sample_counts, 1)
    _integers("monomial_orders", params.monomial_orders, 1)
    _integers("delays", params.delays, 0)
    _integers("sweep_delays", params.sweep_delays, 0)
    _integers("early_delays", [params.early_delays], 0)
    _integers("control_delays", [params.control_delays], 0)
    _integers("reduced_modes", [params.reduced_modes], 1)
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
    for f in params.circle_frequencies_hz:
        require_positive("circle_frequencies_hz", f)
    if not params.circle_amplitudes:
        raise ValueError("circle_amplitudes must name at least one deflection level")
    for level, a in params.circle_amplitudes.items():
        require_in_range(f"circle_amplitudes.{level}", a, 1e-6, 1.0, closed_high=True)
    load_arms(params.arms, params.arms_file)
    for name in params.arms:
        if name not in params.markers:
            continue
        m = params.markers[name]
        if m.rate_hz != params.rate_hz:
            raise ValueError(f"markers.{name}.rate_hz must equal rate_hz ({params.rate_hz:g}), "
                             f"got {m.rate_hz:g}")
        if m.layout not in ("backbone", "muscles"):
            raise ValueError(f"markers.{name}.layout must be 'backbone' or 'muscles', "
                             f"got {m.layout!r}")
