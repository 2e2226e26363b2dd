"""The ``arm-plant`` report's "where we differ" prose, generated from the metric values.

Each claim is chosen by a condition on the numbers it sits next to, so the
text cannot contradict them.
"""

from plants.arm.params import display_name, load_arms, short_name
from studies.report import load_dissertation_numbers

# Sec. 4.2.3 / 4.3.5: the arms' first modes lie in 1-5 Hz and a full step reaches
# its largest deflection in under half a second.
MODE_BAND_HZ = (1.0, 5.0)
TEXT_RISE_S = 0.5
# Sec. 4.3.3, Table 4.1: Robot 1's peak tip acceleration in closed loop.
TEXT_CLOSED_LOOP_ACCEL_MPS2 = 11.6
# A fitted curvature within this share of the stated one counts as met.
CURVATURE_TOLERANCE = 0.05
# Below this R^2 a straight line is a poor fit of the static map.
LINEAR_R2 = 0.95


def _join(items: list[str]) -> str:
    return items[0] if len(items) == 1 else ", ".join(items[:-1]) + " and " + items[-1]


def _curvature(values, arms) -> str:
    stated = load_dissertation_numbers("arm-plant")
    fitted, missed, free = [], [], []
    for name, arm in arms.items():
        key = f"{short_name(name)}_max_curvature_deg"
        bend = values.get(key)
        if bend is None:
            continue
        target = (stated.get(key) or {}).get("paper")
        if target is None:
            free.append(f"{display_name(name)} bends {bend:.0f} deg with the force factor "
                        f"{arm.muscle_force_factor:g} its arms file gives")
        elif abs(bend - target) <= CURVATURE_TOLERANCE * target:
            fitted.append(f"{display_name(name)} {bend:.0f} deg for the stated {target:g}")
        else:
            fitted.append(f"{display_name(name)} {bend:.0f} deg against the stated {target:g}")
            missed.append(name)
    text = ("- **Curvature.** The text does not give the muscles' force, so one parameter per "
            "arm, the share of the ideal McKibben force, is fitted to its stated curvature")
    text += f" ({_join(fitted)} here). " if fitted else ". "
    if missed:
        text += (f"The fit no longer holds for {_join([display_name(n) for n in missed])}: "
                 "refit it with `python -m plants.arm.calibration`. ")
    if free:
        text += (_join(free) + "; the dissertation states no curvature for "
                 + ("it" if len(free) == 1 else "them")
                 + " (fit one with `python -m plants.arm.calibration`). ")
    return text + ("Every other number below follows from the physical parameters in the arms "
                   "file.")


def _static_map(values, arms) -> str:
    lines = []
    for name, arm in arms.items():
        r2 = values.get(f"{short_name(name)}_static_map_linear_r2")
        if r2 is None:
            continue
        who = display_name(name)
        if r2 < LINEAR_R2 and arm.valve == "flow_pair":
            lines.append(
                f"- **Static map.** A straight line fits {who}'s steady deflection with R^2 = "
                f"{r2:.3f}: the map is flat at both ends and steep in the middle, the sigmoid of "
                "Fig. 4.8C. It comes from the valves: each muscle has an inlet and an exhaust "
                "flow valve (exhaust command 1 - u, exhaust to vacuum, Sec. 4.2.4), and the "
                "orifice flow balance holds the muscle at vacuum (flat, no pull) until the inlet "
                "out-flows the exhaust and at the supply pressure once the exhaust shuts. The "
                f"vacuum level ({arm.exhaust_pressure_kpa:g} kPa gauge) and the valves' linear "
                "opening over the active region are chosen; the text gives neither.")
        elif r2 < LINEAR_R2:
            lines.append(
                f"- **Static map.** A straight line fits {who}'s steady deflection with R^2 = "
                f"{r2:.3f}, although its pressure regulators (`valve: pressure`) are linear in "
                "the command.")
        else:
            lines.append(
                f"- **Static map.** A straight line fits {who}'s steady deflection with R^2 = "
                f"{r2:.3f}: nearly linear, not the sigmoid of Fig. 4.8C"
                + (" (its pressure regulators, `valve: pressure`, are linear in the command)."
                   if arm.valve == "pressure" else
                   "; the valve pair's flat ends do not show over this input range."))
    valves = {arm.valve for arm in arms.values()}
    if valves == {"flow_pair"}:
        lines.append(
            "- **Valves.** App. A's Robot 1 used pressure regulators (Festo VEAB), which would "
            "give a linear pressure; we keep the valve pair of the command convention "
            "(exhaust at 1 - u) for every arm here, and `valve: pressure` is the other option.")
    return "\n".join(lines)


def _modes(values, arms) -> str:
    low, high = MODE_BAND_HZ
    found = {name: values.get(f"{short_name(name)}_first_mode_hz") for name in arms}
    found = {name: hz for name, hz in found.items() if hz is not None}
    if not found:
        return ""
    listed = _join([f"{display_name(n)}'s {hz:.2f} Hz" for n, hz in found.items()])
    outside = [n for n, hz in found.items() if not low <= hz <= high]
    if not outside:
        verdict = (f"{'both' if len(found) == 2 else 'all'} within the {low:g}-{high:g} Hz the "
                   "text reports" if len(found) > 1 else
                   f"within the {low:g}-{high:g} Hz the text reports")
    else:
        verdict = (f"outside the {low:g}-{high:g} Hz the text reports for "
                   f"{_join([display_name(n) for n in outside])}")
    ratios = sorted({f"{arm.damping_ratio:g}" for arm in arms.values()})
    return (f"- **Modes.** First bending modes: {listed}, {verdict}. They come from the "
            "membrane bending stiffness, the masses and gravity with a chosen fabric stiffness "
            f"and a {_join(ratios)} damping ratio.")


def _speed(values, arms) -> str:
    rises = {n: values.get(f"{short_name(n)}_time_to_max_deflection_s") for n in arms}
    rises = {n: t for n, t in rises.items() if t is not None}
    if not rises:
        return ""
    slow = [n for n, t in rises.items() if t >= TEXT_RISE_S]
    listed = _join([f"{t:.2f} s ({display_name(n)})" for n, t in rises.items()])
    text = f"- **Speed.** A full open-loop step reaches its largest deflection in {listed}"
    if not slow:
        text += f", under the text's {TEXT_RISE_S:g} s."
    else:
        text += (f"; {_join([display_name(n) for n in slow])} "
                 f"{'is' if len(slow) == 1 else 'are'} slower than the text's {TEXT_RISE_S:g} s.")
    first = next(iter(arms))
    accel = values.get(f"{short_name(first)}_peak_tip_accel_mps2")
    if accel is not None:
        above = accel > TEXT_CLOSED_LOOP_ACCEL_MPS2
        text += (f" The step's peak tip acceleration as 60 Hz markers see it is {accel:.0f} "
                 f"m/s^2 for {display_name(first)}, "
                 + ("above" if above else "below")
                 + f" the text's {TEXT_CLOSED_LOOP_ACCEL_MPS2:g} m/s^2"
                 + (": an uncontrolled full step on a light arm. " if above else ". ")
                 + "That figure is closed-loop, so the two are not comparable.")
    return text


def differences(values: dict, params) -> str:
    """Markdown bullets: where the simulated arms differ from the dissertation, and why.

    Args:
        values: {metric key: value} of an ``arm-plant`` run.
        params: the run's ``studies.arm_plant.Params`` (for the arms).
    """
    arms = load_arms(params.arms, params.arms_file)
    parts = [_curvature(values, arms), _static_map(values, arms), _modes(values, arms),
             _speed(values, arms)]
    return "\n".join(p for p in parts if p)
