"""Parameters of the ``vine-sim`` study, as loaded from YAML (units in the names)."""

import dataclasses as dc

from plants.common.validation import require_in_range, require_nonnegative, require_positive
from plants.vine.body import CalibratedTail, load_calibrated_tail, validate_tail
from plants.vine.plant_params import VinePlantParams, load_vine_robot, validate_plant_params
from plants.vine.scenes import (
    PegCourse,
    TransverseTest,
    validate_peg_course,
    validate_transverse_test,
)


@dc.dataclass
class WrapTest:
    cylinder_diameter_cm: float = 9.25
    wraps_pi: list[float] = dc.field(default_factory=lambda: [0, 1, 2, 3, 4])
    iterations: int = 12
    probe_s: float = 0.2


@dc.dataclass
class TransverseRun(TransverseTest):
    """The Fig. 2.5 grid run in Drake at one pressure for ``duration_s``."""

    pressure_kpa: float = 15.0
    duration_s: float = 0.3


@dc.dataclass
class PegCourseRun(PegCourse):
    """The peg course with the onset bisection's settings (iterations of ``probe_s`` runs)."""

    iterations: int = 8
    probe_s: float = 0.2


@dc.dataclass
class SrmThreshold:
    body_length_cm: float = 100.0
    ramp_kpa_per_s: float = 0.5
    max_kpa: float = 2.0


@dc.dataclass
class Retraction:
    pressure_kpa: float = 1.0
    duration_s: float = 10.0
    pull_margin: float = 3.0
    pegs: int = 2


@dc.dataclass
class Workspace:
    samples: list[list[float]] = dc.field(default_factory=list)
    grow_kpa: float = 0.40
    settle_s: float = 1.5
    grow_s: float = 3.0


@dc.dataclass
class Anchored:
    supported_cm: float = 40.0
    support_deg: float = 45.0
    free_cm: float = 20.0
    hinge_deg: float = -60.0
    peg_radius_cm: float = 2.5


@dc.dataclass
class Speed:
    segments: list[int] = dc.field(default_factory=lambda: [30, 100])
    pressure_kpa: float = 4.0
    duration_s: float = 1.0


@dc.dataclass
class Recording:
    pegs: int = 3
    pressure_kpa: float = 0.45
    duration_s: float = 2.0


@dc.dataclass
class Params:
    tail_constants_from_chapter2: bool = True
    tail: CalibratedTail = dc.field(default_factory=load_calibrated_tail)
    sequence_scenario: str = "vine_scenarios/fig3_2_sequence.yaml"
    ldpe_robot: VinePlantParams = dc.field(default_factory=lambda: load_vine_robot("ldpe"))
    srm_robot: VinePlantParams = dc.field(default_factory=lambda: load_vine_robot("srm"))
    wrap: WrapTest = dc.field(default_factory=WrapTest)
    transverse: TransverseRun = dc.field(default_factory=TransverseRun)
    peg_course: PegCourseRun = dc.field(default_factory=PegCourseRun)
    srm_threshold: SrmThreshold = dc.field(default_factory=SrmThreshold)
    retraction: Retraction = dc.field(default_factory=Retraction)
    workspace: Workspace = dc.field(default_factory=Workspace)
    anchored: Anchored = dc.field(default_factory=Anchored)
    speed: Speed = dc.field(default_factory=Speed)
    recording: Recording = dc.field(default_factory=Recording)


def validate(params: Params) -> None:
    """Checks every parameter up front; errors name the YAML key, value and domain."""
    validate_tail(params.tail)
    for name in ("ldpe_robot", "srm_robot"):
        try:
            validate_plant_params(getattr(params, name))
        except ValueError as err:
            raise ValueError(f"{name}.{err}") from None
    if params.srm_robot.reel != "srm":
        raise ValueError(f"srm_robot.reel must be 'srm', got {params.srm_robot.reel!r}")
    w = params.wrap
    require_positive("wrap.cylinder_diameter_cm", w.cylinder_diameter_cm)
    require_nonnegative("wrap.wraps_pi", w.wraps_pi)
    require_positive("wrap.probe_s", w.probe_s)
    t = params.transverse
    require_positive("transverse.pressure_kpa", t.pressure_kpa)
    if t.pressure_kpa <= params.ldpe_robot.yield_pressure_kpa:
        raise ValueError(f"transverse.pressure_kpa ({t.pressure_kpa}) must exceed the yield "
                         f"pressure ({params.ldpe_robot.yield_pressure_kpa} kPa)")
    validate_transverse_test(t)
    require_positive("transverse.duration_s", t.duration_s)
    validate_peg_course(params.peg_course)
    require_positive("peg_course.probe_s", params.peg_course.probe_s)
    for name in ("wrap", "peg_course"):
        if getattr(params, name).iterations < 1:
            raise ValueError(f"{name}.iterations must be >= 1")
    s = params.srm_threshold
    for key in ("body_length_cm", "ramp_kpa_per_s", "max_kpa"):
        require_positive(f"srm_threshold.{key}", getattr(s, key))
    r = params.retraction
    require_positive("retraction.pressure_kpa", r.pressure_kpa)
    require_positive("retraction.duration_s", r.duration_s)
    require_in_range("retraction.pull_margin", r.pull_margin, 1.0, 10.0)
    if r.pegs < 1:
        raise ValueError(f"retraction.pegs must be >= 1, got {r.pegs}")
    ws = params.workspace
    lower, upper = params.srm_robot.srm.hinge_limits_deg
    for i, sample in enumerate(ws.samples):
        if len(sample) != 2:
            raise ValueError(f"workspace.samples[{i}] needs [L1_cm, hinge_deg], got {sample}")
        require_positive(f"workspace.samples[{i}] L1_cm", sample[0])
        require_in_range(f"workspace.samples[{i}] hinge_deg", sample[1], lower, upper,
                         closed_high=True)
    for key in ("grow_kpa", "settle_s", "grow_s"):
        require_positive(f"workspace.{key}", getattr(ws, key))
    a = params.anchored
    for key in ("supported_cm", "free_cm", "peg_radius_cm"):
        require_positive(f"anchored.{key}", getattr(a, key))
    require_in_range("anchored.support_deg", a.support_deg, -120.0, 120.0, closed_high=True)
    require_in_range("anchored.hinge_deg", a.hinge_deg, lower, upper, closed_high=True)
    sp = params.speed
    if not sp.segments or min(sp.segments) < 1:
        raise ValueError(f"speed.segments must be positive counts, got {sp.segments}")
    require_positive("speed.pressure_kpa", sp.pressure_kpa)
    require_positive("speed.duration_s", sp.duration_s)
    if not params.sequence_scenario:
        raise ValueError("sequence_scenario must name a scenario YAML file")
    rec = params.recording
    if rec.pegs < 1:
        raise ValueError(f"recording.pegs must be >= 1, got {rec.pegs}")
    require_positive("recording.pressure_kpa", rec.pressure_kpa)
    require_positive("recording.duration_s", rec.duration_s)
