"""The Koopman-LQR design of an arm from its training records."""

import dataclasses as dc

from controllers.koopman import from_arm_record, split_samples
from controllers.koopman_lqr import KoopmanLqrDesign, KoopmanLqrParams, design_koopman_lqr


def design_arm_controller(arm, records, params: KoopmanLqrParams,
                          rate_hz: float = 60.0) -> KoopmanLqrDesign:
    """Koopman-LQR from the first ``params.training_minutes`` of ``records``.

    Args:
        arm: the arm's parameters (its length anchors the tip's bowl).
        records: training records (``plants.arm.data.training_episodes``).
        params: the design parameters (``duty_range`` None: the arm's).
        rate_hz: the records' sampling rate, the controller's rate.

    Returns:
        The design, with the tip's reachable surface (``design.bowl``) fitted
        to the settled tips of every record.
    """
    if params.duty_range is None:
        params = dc.replace(params, duty_range=list(arm.duty_range))
    episodes = [from_arm_record(r, name=f"{arm.name}[{i}]") for i, r in enumerate(records)]
    samples = int(round(params.training_minutes * 60 * rate_hz))
    # A last piece needs a dozen samples beyond its delays to give snapshot pairs.
    return design_koopman_lqr(split_samples(episodes, samples, int(params.delays) + 12),
                              params, 1.0 / rate_hz, arm_length=arm.length,
                              bowl_episodes=episodes)


def design_arm_controllers(arm, records, params_list, rate_hz: float = 60.0) -> list:
    """``design_arm_controller`` for each parameter set, None where the data cannot give one.

    A set asking for more training minutes or delays than ``records`` hold
    raises ValueError in the design; a sweep over such sets keeps its other
    points, so that set's design is None here.

    Returns:
        One KoopmanLqrDesign or None per entry of ``params_list``, in order.
    """
    designs = []
    for params in params_list:
        try:
            designs.append(design_arm_controller(arm, records, params, rate_hz))
        except ValueError:
            designs.append(None)
    return designs
