"""Report prose of ``vine-sim``, generated from its metric values.

Every sentence that states an outcome is chosen by a condition on the number
it sits beside, so the text cannot contradict the metrics it describes.
"""

from plants.common.units import KPA
from plants.vine.plant_params import VinePlantParams
from plants.vine.srm import SrmContact, SrmRegime

# Tip-pose agreement (mm) and onset / threshold agreement (%) called "close".
CLOSE_TIP_MM = 10.0
CLOSE_PCT = 5.0


def _advance_threshold_kpa(robot: VinePlantParams) -> float:
    contact = SrmContact(robot.srm.friction_force_n, robot.srm.inversion_force_n)
    return contact.advance_pressure(robot.area) / KPA


def srm_travel_note(travel_cm: float, pressure_kpa: float, robot: VinePlantParams) -> str:
    """Note on the SRM's travel with the reel locked at ``pressure_kpa``, against eq. 3.9."""
    contact = SrmContact(robot.srm.friction_force_n, robot.srm.inversion_force_n)
    advances = contact.regime(pressure_kpa * KPA, robot.area) is SrmRegime.ADVANCES
    moved = travel_cm > 0.1
    threshold = f"eq. 3.9 threshold {_advance_threshold_kpa(robot):.3f} kPa at {pressure_kpa:g} kPa"
    if advances and moved:
        return f"pulled toward the tip, as eq. 3.9 predicts ({threshold})"
    if advances:
        return f"did not move although eq. 3.9 predicts it is pulled to the tip ({threshold})"
    if moved:
        return f"moved although eq. 3.9 predicts it holds ({threshold})"
    return f"held, as eq. 3.9 predicts ({threshold})"


def replay_section(pegs: int, svg: str) -> str:
    """Links to the Meshcat replay and the Drake diagram."""
    return (f"- Meshcat replay of the SRM robot on {pegs} pegs: "
            "[peg_course_replay.html](peg_course_replay.html) (self-contained page; the blue "
            "line is the course the body was laid along).\n"
            f"- Drake system diagram: {svg}; Graphviz source [diagram.dot](diagram.dot).")


def _onset(v) -> str:
    error = v["growth_onset_error_pct_max"]
    if error <= CLOSE_PCT:
        return (f"- **Growth onset.** The Drake robot starts to grow within {error:.1f} % of "
                "eq. 2.2 with the capstan tail at every wrap tested, as its growth law is built "
                "from the same equation.")
    return (f"- **Growth onset.** The Drake robot's onset departs from eq. 2.2 with the capstan "
            f"tail by up to {error:.1f} %: the tail wraps the simulated body differently from "
            "the laid path the closed form assumes.")


def _transverse(v, params) -> str:
    t = params.transverse
    cases = len(t.free_length_cm) * len(t.incidence_deg)
    plain, corrected = v["transverse_agreement"], v["transverse_agreement_thrust_corrected"]
    text = (f"- **Transverse buckling.** At {t.pressure_kpa:g} kPa the simulation agrees with "
            f"eq. 2.6 in {plain} of {cases} grid cases")
    if plain == cases:
        return text + "."
    if corrected > plain:
        return (text + f"; balancing eq. 2.5 with the net eversion thrust (P - Y) A - C instead "
                f"of P A raises that to {corrected}, so most of the difference is the thrust "
                "eq. 2.6 assumes.")
    if corrected == plain:
        return text + "; re-balancing eq. 2.5 for the net thrust does not change the count."
    return (text + f"; re-balancing eq. 2.5 for the net thrust lowers it to {corrected}, so the "
            "thrust is not what separates them.")


def _pegs(v) -> str:
    base, srm = v["peg_pressure_ratio_base_630deg_sim"], v["peg_pressure_ratio_srm_630deg_sim"]
    r2, spread = v["peg_base_exp_fit_r2"], v["peg_srm_spread_pct"]
    shape = ("ln(P - Y) is linear in the path angle" if r2 >= 0.95
             else "ln(P - Y) is not a clean line in the path angle")
    text = (f"- **Peg course.** With a base reel the simulated growth pressure rises "
            f"{base:.2f}x over the course ({shape}, R^2 = {r2:.3f}); with the SRM it rises "
            f"{srm:.2f}x (spread {spread:.1f} %).")
    if srm < base:
        return text + " The tip reel keeps the tail off the bends, as in Fig. 3.6."
    return text + " Here the tip reel does not lower the pressure's growth, unlike Fig. 3.6."


def _threshold(v, params) -> str:
    sim = v["srm_threshold_sim_kpa"]
    closed = _advance_threshold_kpa(params.srm_robot)
    gap = 100 * (sim / closed - 1)
    if abs(gap) <= CLOSE_PCT:
        agreement = f"within {abs(gap):.1f} % of eq. 3.9's {closed:.3f} kPa"
    else:
        agreement = (f"{abs(gap):.1f} % {'above' if gap > 0 else 'below'} eq. 3.9's "
                     f"{closed:.3f} kPa")
    return (f"- **SRM advance.** With the reel locked the simulated SRM starts to move at "
            f"{sim:.3f} kPa, {agreement}.")


def _retraction(v) -> str:
    srm_full, base_buckles = v["retraction_srm_full_length"], v["retraction_base_reel_buckles"]
    straight = 100 * v["retraction_straight_base_share"]
    srm = ("the SRM at the tip retracts the whole body" if srm_full
           else "the SRM at the tip does not retract the whole body")
    base = ("a base reel buckles the bent body" if base_buckles
            else "a base reel retracts the bent body without a buckle")
    agrees = srm_full and base_buckles
    verdict = ("as the text argues for a tip reel (Sec. 3.4.1)" if agrees
               else "which is not the text's finding for a tip reel (Sec. 3.4.1)")
    return (f"- **Retraction.** In Drake {srm}, while {base}, {verdict}. On a straight body of "
            f"the same length the base reel retracts {straight:.0f} %.")


def _poses(v) -> str:
    prp, anchored = v["prp_tip_error_mm_max"], v["anchored_tip_error_mm"]
    worst = max(prp, anchored)
    verb = "match" if worst <= CLOSE_TIP_MM else "differ from"
    return (f"- **Kinematics.** Simulated tip poses {verb} eq. 3.10 by up to {prp:.1f} mm and "
            f"eq. 3.11 with one obstacle by {anchored:.1f} mm.")


def differences(values: dict, params) -> str:
    """Where the Drake robot departs from the closed forms, one bullet per experiment.

    Args:
        values: {metric key: metric value} of a ``vine-sim`` run.
        params: the run's ``studies.vine_sim.Params``.
    """
    return "\n".join([_onset(values), _transverse(values, params), _pegs(values),
                      _threshold(values, params), _retraction(values), _poses(values)])
