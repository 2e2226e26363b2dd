"""Report prose of ``vine-environment``: the axial section here, the "where we
differ" words in ``differences.md.j2``, each outcome chosen by a condition on the
number it describes.

``values`` holds the run's metric values and, beside them, the few derived
numbers the prose quotes that are not metrics (the diameter scan of the wrap
fit, the per-diameter rows of the scale study, the rolled tail's pressure
range, the burst wrap with the text's mu_c, and whether the calibrated tail
file matches this run's fit; see ``DERIVED``).
"""

import numpy as np

from plants.common.units import KPA
from studies.prose import render
from studies.report import format_value, load_dissertation_numbers

NAME = "vine-environment"
DERIVED = ("wrap_scan_diameter_cm", "wrap_scan_mu", "wrap_scan_rmse_kpa", "scale_rows",
           "inverted_tail_burst_revolutions_paper_mu", "rolled_tail_pressure_kpa",
           "tail_file_matches_fit")
# A fit error (MAPE, %) below this counts as reproducing a row.
FIT_MAPE_PCT = 5.0


def axial_section(v, slope_printed: float, shear_share_pct: float) -> str:
    """The section on Table 2.2's printed prediction row."""
    printed = v["axial_printed_row_one_thickness_mape"]
    verdict = (f"no single thickness reproduces the printed row (best MAPE {printed:.1f} %)"
               if printed > FIT_MAPE_PCT else
               f"one thickness reproduces the printed row to {printed:.1f} % MAPE")
    return ("Eq. 2.9 with E = 303 MPa and G = 206 MPa has G pi R t >> E I pi^2 / L^2 for any "
            "plausible wall, so P_cr falls as L^-2. The measured row falls as "
            f"L^{v['axial_loglog_slope_measured']:.2f} and the printed 'predicted' row as "
            f"L^{slope_printed:.2f}; {verdict}. We therefore fit eq. 2.9 to the measured row "
            "through the two membrane stiffnesses E t and G t; the fitted G t is about "
            f"{shear_share_pct:.1f} % of the literature G times the fitted thickness, which we "
            "read as the low shear stiffness of a thin film that wrinkles before it shears.")


def _paper_mu_on_scan(values: dict, target) -> tuple:
    """(D, RMSE) at which the wrap fit's diameter scan reaches the printed mean mu_c
    ``target``, by interpolation; (None, None) when the scan does not reach it."""
    scan_d, scan_mu, scan_rmse = (np.asarray(values[k]) for k in
                                  ("wrap_scan_diameter_cm", "wrap_scan_mu", "wrap_scan_rmse_kpa"))
    if target is None or not scan_mu.min() <= target <= scan_mu.max():
        return None, None
    order = np.argsort(scan_mu)
    d_paper = float(np.interp(target, scan_mu[order], scan_d[order]))
    return d_paper, np.interp(d_paper, scan_d, scan_rmse)


def differences(values: dict, params) -> str:
    """Where and why the ``vine-environment`` numbers differ from the dissertation's.

    Args:
        values: {metric key: metric value} of a run, plus the ``DERIVED`` keys.
        params: the run's ``studies.vine_environment.Params``.
    """
    missing = [k for k in DERIVED if k not in values]
    if missing:
        raise ValueError(f"values lacks the derived numbers {missing}")
    paper = {k: e.get("paper") for k, e in load_dissertation_numbers(NAME).items()}
    diameter, rmse = _paper_mu_on_scan(values, paper.get("capstan_mu_mean"))
    capstan_keys = [k for k in values if k.startswith("capstan_mu_") and k.endswith("g")]
    return render("vine_environment/differences.md.j2", values=values, params=params,
                  paper=paper, format_value=format_value, kpa=KPA, capstan_keys=capstan_keys,
                  fit_mape_pct=FIT_MAPE_PCT, paper_mu_diameter_cm=diameter,
                  paper_mu_rmse_kpa=rmse)
