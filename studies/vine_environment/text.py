"""Report prose of ``vine-environment``, generated from its numbers.

``values`` holds the run's metric values and, beside them, the few derived
numbers the prose quotes that are not metrics (the diameter scan of the wrap
fit, the per-diameter rows of the scale study, the rolled tail's pressure
range, the burst wrap with the text's mu_c, and whether the calibrated tail
file matches this run's fit; see ``DERIVED``). Every sentence that states an
outcome is chosen by a condition on the number it describes.
"""

import numpy as np

from plants.common.units import KPA
from studies.report import format_value, load_dissertation_numbers

NAME = "vine-environment"
DERIVED = ("wrap_scan_diameter_cm", "wrap_scan_mu", "wrap_scan_rmse_kpa", "scale_rows",
           "inverted_tail_burst_revolutions_paper_mu", "rolled_tail_pressure_kpa",
           "tail_file_matches_fit")
# A fit error (MAPE, %) below this counts as reproducing a row.
FIT_MAPE_PCT = 5.0
# A pressure range narrower than this share of its mean counts as near-constant.
FLAT_SHARE = 0.25


def _capstan(v, paper, params) -> str:
    scan_d, scan_mu, scan_rmse = (np.asarray(v[k]) for k in
                                  ("wrap_scan_diameter_cm", "wrap_scan_mu", "wrap_scan_rmse_kpa"))
    target = paper.get("capstan_mu_mean")
    order = np.argsort(scan_mu)
    if target is not None and scan_mu.min() <= target <= scan_mu.max():
        d_paper = float(np.interp(target, scan_mu[order], scan_d[order]))
        at_paper = (f"The printed mean {format_value(target)} is reached at D = {d_paper:.2f} cm, "
                    f"where the 12-point RMSE is {np.interp(d_paper, scan_d, scan_rmse):.2f} kPa "
                    f"instead of {v['wrap_rmse_kpa']:.2f} kPa.")
    else:
        at_paper = "No diameter in the scan reproduces the printed mean."
    keys = [k for k in v if k.startswith("capstan_mu_") and k.endswith("g")]
    ours = " / ".join(f"{v[k]:.3f}" for k in keys)
    printed = " / ".join(format_value(paper.get(k)) for k in keys)
    how = ("Fitting it as the diameter for which the Sec. 2.4.1 procedure fits all 12 points "
           "best gives" if params.wrap_test.diameter_cm is None
           else "The parameter file sets it to")
    tail = ("The calibrated tail that `srm` and `vine-sim` use (plants/vine/tail.yaml) is this "
            "fit." if v["tail_file_matches_fit"] else
            "The calibrated tail that `srm` and `vine-sim` use (plants/vine/tail.yaml) is not "
            "this run's fit: those studies do not see these parameters.")
    return (f"- **Capstan fit.** The wrap-test robot's diameter is not stated. {how} "
            f"{v['wrap_test_diameter_cm']:.2f} cm and mu_c = {ours} for the loaded rows, against "
            f"the printed {printed}. {at_paper} The first figure's right panel shows mu_c and "
            f"the RMSE against the assumed diameter. {tail}")


def _axial(v) -> str:
    printed = v["axial_printed_row_one_thickness_mape"]
    row = (f"the printed prediction row is not eq. 2.9 with one thickness (best {printed:.1f} % "
           "MAPE)" if printed > FIT_MAPE_PCT else
           f"the printed prediction row is eq. 2.9 with one thickness to {printed:.1f} % MAPE")
    measured = v["axial_pcr_mape_measured"]
    fit = "fits" if measured <= FIT_MAPE_PCT else "fits only"
    return (f"- **Axial buckling.** See the section above: {row}; eq. 2.9 through E t and G t "
            f"{fit} the measured row to {measured:.1f} % MAPE.")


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


def _scale(v, paper, params) -> str:
    rows = v["scale_rows"]
    peaks = "; ".join(
        f"{r['diameter']:g} cm: peak {r['peak'] / KPA:.1f} kPa, burst {r['burst'] / KPA:.1f} "
        f"kPa ({'completes' if r['completes'] else 'bursts'})" for r in rows)
    lowest = v["scale_lowest_pressure_diameter_cm"]
    agree = []
    if v["scale_4p86_bursts_at_first_buckle"] is not None:
        agree.append("the 4.86 cm robot bursts at its first buckle"
                     if v["scale_4p86_bursts_at_first_buckle"]
                     else "the 4.86 cm robot does not burst at its first buckle")
    agree.append("no robot completes" if lowest is None
                 else f"the {lowest:g} cm robot completes at the lowest peak")
    text = (f"- **Scale.** With a constant yield force (Y ~ 1/D^2), the calibrated eq. 2.9 and "
            f"burst ~ 1/D: {peaks}. Here {' and '.join(agree)}; the text reports that the "
            f"4.86 cm robot burst at the first buckle, that the "
            f"{format_value(paper.get('scale_lowest_pressure_diameter_cm'))} cm robot traversed "
            "at the lowest pressure, and that the two smaller robots finished at about 65 % of "
            "burst each.")
    done = [r for r in rows if r["completes"]]
    if len(done) >= 2:
        a, b = done[0], done[1]
        need, ours = b["diameter"] / a["diameter"], a["peak"] / b["peak"]
        text += (f" The burst strength is chosen ({params.robot.tensile_strength_mpa:g} MPa), but "
                 f"the ratio of two robots' burst fractions does not depend on it: equal "
                 f"fractions for {a['diameter']:g} and {b['diameter']:g} cm need a peak ratio of "
                 f"{need:.2f}, while our models give {ours:.2f}.")
        if not np.isclose(need, ours, rtol=0.05):
            text += (" The yields of the three robots are not given; a smaller robot with a "
                     f"{'higher' if ours < need else 'lower'} yield than Y ~ 1/D^2 would close "
                     "it.")
    return text


def _tail(v, paper) -> str:
    burst = v["inverted_tail_burst_revolutions"]
    bursts = (f"bursts after {burst:.2f} revolutions" if burst is not None
              else "does not burst within the path")
    low, high = v["rolled_tail_pressure_kpa"]
    flat = ("at near-constant pressure" if high - low <= FLAT_SHARE * (high + low) / 2
            else "with a pressure that still rises")
    return (f"- **Rolled tail.** The inverted-tail robot {bursts} (text: after "
            f"{format_value(paper.get('inverted_tail_burst_revolutions'))}); with the text's "
            f"mu_c of {format_value(paper.get('capstan_mu_mean'))} it would burst after "
            f"{v['inverted_tail_burst_revolutions_paper_mu']:.2f}. The rest of the gap rests on "
            f"the unstated diameter and burst strength. The rolled-tail robot reaches "
            f"{v['rolled_tail_max_revolutions']:.1f} revolutions {flat} ({low:.2f}-{high:.2f} "
            "kPa).")


def _compliance(v, paper) -> str:
    ratio = v["compliance_peak_pressure_ratio"]
    printed = paper.get("compliance_peak_pressure_ratio")
    side = "" if printed is None else (" below" if ratio < printed else " above")
    return (f"- **Compliance.** Rotating an orthotropic fabric from 0 to 45 deg and using eq. 2.9 "
            f"gives a peak ratio of {ratio:.1f},{side} the text's {format_value(printed)}. The "
            "text attributes part of the gain to bending that turns axial buckles into "
            "transverse ones; with every wall turned into a transverse buckle the ratio is the "
            "bound in that row's note. The fabric's shear stiffness is not measured; the "
            "figure's second panel shows how the ratio depends on it.")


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
    return "\n".join([_capstan(values, paper, params), _axial(values),
                      _scale(values, paper, params), _tail(values, paper),
                      _compliance(values, paper)])
