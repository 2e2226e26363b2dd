"""Report prose of ``srm``, generated from its metric values.

Each sentence that states an outcome is picked by a condition on the number
it describes, so the text cannot contradict the metrics beside it.
"""

import numpy as np

from plants.common.units import KPA, MM
from plants.vine.body import CalibratedTail, load_calibrated_tail
from plants.vine.srm import TorqueScaling
from studies.report import format_value, load_dissertation_numbers

NAME = "srm"
# Relative gap within which two torques count as explained by one pressure.
TORQUE_TOLERANCE = 0.10


def tail_source(tail: CalibratedTail) -> str:
    """Where the peg course's tail constants come from, as a phrase."""
    if tail == load_calibrated_tail():
        return f"the calibrated tail of plants/vine/tail.yaml, the {tail.source}"
    return "the tail set in the parameters"


def torque_section(scaled: TorqueScaling, max_pressure_kpa: float, spool_to_robot: float) -> str:
    """The torque and capacity table of robots scaled from the text's design."""
    rows = ["| robot diameter (mm) | reel torque (N m) | steering torque (N m) | "
            "spool length (m) |", "| --- | --- | --- | --- |"]
    for dia, tr, ts, length in zip(scaled.robot_diameter, scaled.reel_torque,
                                   scaled.steer_torque, scaled.spool_length):
        rows.append(f"| {dia / MM:g} | {tr:.3g} | {ts:.3g} | {length:.3g} |")
    return (f"At P_max = {max_pressure_kpa:g} kPa, with the spool {spool_to_robot:.2f} of the "
            "robot's diameter as in the text's design:\n\n" + "\n".join(rows))


def _spool(v, paper, d) -> str:
    length = v["spool_length_m_42mm"]
    bound = paper["spool_length_m_42mm"]
    verdict = (f"in line with its 'reel of up to {bound:g} m'" if length <= bound
               else f"more than its 'reel of up to {bound:g} m'")
    margin = 100 * (length / d.target_length_m - 1)
    return (f"- **Spool.** With the exact arc length of eq. 3.3 and the measured packing, the "
            f"text's {d.design_spool_diameter_mm:g} mm spool holds {length:.2f} m, {verdict}, "
            f"and {d.target_length_m:g} m needs {v['spool_diameter_mm_for_2p4m']:.1f} mm (text: "
            f"{format_value(paper['spool_diameter_mm_for_2p4m'])} mm, a "
            f"{'margin' if margin >= 0 else 'shortfall'} of about {abs(margin):.0f} % in "
            f"length). Eq. 3.4 as printed gives {v['spool_length_eq34_as_printed_m']:.0f} m for "
            "the same spool, which is why it is not used.")


def _torques(v, paper, d) -> str:
    gap = max(abs(v[k] / paper[k] - 1) for k in ("reel_torque_nm", "steer_torque_nm"))
    both = (f"so one pressure explains both of the text's specifications within {100 * gap:.0f} %"
            if gap <= TORQUE_TOLERANCE else
            f"so no single pressure explains both of the text's specifications (off by up to "
            f"{100 * gap:.0f} %)")
    exponent = v["reel_torque_scaling_exponent"]
    scaling = (f"The reel torque grows as r^{exponent:.2f}, more slowly than r^3, because F_I "
               "and F_fric do not scale." if exponent < 3 else
               f"The reel torque grows as r^{exponent:.2f}, at least as fast as r^3.")
    return (f"- **Torques.** P_max is not stated; at the chosen {d.max_operating_pressure_kpa:g} "
            f"kPa the reel and steering torques are {v['reel_torque_nm']:.3f} and "
            f"{v['steer_torque_nm']:.3f} N m (text: {format_value(paper['reel_torque_nm'])} and "
            f"{format_value(paper['steer_torque_nm'])}), {both}. {scaling}")


def _threshold(v, paper, d, c) -> str:
    forces = c.friction_force_mean_n + c.inversion_force_mean_n
    printed = paper["srm_advance_threshold_kpa"]
    diameter_mm = 2e3 * np.sqrt(2 * forces / (np.pi * printed * KPA))
    return (f"- **Advance threshold.** 2 (F_fric + F_I) / A with the {d.skin_diameter_mm:g} mm "
            f"skin gives {v['srm_advance_threshold_kpa']:.3f} kPa; the text predicts "
            f"{format_value(printed)} kPa, which the same forces give at a {diameter_mm:.1f} mm "
            "diameter, and measured 0.39 +/- 0.04 kPa. The force SDs alone spread the threshold "
            f"by {v['srm_advance_threshold_sd_kpa']:.3f} kPa (measured SD: "
            f"{format_value(paper['srm_advance_threshold_sd_kpa'])} kPa).")


def _pegs(v, params) -> str:
    base, srm = v["peg_pressure_ratio_base_630deg"], v["peg_pressure_ratio_srm_630deg"]
    pegs = params.peg_course.max_pegs
    angle = 90 + 180 * (pegs - 1)
    compare = ("The tip reel keeps the pressure nearly flat, as in Fig. 3.6" if srm < base
               else "Here the tip reel does not flatten the pressure, unlike Fig. 3.6")
    below = ("; it grows below its own advance threshold, so the SRM can hold while it unreels"
             if v["peg_srm_growth_below_advance_threshold"]
             else "; it needs more than its own advance threshold to grow, so the SRM would be "
                  "pulled along while it unreels")
    return (f"- **Peg course.** The Ch. 3 robots' yield and tail constants are not given; these "
            f"are {tail_source(params.tail)}. The base-reel "
            f"pressure grows by {base:.2f}x over {angle} deg ({pegs} pegs), the SRM's by "
            f"{srm:.2f}x. {compare}{below}. The base-reel growth is exp(mu_c theta) by "
            "construction; its size rests on C against the yield force.")


def _orientations(v, paper, params) -> str:
    w = params.workspace
    return (f"- **Orientation ranges.** With limits {w.model_limits_deg} deg, one obstacle and "
            f"the SRM's rigid distal segment as the shortest last link, the largest range is "
            f"{v['orientation_range_max_deg']:.0f} deg (text: about "
            f"{format_value(paper['orientation_range_max_deg'])}): our map takes the union of "
            "configurations that use the obstacle and those that do not; without the obstacle "
            f"it is at most {v['orientation_range_max_free_deg']:.0f} deg with the device "
            f"limits. At the targets chosen in the YAML (the figure's are not given) we find "
            f"{v['orientation_range_near_obstacle_deg']:.0f} deg near the obstacle (text: "
            f"{format_value(paper['orientation_range_near_obstacle_deg'])}), "
            f"{v['orientation_range_away_deg']:.0f} deg away from it (text: "
            f"{format_value(paper['orientation_range_away_deg'])}) and "
            f"{v['orientation_range_extent_deg']:.0f} deg near the extent (text: little).")


def _constant_curvature(v) -> str:
    free, held = v["constant_curvature_orientations_per_point"], \
        v["constant_curvature_max_orientations"]
    free_text = ("One orientation per point without obstacles, as in the text." if free == 1
                 else f"{free} orientations per point without obstacles, where the text has one.")
    held_text = (f"With the obstacle (the body held straight to it, then one arc) a point has up "
                 f"to {held} orientations; the heat map shows where." if held >= 2 else
                 "With the obstacle no point gains a second orientation, unlike the text.")
    return f"- **Constant curvature.** {free_text} {held_text}"


def differences(values: dict, params) -> str:
    """Where and why the ``srm`` numbers differ from the dissertation's.

    Args:
        values: {metric key: metric value} of an ``srm`` run.
        params: the run's ``studies.srm.Params``.
    """
    paper = {k: e.get("paper") for k, e in load_dissertation_numbers(NAME).items()}
    d, c = params.design, params.srm_contact
    return "\n".join([_spool(values, paper, d), _torques(values, paper, d),
                      _threshold(values, paper, d, c), _pegs(values, params),
                      _orientations(values, paper, params), _constant_curvature(values)])
