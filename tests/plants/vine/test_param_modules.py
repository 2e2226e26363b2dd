"""The vine package's parameter dataclasses: declared domains and the checks between fields."""

import dataclasses as dc

import pytest

from plants.common.validation import validate_fields
from plants.vine.closed_form_params import (
    AxialTest,
    ClosedFormTransverse,
    WrapTestData,
    YieldStats,
    validate_axial_test,
    validate_closed_form_transverse,
    validate_wrap_test,
    validate_yield_stats,
)
from plants.vine.experiment_params import (
    AnchoredRun,
    TransverseRun,
    WorkspaceRun,
    validate_anchored_run,
    validate_transverse_run,
    validate_workspace_run,
)
from plants.vine.srm_params import (
    PrpWorkspace,
    SrmContactData,
    SrmDesign,
    validate_prp_workspace,
    validate_srm_design,
)

DESIGN = SrmDesign(scaling_diameters_mm=[20.0, 68.0])
WRAP = WrapTestData(wrap_angle_pi=[1.0, 2.0], loaded_mass_g=[10.0],
                    loaded_pressure_kpa=[[3.0, 4.0]], unloaded_pressure_kpa=[2.0, 2.5])
AXIAL = AxialTest(buckle_length_cm=[5.0, 10.0], measured_kpa=[9.0, 6.0],
                  printed_predicted_kpa=[8.0, 5.0])


def test_the_defaults_and_the_examples_pass():
    validate_srm_design(DESIGN)
    validate_fields(SrmContactData(), "srm_contact.")
    validate_prp_workspace(PrpWorkspace())
    validate_yield_stats(YieldStats())
    validate_wrap_test(WRAP)
    validate_axial_test(AXIAL)
    validate_closed_form_transverse(ClosedFormTransverse())
    validate_transverse_run(TransverseRun(), 1.0)
    validate_workspace_run(WorkspaceRun(samples=[[50.0, 30.0]]), (-90.0, 90.0))
    validate_anchored_run(AnchoredRun(), (-90.0, 90.0))


@pytest.mark.parametrize("check, message", [
    (lambda: validate_srm_design(dc.replace(DESIGN, packing_fraction=1.5)),
     r"design.packing_fraction must lie in \[1e-06, 1\], got 1.5"),
    (lambda: validate_srm_design(dc.replace(DESIGN, scaling_diameters_mm=[20.0])),
     "design.scaling_diameters_mm needs at least two"),
    (lambda: validate_srm_design(dc.replace(DESIGN, design_spool_diameter_mm=2.0)),
     r"design.design_spool_diameter_mm \(2.0\) must exceed"),
    (lambda: validate_fields(SrmContactData(monte_carlo_samples=50), "srm_contact."),
     "srm_contact.monte_carlo_samples must be an integer >= 100, got 50"),
    (lambda: validate_prp_workspace(PrpWorkspace(model_limits_deg=[105.0, -105.0])),
     "workspace.model_limits_deg must be increasing"),
    (lambda: validate_prp_workspace(PrpWorkspace(device_limits_deg=[10.0, 120.0])),
     "workspace.device_limits_deg must bracket 0 deg"),
    (lambda: validate_prp_workspace(PrpWorkspace(min_last_length=0.6)),
     r"workspace.min_last_length must lie in \[0, 0.5\), got 0.6"),
    (lambda: validate_prp_workspace(PrpWorkspace(target_near=[0.1])),
     r"workspace.target_near needs \(x, y\)"),
    (lambda: validate_yield_stats(YieldStats(min_kpa=3.5)),
     "yield_pressure: need min_kpa <= mean_kpa <= max_kpa"),
    (lambda: validate_wrap_test(dc.replace(WRAP, loaded_pressure_kpa=[[3.0]])),
     r"wrap_test.loaded_pressure_kpa must have one row .* got shape \(1, 1\)"),
    (lambda: validate_wrap_test(dc.replace(WRAP, diameter_cm=0.0)),
     "wrap_test.diameter_cm must be finite and > 0, got 0.0"),
    (lambda: validate_axial_test(dc.replace(AXIAL, measured_kpa=[9.0])),
     r"axial.measured_kpa needs one value per buckle length \(>= 2\), got 1"),
    (lambda: validate_closed_form_transverse(ClosedFormTransverse(wall_mu=2.5)),
     r"transverse.wall_mu must lie in \[0, 2\), got 2.5"),
    (lambda: validate_transverse_run(TransverseRun(pressure_kpa=1.0), 2.0),
     r"transverse.pressure_kpa \(1.0\) must exceed the yield pressure"),
    (lambda: validate_workspace_run(WorkspaceRun(samples=[[50.0, 150.0]]), (-90.0, 90.0)),
     r"workspace.samples\[0\] hinge_deg must lie in \[-90, 90\], got 150.0"),
    (lambda: validate_anchored_run(AnchoredRun(support_deg=130.0), (-90.0, 90.0)),
     r"anchored.support_deg must lie in \[-120, 120\], got 130.0"),
])
def test_bad_entries_name_key_value_and_domain(check, message):
    with pytest.raises(ValueError, match=message):
        check()
