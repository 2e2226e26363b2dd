"""One intubation attempt in Drake: placement, eversion by a hand pump, outcome.

``run_attempt(specimen, device, provider, condition, seed)`` places the
device as the provider does (with the provider's placement scatter), grows
its everting bodies through the deformable-proxy airway (``AddAirway``) in a
``plants.vine`` simulation fed by the hand pump, and reads the outcome off
the final mechanical state:

* ``success``: the intubating body fully everted with its tip in the trachea;
* ``esophageal``: its tip ended in the esophagus;
* ``epiglottis_folded``: the epiglottis ended folded down over the inlet;
* ``stuck_pressure_limit``: growth stalled with the pump at its limit;
* ``wrong_depth``: fully everted, but somewhere other than the trachea (or,
  design 2, the assembly stopped out of contact with the vallecula's fold);
* ``timeout``: still growing when the stage's time ran out.

Those are the clinical outcomes (``OUTCOMES``). Two more categories
(``UNSCORED``) are no verdict on the device and are left out of every
success rate: ``solver_failed``, the simulation diverged or its solver
failed (the row keeps the simulated time and the cause, ``solver_error``);
and ``not_attempted``, a configuration that cannot be placed
(``not_attempted``, the cause in ``placement_error``). Rates divide by the
attempts placed and simulated to a clinical outcome; the two categories are
counted apart, as fractions of all attempts.

Design 1 runs two stages: the primary body, then the secondary, which
branches from the primary body (now static, a row of spheres) with the
tissue as the primary left it. Design 2's introducer and assembly are rigid
bodies in the airway plant pushed by the provider's force-limited hand
(``seat_design2_tools``): the introducer down the posterior wall to its
stop, then the assembly along its track, wedging the tongue base forward,
into the vallecula, where pressing the glossoepiglottic fold lifts the
epiglottis (or, arriving behind the flap, folds it down). Where the
introducer seated, whether the assembly ended on the fold and the flap's
tilt are read off that simulation; the tongue keeps its preload and
stiffness throughout. Then the bi-stable element's snap carries the
sheath's exit (a ball of the sheath's width, ``AddDesign2Exit``) from the
assembly down the posterior wall past the flap to below its hinge; a flap
still leaning on the wall stops it or is pushed down by it. The sheath grows
in Drake from wherever the exit got to, past the seated tools and the tissue
as they were left; whether it gets into the trachea is read off that growth.

Time to intubate (Sec. 5.2.6: from entering the airway to the final forward
motion of the tube) = the provider's handling time + simulated growth time
(+ the simulated pushes of the tools for design 2) + the condition's extra
time.
"""

import dataclasses as dc
import os
import time

import numpy as np
from pydrake.common.yaml import yaml_load_typed
from pydrake.geometry import CollisionFilterDeclaration, GeometrySet
from pydrake.systems.primitives import ConstantVectorSource

from airway.device import Device, check_reach, vine_params
from airway.geometry import AirwayGeometry, airway_geometry, epiglottis_hinge_stiffness
from airway.plant import (
    AddAirway,
    AddDesign2Exit,
    AddDesign2Tools,
    ExitPath,
    HandDrive,
    airway_adder,
)
from airway.tissue import Specimen, Spread, tissue_at_attempt, validate_specimen
from plants.common.units import CM, KPA
from plants.vine.path import PathSection, PathSpec
from plants.vine.plant_params import Scenario
from plants.vine.simulation import VineSimulation, VineSimulationError

PARAMS_DIR = os.path.join(os.path.dirname(__file__), "params")
# The clinical outcomes: what the failure-mode tables and the rates count.
OUTCOMES = ("success", "esophageal", "epiglottis_folded", "stuck_pressure_limit",
            "wrong_depth", "timeout")
# Attempts without a clinical outcome: counted apart, never in a rate.
UNSCORED = ("solver_failed", "not_attempted")
CATEGORIES = OUTCOMES + UNSCORED
_ATM = 101.325e3
_CHUNK = 0.01  # s between pump updates, topology updates and checks (longest)
_STALL_SPEED = 0.005  # m/s
_STALL_S = 1.0
_STAGE_TIMEOUT_S = 12.0
_TOOL_CHUNK = 0.02  # s between the hand's checks of its tool
_TOOL_STILL = 0.002  # m/s: slower than this, the hand feels its tool stop
_TOOL_STILL_S = 0.1
_TOOL_PHASE_S = 3.0  # s: the longest push of one tool
_EXIT_REACH = 0.003  # m: the snap's exit this close to its end has arrived
_TOOL_FULL_PUSH = 0.95  # of the hand's cap: a push this hard that moves nothing has met a stop


@dc.dataclass
class Provider:
    """Placement scatter and handling times of one skill level (providers.yaml).

    ``force_limit_n``, ``aim_sd_deg`` and ``hand_speed_cm_per_s`` are the
    hand that pushes design 2's tools in Drake (``airway.plant.HandDrive``);
    ``push_fraction`` and ``assembly_s`` serve the surrogate only.
    """

    depth_sd_cm: float = 0.3
    angle_sd_deg: float = 4.0
    seat_sd_cm: float = 0.3
    push_fraction: float = 1.0
    force_limit_n: float = 20.0
    aim_sd_deg: float = 4.0
    hand_speed_cm_per_s: Spread = dc.field(default_factory=lambda: Spread(median=3.0))
    handling_s: Spread = dc.field(default_factory=Spread)
    assembly_s: Spread = dc.field(default_factory=Spread)


@dc.dataclass
class Condition:
    """Clean or soiled airway (Sec. 5.2.6)."""

    friction_factor: float = 1.0
    neck_mobility_factor: float = 1.0
    extra_time_s: float = 0.0


@dc.dataclass
class ProviderSet:
    providers: dict[str, Provider] = dc.field(default_factory=dict)
    conditions: dict[str, Condition] = dc.field(default_factory=dict)


def load_providers(path: str | None = None) -> ProviderSet:
    path = path or os.path.join(PARAMS_DIR, "providers.yaml")
    return yaml_load_typed(schema=ProviderSet, filename=path)


def provider(name: str, path: str | None = None) -> Provider:
    sets = load_providers(path)
    if name not in sets.providers:
        raise ValueError(f"provider must be one of {sorted(sets.providers)}, got {name!r}")
    return sets.providers[name]


def condition(name: str, path: str | None = None) -> Condition:
    sets = load_providers(path)
    if name not in sets.conditions:
        raise ValueError(f"condition must be one of {sorted(sets.conditions)}, got {name!r}")
    return sets.conditions[name]


@dc.dataclass
class Placement:
    """Where the provider put the device (design 1: mouthpiece; design 2: introducer)."""

    depth_error_cm: float = 0.0
    angle_error_deg: float = 0.0
    seat_error_cm: float = 0.0
    push_fraction: float = 1.0
    handling_s: float = 0.0
    assembly_s: float = 0.0
    aim_error_deg: float = 0.0
    hand_speed_cm_per_s: float = 3.0


def sample_placement(rng: np.random.Generator, who: Provider) -> Placement:
    return Placement(
        depth_error_cm=float(rng.normal(0.0, who.depth_sd_cm)),
        angle_error_deg=float(rng.normal(0.0, who.angle_sd_deg)),
        seat_error_cm=float(rng.normal(0.0, who.seat_sd_cm)),
        push_fraction=who.push_fraction,
        handling_s=float(who.handling_s.median * np.exp(who.handling_s.log_sd
                                                        * rng.standard_normal())),
        assembly_s=float(who.assembly_s.median * np.exp(who.assembly_s.log_sd
                                                        * rng.standard_normal())),
        # Drawn after the others, so design 1's draws stay as they were.
        aim_error_deg=float(rng.normal(0.0, who.aim_sd_deg)),
        hand_speed_cm_per_s=float(who.hand_speed_cm_per_s.median * np.exp(
            who.hand_speed_cm_per_s.log_sd * rng.standard_normal())))


@dc.dataclass
class Outcome:
    """What one attempt gave.

    ``failure_mode`` is one of ``CATEGORIES``. A ``solver_failed`` attempt
    keeps the simulated growth time reached (s) in ``solver_error_time_s``
    and the simulation's message in ``solver_error``; a ``not_attempted``
    one the reason in ``placement_error``; both are "" otherwise.
    """

    success: bool
    failure_mode: str
    time_to_intubate_s: float
    growth_time_s: float
    peak_pressure_kpa: float
    peak_tissue_force_n: float
    epiglottis_tilt_deg: float
    tip_depth_cm: float
    tip_anterior_cm: float
    wall_s: float
    branch_offset_cm: float = float("nan")
    solver_error: str = ""
    solver_error_time_s: float = float("nan")
    placement_error: str = ""
    # Design 2 in Drake: the introducer's seat, the epiglottis' lift (rest tilt
    # minus tilt; negative when the assembly pushed it down) and the largest
    # contact force on the tools, beside the closed-form estimates.
    design2_seat_depth_cm: float = float("nan")
    design2_lift_deg: float = float("nan")
    design2_seat_estimate_cm: float = float("nan")
    design2_lift_estimate_deg: float = float("nan")
    design2_tool_force_n: float = float("nan")

    @property
    def scored(self) -> bool:
        """Whether the attempt ended in a clinical outcome (one of ``OUTCOMES``)."""
        return self.failure_mode in OUTCOMES

    def row(self) -> dict:
        return dc.asdict(self)


@dc.dataclass
class StageResult:
    sim: VineSimulation
    full: bool
    stalled: bool
    timed_out: bool
    time_s: float
    peak_pressure: float
    peak_force: float


def _pump_stage(sim: VineSimulation, body_length: float, area: float, pump,
                stages=None) -> StageResult:
    """Grows ``sim``'s body on the hand pump until full, stalled at the limit, or timed out."""
    if stages is not None:
        stages.append(sim)
    if sim.visualizer is not None:
        sim.visualizer.StartRecording()
        try:
            return _pump(sim, body_length, area, pump)
        finally:
            sim.visualizer.StopRecording()
            sim.visualizer.PublishRecording()
    return _pump(sim, body_length, area, pump)


def _pump(sim: VineSimulation, body_length: float, area: float, pump) -> StageResult:
    """The hand pump's air balance, integrated between simulation chunks.

    dP/dt = (Q - A v) (P_atm + P) / V (isothermal, V = dead volume + A L),
    capped at the pump's limit. A chunk ends early when the tip segment is
    about to fill, so a full segment hands over to the next without idling.
    The body has stalled when, with the pump at its limit for ``_STALL_S``,
    it grew less than ``_STALL_SPEED`` times that long.
    """
    limit = pump.limit_kpa * KPA
    flow = pump.flow_cm3_per_s * 1e-6
    pressure, peak_force, peak_pressure, speed = 0.0, 0.0, 0.0, 0.0
    length = sim.length()
    # The stall window: when the pump reached its limit, and the length then. A
    # body pressing on tissue jitters by a millimetre per chunk, so the stall is
    # judged on its net growth over the window, not on a chunk's speed.
    limit_since, length_then = None, length
    seg = sim.params.segment_length
    step = sim.params.time_step_ms * 1e-3
    t0 = sim.context.get_time()
    plant, ctx = sim.plant, sim.plant_context
    port = plant.get_contact_results_output_port()
    while True:
        left = seg - sim.grow_lengths()[sim.tip]
        dt = _CHUNK
        if speed > 1e-3:
            dt = float(np.clip(step * np.ceil(left / speed / step - 1e-9), step, _CHUNK))
        sim.set_pressure(pressure / KPA)
        sim.advance(dt)
        new_length = sim.length()
        speed = max((new_length - length) / dt, 0.0)
        length = new_length
        volume = pump.dead_volume_cm3 * 1e-6 + area * length
        pressure += (flow - area * speed) * (_ATM + pressure) / volume * dt
        pressure = float(np.clip(pressure, 0.0, limit))
        peak_pressure = max(peak_pressure, pressure)
        results = port.Eval(ctx)
        force = sum(np.linalg.norm(results.point_pair_contact_info(i).contact_force())
                    for i in range(results.num_point_pair_contacts()))
        peak_force = max(peak_force, force)
        elapsed = sim.context.get_time() - t0
        if length >= body_length - 0.3 * seg:
            return StageResult(sim, True, False, False, elapsed, peak_pressure, peak_force)
        if pressure < limit - 0.2 * KPA:
            limit_since = None
        elif limit_since is None:
            limit_since, length_then = elapsed, length
        elif elapsed - limit_since >= _STALL_S:
            if length - length_then < _STALL_SPEED * (elapsed - limit_since):
                return StageResult(sim, False, True, False, elapsed, peak_pressure, peak_force)
            limit_since, length_then = elapsed, length
        if elapsed >= _STAGE_TIMEOUT_S:
            return StageResult(sim, False, False, True, elapsed, peak_pressure, peak_force)


def _path(body) -> PathSpec:
    return PathSpec(name="preformed", sections=[
        PathSection(length_cm=body.straight_cm, turn_deg=body.turn_deg,
                    turn_radius_cm=body.turn_radius_cm),
        PathSection(length_cm=max(body.length_cm - body.straight_cm, 1.0))])


def _grown_points(sim: VineSimulation) -> np.ndarray:
    """Points (m) every half radius along the grown body, for a later stage's static body."""
    points = np.vstack([[sim.scenario.base_x_cm * CM, sim.scenario.base_y_cm * CM],
                        sim.segment_positions()])
    out = []
    for p0, p1 in zip(points[:-1], points[1:]):
        count = max(int(np.ceil(np.linalg.norm(p1 - p0) / (0.5 * sim.params.radius))), 1)
        out.extend(p0 + f * (p1 - p0) for f in np.arange(count) / count)
    out.append(points[-1])
    return np.array(out)


def _tissue_state(sim: VineSimulation) -> dict:
    return sim.robot.extras.positions(sim.plant, sim.plant_context)


def _set_tissue(sim: VineSimulation, state: dict) -> None:
    sim.robot.extras.set_positions(sim.plant, sim.plant_context, state)


def _classify(stage: StageResult, g: AirwayGeometry) -> tuple[str, dict]:
    sim = stage.sim
    airway = sim.robot.extras
    x, y, _ = sim.tip_pose()
    a, b = g.local(np.array([x, y]))
    shift = airway.larynx_shift(sim.plant, sim.plant_context)
    tilt = airway.epiglottis_tilt(sim.plant, sim.plant_context)
    divider = g.esophagus_open + shift + g.party_wall / 2
    info = {"tilt": tilt, "a": a, "b": b}
    if stage.full and a > g.a_cords and b > divider:
        return "success", info
    if tilt > g.epiglottis_fold:
        return "epiglottis_folded", info
    if a > g.a_arytenoid and b < divider:
        return "esophageal", info
    if stage.stalled:
        return "stuck_pressure_limit", info
    if stage.timed_out:
        return "timeout", info
    return "wrong_depth", info


def _outcome(mode, info, time_s, growth_s, peak_p, peak_f, wall0, branch_offset=np.nan,
             **design2):
    return Outcome(**design2, success=mode == "success", failure_mode=mode,
                   time_to_intubate_s=float(time_s), growth_time_s=float(growth_s),
                   peak_pressure_kpa=float(peak_p / KPA), peak_tissue_force_n=float(peak_f),
                   epiglottis_tilt_deg=float(np.rad2deg(info.get("tilt", np.nan))),
                   tip_depth_cm=float(info.get("a", np.nan) / CM),
                   tip_anterior_cm=float(info.get("b", np.nan) / CM),
                   wall_s=time.perf_counter() - wall0, branch_offset_cm=float(branch_offset))


def _solver_failed(err: VineSimulationError, sim: VineSimulation, extra: float,
                   before_s: float, peak_p: float, peak_f: float, wall0: float,
                   info=None) -> Outcome:
    """The ``solver_failed`` outcome of a stage whose simulation raised ``err``.

    Args:
        sim: the failing stage's simulation (its clock gives the time reached).
        extra: handling and condition time (s).
        before_s: growth time of the stages before it (s).
        peak_p, peak_f: peak pressure (Pa) and tissue force (N) of those stages.
        info: what is known of the state (``_classify``'s keys), if anything.
    """
    reached = before_s + sim.context.get_time()
    out = _outcome("solver_failed", info or {}, extra + reached, reached, peak_p, peak_f, wall0)
    return dc.replace(out, solver_error=str(err), solver_error_time_s=float(reached))


def not_attempted(device: Device, specimen: Specimen) -> Outcome | None:
    """The ``not_attempted`` outcome when ``device`` cannot be placed in ``specimen``, else None.

    A design-1 size whose branch would lie beyond the primary body's material
    (``check_reach``) is a configuration that cannot be built, not an attempt
    that failed; a size far off the ITG is attempted (and fails in the mechanics).
    """
    try:
        check_reach(device, specimen.anatomy.itg_cm)
    except ValueError as err:
        nan = float("nan")
        return Outcome(success=False, failure_mode="not_attempted", time_to_intubate_s=nan,
                       growth_time_s=nan, peak_pressure_kpa=nan, peak_tissue_force_n=nan,
                       epiglottis_tilt_deg=nan, tip_depth_cm=nan, tip_anterior_cm=nan,
                       wall_s=0.0, placement_error=str(err))
    return None


def prepare_attempt(specimen: Specimen, who: Provider, where: Condition, seed):
    """(placement, tissue, geometry) of an attempt: the draws, the tissue's history
    and condition; shared by ``run_attempt`` and the surrogate so both meet the same."""
    validate_specimen(specimen)
    placement = sample_placement(np.random.default_rng(seed), who)
    tissue = tissue_at_attempt(specimen)
    tissue = dc.replace(tissue, friction=min(tissue.friction * where.friction_factor, 1.0),
                        neck_mobility=tissue.neck_mobility * where.neck_mobility_factor)
    return placement, tissue, airway_geometry(specimen.anatomy, tissue)


def aim_camera(meshcat, g: AirwayGeometry) -> None:
    """Points ``meshcat``'s camera at the airway: its sagittal plane face on, superior up.

    The view is centred between the incisors (the world origin), the glottis
    and the lower end of the modelled trachea, from the subject's side (+z).
    """
    ends = np.array([[0.0, 0.0], g.point(g.a_glottis, 0.0),
                     g.point(g.a_glottis + g.lower_length, 0.0)])
    target = np.append(ends.mean(axis=0), 0.0)
    # A little below the plane's normal, so the camera's up (toward +z) turns superior (+y).
    meshcat.SetCameraPose(camera_in_world=target + np.array([0.0, -0.02, 0.3]),
                          target_in_world=target)


def run_attempt(specimen: Specimen, device: Device, who: Provider, where: Condition,
                seed: int | np.random.SeedSequence, meshcat=None, stages=None) -> Outcome:
    """One first pass of ``device`` by ``who`` on ``specimen`` in ``where``.

    ``seed`` (an int or a SeedSequence) drives the placement scatter only; the
    outcome follows from the mechanics, so the same seed gives the same
    outcome. ``meshcat`` records the intubating stage, with the camera on the
    airway (publish it with ``meshcat.StaticHtml()``); ``stages``, a list, receives each stage's
    ``VineSimulation`` for drawing.
    """
    wall0 = time.perf_counter()
    placement, tissue, g = prepare_attempt(specimen, who, where, seed)
    if meshcat is not None:
        aim_camera(meshcat, g)
    anatomy = specimen.anatomy
    extra = placement.handling_s + where.extra_time_s
    if device.design == "design1":
        check_reach(device, anatomy.itg_cm)
        return _design1(specimen, device, tissue, g, placement, extra, wall0, meshcat, stages)
    return _design2(specimen, device, tissue, g, placement, extra, wall0, meshcat, stages, who)


def _design1(specimen, device, tissue, g, placement, extra, wall0, meshcat, stages) -> Outcome:
    d = device.params
    devices = device.devices
    primary = vine_params(d.primary, devices, tissue.friction)
    base_x = d.mouthpiece_exit_cm + placement.depth_error_cm
    scenario = Scenario(base_x_cm=base_x, base_y_cm=0.0,
                        base_heading_deg=placement.angle_error_deg,
                        preformed_path=_path(d.primary), clamped_bends=1)
    adder = airway_adder(g, specimen.anatomy, tissue)
    sim = VineSimulation(primary, scenario, add_bodies=adder, chunk_s=_CHUNK)
    area_p = primary.area
    try:
        stage1 = _pump_stage(sim, d.primary.length_cm * CM, area_p, devices.pump, stages)
    except VineSimulationError as err:
        return _solver_failed(err, sim, extra, 0.0, 0.0, 0.0, wall0)
    if not stage1.full:  # the primary never reached the esophagus
        mode, info = _classify(stage1, g)
        return _outcome(mode, info, extra + stage1.time_s, stage1.time_s,
                        stage1.peak_pressure, stage1.peak_force, wall0)
    # The branch point on the grown primary body: a fixed length of body past the mouthpiece
    # exit, so a mouthpiece seated deeper or shallower carries the branch with it.
    arc = device.branch_arc - d.mouthpiece_exit_cm * CM
    points = np.vstack([[base_x * CM, 0.0], sim.segment_positions()])
    steps = np.linalg.norm(np.diff(points, axis=0), axis=1)
    s = np.concatenate([[0.0], np.cumsum(steps)])
    i = int(np.clip(np.searchsorted(s, arc) - 1, 0, len(steps) - 1))
    frac = np.clip((arc - s[i]) / max(steps[i], 1e-9), 0.0, 1.0)
    point = points[i] + frac * (points[i + 1] - points[i])
    heading = float(np.arctan2(*(points[i + 1] - points[i])[::-1]))
    anterior = np.array([np.sin(heading), -np.cos(heading)])
    secondary = vine_params(d.secondary, devices, tissue.friction)
    base = point + anterior * (primary.radius + secondary.radius + 0.1 * CM)
    a_branch = g.local(point)[0]
    state = _tissue_state(sim)
    scenario2 = Scenario(base_x_cm=base[0] / CM, base_y_cm=base[1] / CM,
                         base_heading_deg=float(np.rad2deg(heading) - d.branch_angle_deg),
                         preformed_path=_path(d.secondary))
    placed = (_grown_points(sim), primary.radius)
    sim2 = VineSimulation(secondary, scenario2, chunk_s=_CHUNK, meshcat=meshcat,
                          add_bodies=airway_adder(g, specimen.anatomy, tissue, placed))
    _set_tissue(sim2, state)
    try:
        stage2 = _pump_stage(sim2, d.secondary.length_cm * CM, secondary.area, devices.pump,
                             stages)
    except VineSimulationError as err:
        return _solver_failed(err, sim2, extra, stage1.time_s, stage1.peak_pressure,
                              stage1.peak_force, wall0)
    mode, info = _classify(stage2, g)
    growth = stage1.time_s + stage2.time_s
    return _outcome(mode, info, extra + growth, growth,
                    max(stage1.peak_pressure, stage2.peak_pressure),
                    max(stage1.peak_force, stage2.peak_force), wall0,
                    branch_offset=(a_branch - g.a_glottis) / CM)


def assembly_travel(g: AirwayGeometry, d, placement: Placement) -> tuple[bool, float]:
    """Design 2's closed-form estimate: (vallecula within the throw, seat depth m).

    Not a decision rule (Drake seats the tools, ``seat_design2_tools``); the
    surrogate uses it, and the attempt's row prints it beside Drake's seat.
    The introducer's tip at its stop ``introducer_seat_cm`` (give or take the
    provider's seating error); the assembly then travels from there to the
    vallecula at the epiglottis hinge.
    """
    seat = (d.introducer_seat_cm + placement.seat_error_cm) * CM
    lo, hi = np.asarray(d.throw_cm) * CM
    return bool(lo <= g.a_hinge - seat <= hi), float(seat)


def epiglottis_lift(g: AirwayGeometry, specimen: Specimen, tissue, device: Device,
                    push_fraction: float) -> float:
    """Design 2's closed-form estimate of the epiglottis' tilt (rad) with the assembly seated.

    Not a decision rule (Drake reads the flap's joint); the surrogate uses it,
    and the attempt's row prints it beside Drake's lift. The assembly presses
    the glossoepiglottic fold with up to its push limit: about the hinge a
    moment F l against the hinge's stiffness 3 E I / L, the tilt no lower than
    upright.
    """
    d = device.params
    k = epiglottis_hinge_stiffness(specimen.anatomy, tissue)
    moment = d.push_limit_n * push_fraction * d.lift_lever_cm * CM
    return float(max(g.epiglottis_rest - moment / k, 0.0))


@dc.dataclass
class ToolSeat:
    """What design 2's tools did in Drake (``seat_design2_tools``), SI units.

    Attributes:
        seat_depth: the introducer's tip depth below the oral axis when it stopped.
        reached: whether the assembly ended touching the glossoepiglottic fold.
        tilt: the epiglottis' posterior tilt when the assembly stopped.
        time_s: simulated time of both pushes.
        peak_force: largest total contact force on the tools.
        tissue: the tissue joints' positions after the snap, for the sheath stage.
        tips: world (x, y) of the introducer's and the assembly's tips.
        exit_ab: (a, b) of the sheath's exit after the snap carried it.
        exit_reached: whether it got to where the sheath leaves it (within
            ``_EXIT_REACH``), past the flap.
        exit_tilt: the flap's tilt after the snap (the exit may push it).
    """

    seat_depth: float
    reached: bool
    tilt: float
    time_s: float
    peak_force: float
    tissue: dict
    tips: np.ndarray
    exit_ab: np.ndarray
    exit_reached: bool
    exit_tilt: float


@dc.dataclass
class ToolStage:
    """Design 2's seating, kept for drawing: its plant and context (alive with its simulator)."""

    plant: object
    plant_context: object
    simulator: object


def seat_design2_tools(g: AirwayGeometry, specimen: Specimen, tissue, device: Device,
                       who: Provider, placement: Placement, stages=None) -> ToolSeat:
    """Pushes design 2's introducer, then its assembly, by the provider's hand in Drake.

    The airway (``AddAirway`` with the glossoepiglottic fold) and the tools
    (``AddDesign2Tools``) in one discrete plant; a ``HandDrive`` pushes the
    introducer down the PPW until it stops (at its stop, or where tissue holds
    it), then, the introducer held, the assembly down its track from the
    oral axis (``Design2.track_b_cm``), wedging the tongue base forward, until
    it stops. Each push ends when its tool has moved less than
    ``_TOOL_STILL`` m/s for ``_TOOL_STILL_S`` at the end of its travel or
    under the hand's full push (the hand feels the stop), or after
    ``_TOOL_PHASE_S``.
    ``stages``, a list, receives a ``ToolStage`` of the seated tools.
    """
    from pydrake.multibody.plant import AddMultibodyPlant, MultibodyPlantConfig
    from pydrake.systems.analysis import Simulator
    from pydrake.systems.framework import DiagramBuilder

    d = device.params
    builder = DiagramBuilder()
    plant, scene_graph = AddMultibodyPlant(MultibodyPlantConfig(
        time_step=device.devices.tools_time_step_ms * 1e-3,
        discrete_contact_approximation="lagged"), builder)
    stop = max((d.introducer_seat_cm + placement.seat_error_cm) * CM, 0.0)
    tools = AddDesign2Tools(plant, g, tissue, d.tool_radius_cm * CM, d.tool_mass_g * 1e-3,
                            stop, stop + d.throw_cm[1] * CM, d.track_stiffness_n_per_m)
    exit_radius = d.sheath.diameter_cm / 2 * CM
    exit_ = AddDesign2Exit(plant, g, tissue, exit_radius, d.tool_mass_g * 1e-3, d.push_limit_n)
    airway = AddAirway(plant, g, specimen.anatomy, tissue, fold_lever=d.lift_lever_cm * CM)
    plant.Finalize()
    airway.connect(builder)
    # The tools do not touch each other. Nor does the introducer touch the
    # epiglottis: in the proxy a flap leaning back reaches into the PPW (tissue
    # does not touch walls), where the introducer's tip, which indexes on the
    # wall above the flap, would pin it.
    epiglottis = plant.GetCollisionGeometriesForBody(plant.GetBodyByName("epiglottis"))
    scene_graph.collision_filter_manager().Apply(CollisionFilterDeclaration().ExcludeBetween(
        GeometrySet(tools.introducer_geometry),
        GeometrySet([tools.assembly_geometry, *epiglottis])))
    # The exit rides on the tools: it does not touch them.
    scene_graph.collision_filter_manager().Apply(CollisionFilterDeclaration().ExcludeBetween(
        GeometrySet(exit_.geometry),
        GeometrySet([tools.introducer_geometry, tools.assembly_geometry])))
    drive = builder.AddSystem(HandDrive(
        plant, tools, limit=who.force_limit_n, speed=placement.hand_speed_cm_per_s * CM,
        aim=np.deg2rad(d.assembly_aim_deg + placement.aim_error_deg), snap=d.push_limit_n,
        track_b=np.asarray(d.track_b_cm) * CM, track_rise=np.asarray(d.track_rise_cm) * CM))
    builder.Connect(plant.get_state_output_port(), drive.get_input_port())
    builder.Connect(drive.get_output_port(0), plant.get_applied_generalized_force_input_port())
    builder.Connect(drive.get_output_port(1), plant.get_desired_state_input_port(tools.model))
    zero = builder.AddSystem(ConstantVectorSource(np.zeros(1)))
    builder.Connect(zero.get_output_port(), plant.get_actuation_input_port(tools.model))
    path = builder.AddSystem(ExitPath(exit_.park, placement.hand_speed_cm_per_s * CM))
    builder.Connect(path.get_output_port(), plant.get_desired_state_input_port(exit_.model))
    zero2 = builder.AddSystem(ConstantVectorSource(np.zeros(2)))
    builder.Connect(zero2.get_output_port(), plant.get_actuation_input_port(exit_.model))
    diagram = builder.Build()
    simulator = Simulator(diagram)
    context = simulator.get_mutable_context()
    plant_context = plant.GetMyMutableContextFromRoot(context)
    drive_context = drive.GetMyMutableContextFromRoot(context)
    simulator.Initialize()
    port = plant.get_contact_results_output_port()
    mine = {tools.introducer_geometry, tools.assembly_geometry}
    peak = 0.0

    def contacts():
        results = port.Eval(plant_context)
        pairs = [results.point_pair_contact_info(i) for i in range(
            results.num_point_pair_contacts())]
        return [(p.point_pair().id_A, p.point_pair().id_B, np.linalg.norm(p.contact_force()))
                for p in pairs]

    def push_until_still(joint):
        nonlocal peak
        still, t0 = 0.0, context.get_time()
        while context.get_time() - t0 < _TOOL_PHASE_S:
            simulator.AdvanceTo(context.get_time() + _TOOL_CHUNK)
            force = sum(f for a, b, f in contacts() if a in mine or b in mine)
            peak = max(peak, force)
            # The hand stops pushing a tool that stays still at the end of its travel
            # (the flange or slide stop), or under the hand's full push (tissue holds it).
            moving = abs(joint.get_translation_rate(plant_context)) >= _TOOL_STILL
            at_end = joint.get_translation(plant_context) >= joint.position_upper_limits()[0] - 1e-4
            pressing = drive.push(drive_context) >= _TOOL_FULL_PUSH * drive.cap(drive_context)
            still = still + _TOOL_CHUNK if (at_end or pressing) and not moving else 0.0
            if still >= _TOOL_STILL_S:
                return

    drive.start(drive_context, 0)
    tools.slide.Lock(plant_context)  # the assembly waits at the oral axis
    push_until_still(tools.introducer)
    seat_depth = g.local(tools.tips(plant, plant_context)[0])[0]
    tools.introducer.Lock(plant_context)  # the hand now holds the introducer
    tools.slide.Unlock(plant_context)
    drive.start(drive_context, 1)
    push_until_still(tools.slide)
    fold = airway.fold
    reached = any({a, b} == {fold, tools.assembly_geometry} for a, b, _ in contacts())
    tips = tools.tips(plant, plant_context)
    lift_tilt = airway.epiglottis_tilt(plant, plant_context)
    here, exit_reached = np.full(2, np.nan), False
    if reached and lift_tilt <= g.epiglottis_fold:
        here, exit_reached = _snap(g, d, plant, plant_context, simulator, path, exit_,
                                   seat_depth)
    if stages is not None:
        stages.append(ToolStage(plant, plant_context, simulator))
    return ToolSeat(seat_depth=float(seat_depth), reached=bool(reached), tilt=lift_tilt,
                    time_s=float(context.get_time()), peak_force=float(peak),
                    tissue=airway.positions(plant, plant_context), tips=tips,
                    exit_ab=here, exit_reached=exit_reached,
                    exit_tilt=airway.epiglottis_tilt(plant, plant_context))


def _snap(g, d, plant, plant_context, simulator, path, exit_, seat_depth):
    """The bi-stable element's snap, in the seating's simulation: (exit (a, b), arrived).

    The sheath's exit leaves the assembly's posterior side on the wall below
    the introducer's tip, is pulled down the wall past the flap to below the
    hinge, then forward to where the sheath leaves it (``sheath_offset_cm``).
    A flap lying against the wall blocks it, or is pushed by it.
    """
    context = simulator.get_mutable_context()
    path_context = path.GetMyMutableContextFromRoot(context)
    exit_radius = d.sheath.diameter_cm / 2 * CM
    up, post = np.asarray(d.sheath_offset_cm) * CM
    a_end = g.a_hinge - up
    b_end = float(np.clip(g.b_hinge - post, exit_radius + 0.05 * CM, g.b_hinge - exit_radius))
    on_wall = exit_radius + 0.05 * CM
    a_start = seat_depth + d.tool_radius_cm * CM + exit_radius + 0.1 * CM
    route = np.array([[a_start, on_wall], [a_end, on_wall], [a_end, b_end]])
    exit_.place(plant, plant_context, route[0])
    path.start(path_context, route)
    still, t0 = 0.0, context.get_time()
    while context.get_time() - t0 < _TOOL_PHASE_S:
        simulator.AdvanceTo(context.get_time() + _TOOL_CHUNK)
        target, _, done = path.target(path_context)
        here = exit_.position(plant, plant_context)
        moving = any(abs(j.get_translation_rate(plant_context)) >= _TOOL_STILL
                     for j in exit_.joints)
        pressing = exit_.at_limit(target, here)
        still = still + _TOOL_CHUNK if (done or pressing) and not moving else 0.0
        if still >= _TOOL_STILL_S:
            break
    here = exit_.position(plant, plant_context)
    return here, bool(np.linalg.norm(here - route[-1]) < _EXIT_REACH)


def _design2(specimen, device, tissue, g, placement, extra, wall0, meshcat, stages,
             who) -> Outcome:
    d = device.params
    devices = device.devices
    try:
        seat = seat_design2_tools(g, specimen, tissue, device, who, placement, stages)
    except RuntimeError as err:  # Drake's solver failed while the hand pushed the tools
        out = _outcome("solver_failed", {}, extra, 0.0, 0.0, 0.0, wall0)
        return dc.replace(out, solver_error=f"seating the design-2 tools: {err}",
                          solver_error_time_s=0.0)
    extra += seat.time_s
    _, seat_estimate = assembly_travel(g, d, placement)
    design2 = dict(
        design2_seat_depth_cm=seat.seat_depth / CM,
        design2_lift_deg=float(np.rad2deg(g.epiglottis_rest - seat.tilt)),
        design2_seat_estimate_cm=seat_estimate / CM,
        design2_lift_estimate_deg=float(np.rad2deg(
            g.epiglottis_rest - epiglottis_lift(g, specimen, tissue, device,
                                                placement.push_fraction))),
        design2_tool_force_n=seat.peak_force)
    sheath = vine_params(d.sheath, devices, tissue.friction)
    tip = g.epiglottis_tip(seat.tilt)
    info = {"tilt": seat.tilt, "a": tip[0], "b": tip[1]}
    if seat.tilt > g.epiglottis_fold:  # the assembly came down behind the flap
        return _outcome("epiglottis_folded", info, extra, 0.0, 0.0, 0.0, wall0, **design2)
    if not seat.reached:  # the assembly stopped short of (or past) the vallecula
        a, b = g.local(seat.tips[1])
        return _outcome("wrong_depth", {"tilt": seat.tilt, "a": a, "b": b}, extra, 0.0, 0.0,
                        0.0, wall0, **design2)
    # The sheath leaves its exit where the snap carried it: aimed into the inlet
    # if the exit got past the flap, else still down the wall, onto the flap.
    base = g.point(*seat.exit_ab)
    heading = np.rad2deg(g.heading()) - (d.sheath_angle_deg if seat.exit_reached else 0.0)
    scenario = Scenario(base_x_cm=base[0] / CM, base_y_cm=base[1] / CM,
                        base_heading_deg=float(heading), preformed_path=_path(d.sheath))
    # The seated tools stay, held by the hand, as the tissue left them; the
    # tongue keeps its preload and stiffness, resting on them.
    adder = airway_adder(g, specimen.anatomy, tissue, (seat.tips, d.tool_radius_cm * CM),
                         fold_lever=d.lift_lever_cm * CM)
    sim = VineSimulation(sheath, scenario, add_bodies=adder, chunk_s=_CHUNK, meshcat=meshcat)
    _set_tissue(sim, seat.tissue)
    try:
        stage = _pump_stage(sim, d.sheath.length_cm * CM, sheath.area, devices.pump, stages)
    except VineSimulationError as err:
        return dc.replace(_solver_failed(err, sim, extra, 0.0, 0.0, 0.0, wall0,
                                         {"tilt": seat.tilt}), **design2)
    mode, info = _classify(stage, g)
    return _outcome(mode, info, extra + stage.time_s, stage.time_s, stage.peak_pressure,
                    stage.peak_force, wall0, **design2)
