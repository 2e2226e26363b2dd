"""Parameters of the ``vine-environment`` study, as loaded from YAML (units in the names)."""

import dataclasses as dc

from plants.common.validation import validate_fields
from plants.vine.body import EvertingBody, validate_body
from plants.vine.closed_form_params import (
    AxialTest,
    ClosedFormTransverse,
    ComplianceCase,
    PathCase,
    ScaleSweep,
    TailCase,
    WrapTestData,
    YieldStats,
    validate_axial_test,
    validate_closed_form_transverse,
    validate_path_case,
    validate_wrap_test,
    validate_yield_stats,
)


@dc.dataclass
class Params:
    yield_pressure: YieldStats = dc.field(default_factory=YieldStats)
    wrap_test: WrapTestData = dc.field(default_factory=WrapTestData)
    transverse: ClosedFormTransverse = dc.field(default_factory=ClosedFormTransverse)
    axial: AxialTest = dc.field(default_factory=AxialTest)
    robot: EvertingBody = dc.field(default_factory=EvertingBody)
    tortuous_path: PathCase = dc.field(default_factory=PathCase)
    all_axial_path: PathCase = dc.field(default_factory=PathCase)
    scale: ScaleSweep = dc.field(default_factory=ScaleSweep)
    tail: TailCase = dc.field(default_factory=TailCase)
    compliance: ComplianceCase = dc.field(default_factory=ComplianceCase)


def validate(params: Params) -> None:
    """Checks every parameter up front; errors name the YAML key, value and domain."""
    validate_yield_stats(params.yield_pressure)
    validate_wrap_test(params.wrap_test)
    validate_closed_form_transverse(params.transverse)
    validate_axial_test(params.axial)
    validate_body(params.robot, "robot.")
    validate_path_case(params.tortuous_path, "tortuous_path.")
    validate_path_case(params.all_axial_path, "all_axial_path.")
    validate_fields(params)
