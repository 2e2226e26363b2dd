"""Parameters of the ``srm`` study, as loaded from YAML (units in the names)."""

import dataclasses as dc

from plants.vine.body import CalibratedTail, load_calibrated_tail, validate_tail
from plants.vine.scenes import PegCourse, validate_peg_course
from plants.vine.srm_params import (
    PrpWorkspace,
    SrmContactData,
    SrmDesign,
    validate_prp_workspace,
    validate_srm_design,
)


@dc.dataclass
class Params:
    design: SrmDesign = dc.field(default_factory=SrmDesign)
    srm_contact: SrmContactData = dc.field(default_factory=SrmContactData)
    peg_course: PegCourse = dc.field(default_factory=PegCourse)
    tail: CalibratedTail = dc.field(default_factory=load_calibrated_tail)
    workspace: PrpWorkspace = dc.field(default_factory=PrpWorkspace)


def validate(params: Params) -> None:
    """Checks every parameter up front; errors name the YAML key, value and domain."""
    validate_srm_design(params.design)
    validate_peg_course(params.peg_course)
    validate_tail(params.tail)
    validate_prp_workspace(params.workspace)
