"""Report prose of ``srm``: the torque table here, the "where we differ" words in
``differences.md.j2``, each outcome chosen by a condition on the number it states."""

import numpy as np

from plants.common.units import KPA, MM
from plants.vine.body import CalibratedTail, load_calibrated_tail
from plants.vine.srm import TorqueScaling
from studies.prose import render
from studies.report import format_value, load_dissertation_numbers

NAME = "srm"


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


def differences(values: dict, params) -> str:
    """Where and why the ``srm`` numbers differ from the dissertation's.

    Args:
        values: {metric key: metric value} of an ``srm`` run.
        params: the run's ``studies.srm.Params``.
    """
    paper = {k: e.get("paper") for k, e in load_dissertation_numbers(NAME).items()}
    # The skin diameter (mm) at which 2 (F_fric + F_I) / A equals the printed threshold.
    forces = params.srm_contact.friction_force_mean_n + params.srm_contact.inversion_force_mean_n
    threshold_diameter_mm = 2e3 * np.sqrt(
        2 * forces / (np.pi * paper["srm_advance_threshold_kpa"] * KPA))
    return render("srm/differences.md.j2", values=values, params=params, paper=paper,
                  format_value=format_value, tail_source=tail_source(params.tail),
                  threshold_diameter_mm=threshold_diameter_mm)
