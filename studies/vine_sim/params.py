"""Parameters of the ``vine-sim`` study, as loaded from YAML (units in the names)."""

import dataclasses as dc

from plants.common.validation import (
    field,
    integer_at_least,
    nonempty,
    positive,
    validate_fields,
)
from plants.vine.body import CalibratedTail, load_calibrated_tail, validate_tail
from plants.vine.experiment_params import (
    AnchoredRun,
    PegCourseRun,
    RetractionRun,
    SrmThresholdRun,
    TransverseRun,
    WorkspaceRun,
    WrapOnsetRun,
    validate_anchored_run,
    validate_peg_course_run,
    validate_transverse_run,
    validate_workspace_run,
)
from plants.vine.plant_params import VinePlantParams, load_vine_robot, validate_plant_params


@dc.dataclass
class Speed:
    """The real-time factor, three pegs, for each segment count."""

    segments: list[int] = field(default_factory=lambda: [30, 100],
                                check=(nonempty, integer_at_least(1)))
    pressure_kpa: float = field(4.0, check=positive)
    duration_s: float = field(1.0, check=positive)


@dc.dataclass
class Recording:
    """The Meshcat replay: growth past ``pegs`` pegs."""

    pegs: int = field(3, check=integer_at_least(1))
    pressure_kpa: float = field(0.45, check=positive)
    duration_s: float = field(2.0, check=positive)


@dc.dataclass
class Params:
    tail_constants_from_chapter2: bool = True
    tail: CalibratedTail = dc.field(default_factory=load_calibrated_tail)
    sequence_scenario: str = field("vine_scenarios/fig3_2_sequence.yaml", check=nonempty)
    navigation_scenario: str = field("vine_scenarios/fig3_1_navigation.yaml", check=nonempty)
    ldpe_robot: VinePlantParams = dc.field(default_factory=lambda: load_vine_robot("ldpe"))
    srm_robot: VinePlantParams = dc.field(default_factory=lambda: load_vine_robot("srm"))
    wrap: WrapOnsetRun = dc.field(default_factory=WrapOnsetRun)
    transverse: TransverseRun = dc.field(default_factory=TransverseRun)
    peg_course: PegCourseRun = dc.field(default_factory=PegCourseRun)
    srm_threshold: SrmThresholdRun = dc.field(default_factory=SrmThresholdRun)
    retraction: RetractionRun = dc.field(default_factory=RetractionRun)
    workspace: WorkspaceRun = dc.field(default_factory=WorkspaceRun)
    anchored: AnchoredRun = dc.field(default_factory=AnchoredRun)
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
    validate_transverse_run(params.transverse, params.ldpe_robot.yield_pressure_kpa)
    validate_peg_course_run(params.peg_course)
    hinge_limits = params.srm_robot.srm.hinge_limits_deg
    validate_workspace_run(params.workspace, hinge_limits)
    validate_anchored_run(params.anchored, hinge_limits)
    validate_fields(params)
