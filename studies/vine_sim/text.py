"""Report prose of ``vine-sim``: the travel note and replay links here, the "where
we differ" words in ``differences.md.j2``, each outcome chosen by a condition on
the number it sits beside."""

from plants.common.units import KPA
from plants.vine.experiments import SRM_THRESHOLD_CHUNK_S
from plants.vine.plant_params import VinePlantParams
from plants.vine.srm import SrmContact, SrmRegime
from studies.prose import render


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


def differences(values: dict, params) -> str:
    """Where the Drake robot departs from the closed forms, one bullet per experiment.

    Args:
        values: {metric key: metric value} of a ``vine-sim`` run.
        params: the run's ``studies.vine_sim.Params``.
    """
    return render("vine_sim/differences.md.j2", values=values, params=params,
                  eq39_threshold_kpa=_advance_threshold_kpa(params.srm_robot),
                  ramp_step_kpa=params.srm_threshold.ramp_kpa_per_s * SRM_THRESHOLD_CHUNK_S)
