"""Study ``bench``: speed and memory of the package's models, measured in one run.

Entries register themselves with ``@bench_entry(name)``; each returns a dict
of figures (seconds, memory, rates) and, where a peer implementation of the
same computation exists, the ratio ours / peer measured side by side. Later
issues add entries for their models here.

Real-time factors and fit times are process CPU time (other processes on
shared cores stretch wall time, not our CPU time), best of ``repeats``, with
the wall time in the note; the Koopman fits run with BLAS on one thread.
The peers: MuJoCo for the arm (``plants.arm.mujoco_peer``, an arm of the same
size, not the same physics; optional, the ``bench`` extra), PyDMD and pykoop
for the fit. The report ends with a table of ours against each peer.
"""


import contextlib
import dataclasses as dc
import functools
import importlib
import os
import time
import tracemalloc
from pathlib import Path
from typing import Callable

import numpy as np

from plants.vine.body import EvertingBody
from plants.vine.kinematics import JointLimits, ObstacleSupport, orientation_feasibility
from plants.vine.path import (
    PathSection,
    PathSpec,
    VineProperties,
    compile_path,
    required_pressure,
)
from studies.framework import Study, register
from studies.report import Metric, format_value
from studies.timing import best_cpu_time, best_time, cpu_and_wall

NAME = "bench"
SAME_SIZE = "same size, not the same physics"

_ENTRIES: dict[str, Callable] = {}


@dc.dataclass
class Params:
    repeats: int = 5
    composite_batch: int = 100_000
    composite_sections: int = 20
    heatmap_points: int = 4000
    heatmap_orientations: int = 450
    vine_segments: list[int] = dc.field(default_factory=lambda: [30, 100])
    vine_sim_s: float = 1.0
    vine_grow_kpa: float = 4.0
    arm_training_s: float = 10.0
    arm_peer_moment_fraction: float = 0.5
    koopman_samples: int = 18000
    koopman_states: int = 45


def validate(params: Params) -> None:
    """Workload sizes must be positive integers."""
    for key in ("repeats", "composite_batch", "composite_sections", "heatmap_points",
                "heatmap_orientations"):
        value = getattr(params, key)
        if value < 1:
            raise ValueError(f"{key} must be an integer >= 1, got {value}")
    if not params.vine_segments or min(params.vine_segments) < 1:
        raise ValueError(f"vine_segments must be positive counts, got {params.vine_segments}")
    for key in ("koopman_samples", "koopman_states"):
        if getattr(params, key) < 1:
            raise ValueError(f"{key} must be an integer >= 1, got {getattr(params, key)}")
    if not params.arm_training_s > 0:
        raise ValueError(f"arm_training_s must be > 0, got {params.arm_training_s}")
    if not 0.0 <= params.arm_peer_moment_fraction <= 1.0:
        raise ValueError("arm_peer_moment_fraction must be within [0, 1], got "
                         f"{params.arm_peer_moment_fraction}")
    if not params.vine_sim_s > 0:
        raise ValueError(f"vine_sim_s must be > 0, got {params.vine_sim_s}")
    if not params.vine_grow_kpa > 0:
        raise ValueError(f"vine_grow_kpa must be > 0, got {params.vine_grow_kpa}")


def bench_entry(name: str):
    """Registers ``fn(params, quick) -> {key: Metric}`` as a bench entry."""

    def register(fn):
        _ENTRIES[name] = fn
        return fn

    return register


def entries() -> dict[str, Callable]:
    return dict(_ENTRIES)


def peak_memory(fn) -> float:
    """Peak Python-heap allocation (bytes) while ``fn`` runs, from tracemalloc."""
    tracemalloc.start()
    try:
        fn()
        return float(tracemalloc.get_traced_memory()[1])
    finally:
        tracemalloc.stop()


def _bench_path(sections: int) -> PathSpec:
    rng = np.random.default_rng(0)
    return PathSpec(name="bench", sections=[
        PathSection(length_cm=float(rng.uniform(10, 40)), turn_deg=float(rng.choice([-90, 90])),
                    contact_angle_deg=float(rng.uniform(0, 60)))
        for _ in range(sections)
    ])


@bench_entry("composite_path")
def _composite_path(params: Params, quick: bool) -> dict[str, Metric]:
    geometry = compile_path(_bench_path(params.composite_sections))
    body = EvertingBody(diameter_cm=2.4, yield_pressure_kpa=3.21, hold_tension_n=0.08,
                        capstan_mu=0.2)
    vine = VineProperties(body=body, wall_mu=0.3, axial_stiffness=2.5e4, shear_stiffness=5e2,
                          material_length=2 * geometry.length)
    batch = params.composite_batch
    positions = np.linspace(0.0, geometry.length, batch)
    loop_positions = positions[:: max(1, batch // 200)]
    repeats = params.repeats
    vectorized = best_time(lambda: required_pressure(positions, geometry, vine), repeats)
    looped = best_time(lambda: [required_pressure([p], geometry, vine) for p in loop_positions],
                       repeats)
    rate = batch / vectorized
    loop_rate = loop_positions.size / looped
    memory = peak_memory(lambda: required_pressure(positions, geometry, vine))
    note = f"{batch} tip positions, {params.composite_sections} sections"
    return {
        "composite_evals_per_s": Metric(rate, "1/s", "composite model (eq. 2.10), vectorized",
                                        note),
        "composite_vectorized_over_loop": Metric(
            rate / loop_rate, "", "speed-up of the batch over one call per position",
            "no peer library implements eq. 2.10; the baseline is our own scalar use"),
        "composite_peak_memory_mb": Metric(memory / 1e6, "MB", "peak heap of one batch", note),
    }


@bench_entry("orientation_heatmap")
def _orientation_heatmap(params: Params, quick: bool) -> dict[str, Metric]:
    rng = np.random.default_rng(0)
    count = params.heatmap_points
    points = rng.uniform([-0.6, -0.6], [1.0, 0.9], size=(count, 2))
    phi = np.linspace(-np.pi, 1.5 * np.pi, params.heatmap_orientations)
    limits = JointLimits.from_degrees(-105.0, 105.0)
    obstacle = ObstacleSupport(0.3, np.pi / 4, np.pi / 4)
    repeats = params.repeats
    seconds = best_time(lambda: orientation_feasibility(points, phi, 1.0, limits, obstacle,
                                                        min_last_length=0.0625), repeats)
    note = f"{count} points x {phi.size} orientations, one obstacle (Fig. 3.5 map)"
    return {
        "heatmap_points_per_s": Metric(count / seconds, "1/s",
                                       "workspace points per second, orientation heat map", note),
        "heatmap_orientation_tests_per_s": Metric(count * phi.size / seconds, "1/s",
                                                  "point-orientation tests per second", note),
    }


@bench_entry("vine_plant")
def _vine_plant(params: Params, quick: bool) -> dict[str, Metric]:
    from plants.vine.body import load_calibrated_tail
    from plants.vine.experiments import real_time_factor
    from plants.vine.plant_params import load_vine_robot
    from plants.vine.scenes import PegCourse

    robot = load_calibrated_tail().apply(load_vine_robot("ldpe"))
    duration = params.vine_sim_s
    out = {}
    for count in params.vine_segments:
        rtf = real_time_factor(robot, count, PegCourse(), params.vine_grow_kpa, duration)
        out[f"vine_rtf_{count}_segments"] = Metric(
            rtf, "x real time", f"Drake vine plant, {count} segments, three pegs",
            f"{duration:g} s simulated, {robot.time_step_ms:g} ms SAP steps; the prototype in "
            "the design notes reached about 5x (30) and 1.1x (100)")
    return out


@bench_entry("arm_plant")
def _arm_plant(params: Params, quick: bool) -> dict[str, Metric]:
    """Real-time factors of the full arm, its plant alone and the MuJoCo peer, alternating."""
    from plants.arm import mujoco_peer
    from plants.arm.params import load_arm
    from plants.arm.sensors import MarkerParams
    from plants.arm.speed import timed_plant_only
    from plants.arm.training import step_episode

    hold = 2.0
    steps = max(1, int(round(params.arm_training_s / hold)))
    simulated = steps * hold
    fraction = params.arm_peer_moment_fraction
    arms = {name: load_arm(name) for name in ("robot1", "robot2")}
    try:
        peer = mujoco_peer.mujoco_model(arms["robot1"])
    except ImportError as err:
        peer, missing = None, str(err)
    runs = {key: [] for key in (*arms, "plant_only", "mujoco")}
    tips = {}
    # Alternating, so that a change of load on the machine hits all of them alike.
    for _ in range(max(1, params.repeats)):
        for name, arm in arms.items():
            runs[name].append(cpu_and_wall(lambda arm=arm: step_episode(
                arm, MarkerParams(count=4), 0, steps, hold, 60.0, 0.5)))
        *timing, tips["plant_only"] = timed_plant_only(arms["robot1"], simulated, fraction)
        runs["plant_only"].append(tuple(timing))
        if peer is not None:
            run = mujoco_peer.step_response(arms["robot1"], simulated, fraction, peer)
            runs["mujoco"].append((run.cpu_seconds, run.wall_seconds))
            tips["mujoco"] = run.tip
    best = {key: min(values) for key, values in runs.items() if values}
    rtf = {key: simulated / cpu for key, (cpu, _) in best.items()}
    repeats = f"best of {max(1, params.repeats)}, alternating"

    def timed(key: str) -> str:
        cpu, wall = best[key]
        return f"{simulated:g} s simulated in {cpu:.2f} s CPU ({wall:.2f} s wall), {repeats}"

    out = {}
    for name in arms:
        out[f"arm_rtf_{name}"] = Metric(
            rtf[name], "x real time",
            f"{name} under step inputs, the full arm ({arms[name].schedule})",
            timed(name) + "; through step_episode, station building included")
    out["arm_rtf_plant_only_robot1"] = Metric(
        rtf["plant_only"], "x real time", "robot1's MultibodyPlant alone, no Python systems",
        timed("plant_only") + f"; constant generalized forces ({fraction:g} of the collapse "
        "moment on every y joint)")
    if peer is None:
        out["arm_rtf_mujoco_same_size"] = Metric(None, "x real time",
                                                 "MuJoCo arm of robot1's size", missing)
        out["arm_rtf_ratio_vs_mujoco"] = Metric(None, "", "robot1 RTF ours / MuJoCo", missing)
    else:
        tip_note = ("tips at the end (x, z) in m: plant alone ({:.3f}, {:.3f}), MuJoCo "
                    "({:.3f}, {:.3f})").format(*tips["plant_only"][[0, 2]],
                                               *tips["mujoco"][[0, 2]])
        out["arm_rtf_mujoco_same_size"] = Metric(
            rtf["mujoco"], "x real time", "MuJoCo arm of robot1's size (plants.arm.mujoco_peer)",
            f"{SAME_SIZE}: {peer.nbody - 1} bodies, {peer.njnt} hinges, {peer.ntendon} "
            f"tendons, {1e3 * peer.opt.timestep:g} ms; " + timed("mujoco")
            + f"; muscle 0 pulling for {fraction:g} of the collapse moment; " + tip_note)
        out["arm_rtf_ratio_vs_mujoco"] = Metric(
            rtf["robot1"] / rtf["mujoco"], "", "robot1 RTF ours / MuJoCo, same run",
            f"{SAME_SIZE}; the plant alone / MuJoCo: {rtf['plant_only'] / rtf['mujoco']:.3g}")
    for name in arms:
        out[f"training_data_seconds_5min_{name}"] = Metric(
            best[name][0] * 300.0 / simulated, "s",
            f"{name}: CPU time for 5 minutes of training data",
            f"scaled from {simulated:g} s simulated, {repeats}")
    return out


@register(NAME)
class Bench(Study):
    """One part per bench entry, each adding its figures to the metrics."""

    TITLE = "Speed and memory of the models"
    Params = Params
    validate = staticmethod(validate)

    @staticmethod
    def shrink(params: Params) -> Params:
        """``--quick``: one repeat and smaller workloads (entries shrink their fixed sizes).

        The Koopman fit keeps the bench size: its figures are quoted at that size.
        """
        return dc.replace(params, repeats=1, composite_batch=params.composite_batch // 10,
                          heatmap_points=params.heatmap_points // 10,
                          vine_sim_s=params.vine_sim_s / 4,
                          arm_training_s=params.arm_training_s / 2.5)

    def parts(self):
        return [functools.partial(self._measure, entry) for entry in entries().values()] + [
            self._peer_table]

    def _measure(self, entry: Callable) -> None:
        self.metrics.update(entry(self.p, self.quick))

    def _peer_table(self) -> None:
        self.sections.append(("Ours against the peers", peer_table(self.metrics)))


def peer_table(metrics: dict[str, Metric]) -> str:
    """Markdown table ours | peer | ours / peer for the figures measured beside a peer."""

    def value(key):
        metric = metrics.get(key)
        return None if metric is None else metric.value

    rows = []
    mujoco = value("arm_rtf_mujoco_same_size")
    for label, key in (("Robot 1 under step inputs, full arm", "arm_rtf_robot1"),
                       ("Robot 1's plant alone", "arm_rtf_plant_only_robot1")):
        ours = value(key)
        ratio = ours / mujoco if ours is not None and mujoco is not None else None
        rows.append((f"{label} (x real time, CPU)", ours, "MuJoCo arm, same size", mujoco,
                     ratio, f"{SAME_SIZE}; higher is faster"))
    fit = value("fit_seconds_bench_size")
    for name, label in (("pydmd", "PyDMD"), ("pykoop", "pykoop")):
        ratio = value(f"fit_ratio_vs_{name}")
        peer = fit / ratio if fit is not None and ratio else None
        rows.append(("HDMDc fit at the bench size (s CPU, one BLAS thread)", fit,
                     f"{label} DMDc", peer, ratio,
                     "the same least-squares problem; lower is faster"))
    lines = ["| figure | ours | peer | peer's figure | ours / peer | note |",
             "| --- | --- | --- | --- | --- | --- |"]
    lines += [f"| {label} | {format_value(ours)} | {peer} | {format_value(theirs)} | "
              f"{format_value(ratio, 3)} | {note} |"
              for label, ours, peer, theirs, ratio, note in rows]
    return "\n".join(lines) + (
        "\n\nThe MuJoCo arm (`plants.arm.mujoco_peer`) has our segments, hinges, stiffness, "
        "damping, masses, tendons and step, but MuJoCo's integrator, linear springs without "
        f"the collapse moment and tendons pulled with a set tension: {SAME_SIZE}. "
        "A peer that is not installed shows as —.")


@bench_entry("koopman_fit")
def _koopman_fit(params: Params, quick: bool) -> dict[str, Metric]:
    """Our HDMDc fit and its peers at the bench size, BLAS pinned to one thread."""
    from threadpoolctl import threadpool_limits

    from controllers.koopman import Episode, Observables, fit_hdmdc, peers
    from controllers.koopman.pipeline import model_pipeline
    from controllers.koopman.synthetic import chain_data

    samples = params.koopman_samples
    episodes = [Episode(*chain_data(samples, params.koopman_states, 3))]
    obs = Observables(delays=2)
    repeats = params.repeats
    lifted = obs.dimension(params.koopman_states)
    note = (f"{samples} samples, {params.koopman_states} states, 3 inputs, 2 delays "
            f"({lifted} lifted states, {lifted + 3} unknowns per row), synthetic chain data, "
            "one BLAS thread")
    best = f"best of {repeats}"
    # Loaded before the limits, so that they also cover the BLAS and OpenMP
    # libraries these bring (SciPy's own OpenBLAS, libgomp), and so that an
    # import (PyDMD's takes about 2 s) is not timed as a fit.
    for library in ("scipy.linalg", "pydmd", "pykoop"):
        with contextlib.suppress(ImportError):
            importlib.import_module(library)
    # One BLAS thread for ours and the peers alike: thread counts on shared
    # cores move the ratios more than the methods do.
    with threadpool_limits(limits=1):
        # Every fit runs once untimed first: the first call of a process pays for
        # its page faults (about 3x a later fit here), ours and the peers' alike.
        info = fit_hdmdc(episodes, obs, 1 / 60).info
        ours, wall = best_cpu_time(lambda: fit_hdmdc(episodes, obs, 1 / 60), repeats)
        out = {
            "fit_seconds_bench_size": Metric(
                ours, "s", "our HDMDc fit (lift + solve)",
                f"{note}; process CPU time, {best} after one untimed fit; {wall:.3f} s wall"),
            "fit_path": Metric(info.path, "",
                               "the solve our fit took (normal equations or SVD)",
                               f"FitInfo.path; condition number {info.condition:.3g}"),
            "koopman_pipeline_s": Metric(
                best_time(lambda: model_pipeline(episodes, obs, 1 / 60), repeats), "s",
                "lift, fit, spectrum, static operator, LQR gain", f"{note}; wall time, {best}"),
            "koopman_fit_peak_memory_mb": Metric(
                peak_memory(lambda: fit_hdmdc(episodes, obs, 1 / 60)) / 1e6, "MB",
                "peak heap of one fit", note),
        }
        for name, peer in (("pydmd", peers.pydmd_ab), ("pykoop", peers.pykoop_ab)):
            key = f"fit_ratio_vs_{name}"
            try:
                peer(episodes, obs)
                seconds, _ = best_cpu_time(lambda peer=peer: peer(episodes, obs), repeats)
            except ImportError:
                out[key] = Metric(None, "", f"fit time ours / {name}",
                                  f"{name} is not installed")
                continue
            how = ("given our lifted data (it has no delays with control)" if name == "pydmd"
                   else "its own delay lifting")
            out[key] = Metric(
                ours / seconds, "", f"fit time ours / {name} on the same data, one BLAS thread",
                f"{name}: {seconds:.3f} s CPU, {best} after one untimed fit; {how}")
    return out


@bench_entry("koopman_lqr")
def _koopman_lqr(params: Params, quick: bool) -> dict[str, Metric]:
    from controllers.arm_tasks import ArmLoop
    from controllers.koopman import from_arm_record
    from controllers.koopman_lqr import KoopmanLqrController, KoopmanLqrParams, design_koopman_lqr
    from plants.arm.params import load_arm
    from plants.arm.sensors import MarkerParams
    from plants.arm.training import step_episode

    arm, markers = load_arm("robot1"), MarkerParams(count=4)
    steps = 12 if quick else 16
    record = step_episode(arm, markers, 0, steps, 2.5, 60.0, 0.5, "complementary", "pressure")
    design = design_koopman_lqr([from_arm_record(record)], KoopmanLqrParams(), 1 / 60)
    controller = KoopmanLqrController(design)
    context = controller.CreateDefaultContext()
    controller.GetInputPort("markers").FixValue(context, record["markers"][-1])
    controller.GetInputPort("reference").FixValue(context, [0.1, 0.0, -0.43])
    updates = 200 if quick else 2000

    def run_updates():
        for _ in range(updates):
            context.SetDiscreteState(controller.EvalUniquePeriodicDiscreteUpdate(context))

    seconds = best_time(run_updates, params.repeats)
    hold_s = 1.0 if quick else 5.0
    sim = ArmLoop(arm, markers, design)
    start = time.perf_counter()
    sim.run(np.tile([0.1, 0.0, -0.43], (int(hold_s * 60), 1)))
    wall = time.perf_counter() - start
    note = (f"Robot 1, {design.model.lifted_dim} lifted states, {design.model.input_dim} "
            f"inputs, design from {steps} training steps")
    return {
        "koopman_lqr_update_us": Metric(1e6 * seconds / updates, "us",
                                        "one controller update (lift, two products, clip)",
                                        note + "; the Drake discrete update, Python"),
        "koopman_lqr_closed_loop_rtf": Metric(hold_s / wall, "x real time",
                                              f"closed loop ({arm.schedule}, controller 60 Hz)",
                                              f"{hold_s:g} s static hold"),
    }


@bench_entry("throw_plan")
def _throw_plan(params: Params, quick: bool) -> dict[str, Metric]:
    from controllers.arm_tasks import plan_throw
    from controllers.koopman import KoopmanModel, Observables

    # The tip of a lightly damped arm-like model, driven by two antagonistic inputs.
    eye, zero = np.eye(3), np.zeros((3, 3))
    A = np.block([[1.8 * eye, -0.8 * eye], [eye, zero]])
    B = np.vstack([0.002 * np.array([[1.0, -1.0], [0.0, 0.0], [0.5, 0.5]]), np.zeros((3, 2))])
    model = KoopmanModel(A, B, Observables(1).output_matrix(3), Observables(1), 1 / 60)
    out = {}
    for horizon in ((18, 30) if quick else (18, 30, 45)):
        seconds = best_time(lambda h=horizon: plan_throw(model, np.zeros(6), [0.15, 0.0], -0.3,
                                                         h, [0.3, 0.85]), 1)
        out[f"throw_plan_s_{horizon}_steps"] = Metric(
            seconds, "s", f"CasADi/IPOPT throw plan, {horizon} steps",
            "all release steps tried (every third from N/3 to N); 6 lifted states, 2 inputs")
    return out


@bench_entry("airway_attempts")
def _airway_attempts(params: Params, quick: bool) -> dict[str, Metric]:
    """Attempts per second per core for both fidelities and both designs, and a Drake sweep's
    1 -> 2 worker speed-up and throughput."""
    import tempfile

    from airway.attempt import condition, provider, run_attempt
    from airway.device import make_device
    from airway.fast import fast_attempt, load_fast_params
    from airway.sweep import parse_sweep, run_sweep
    from airway.tissue import mannequin, sample_cadaver

    spec = mannequin("trucorp_normal")
    device = make_device("design1", "medium")
    who, where = provider("expert"), condition("clean")
    drake_n = 2 if quick else 6
    drake_rate = drake_n / best_time(lambda: [run_attempt(spec, device, who, where, k)
                                              for k in range(drake_n)])
    # Design 2 on drawn full-body cadavers: its tools and sheath are simulated in Drake.
    rng = np.random.default_rng(0)
    cadavers = [sample_cadaver(rng, "full_body", name=f"bench_{k}")
                for k in range(2 if quick else 4)]
    design2 = make_device("design2")
    design2_rate = len(cadavers) / best_time(lambda: [
        run_attempt(c, design2, who, where, k) for k, c in enumerate(cadavers)])
    fast = load_fast_params()
    fast_n = 500 if quick else 5000
    fast_rate = fast_n / best_time(lambda: [fast_attempt(spec, device, who, where, k, fast)
                                            for k in range(fast_n)])
    attempts = 4 if quick else 12
    timings = {}
    with tempfile.TemporaryDirectory() as tmp:
        for workers in (1, 2):
            sweep = parse_sweep(dict(name=f"bench_{workers}", fidelity="drake",
                                     attempts_per_cell=attempts, batch_size=1, seed=0,
                                     base={"design": "design1", "specimen": "trucorp_normal"},
                                     factors={"provider": ["expert"]}))
            timings[workers] = best_time(lambda sweep=sweep, n=workers: run_sweep(
                sweep, Path(tmp) / str(n), workers=n, progress=False))
    return {
        "airway_drake_attempts_per_s": Metric(
            drake_rate, "1/s", "Drake intubation attempts per second, one core",
            f"{drake_n} design-1 attempts in trucorp_normal (two stages each)"),
        "airway_drake_design2_attempts_per_s": Metric(
            design2_rate, "1/s", "Drake design-2 attempts per second, one core",
            f"{len(cadavers)} drawn full-body cadavers (seed 0): introducer and assembly "
            "pushed in Drake, then the sheath"),
        "surrogate_attempts_per_s": Metric(
            fast_rate, "1/s", "surrogate attempts per second, one core",
            f"{fast_n} attempts, the surrogate's parameters loaded once and passed; no peer "
            "library models this attempt"),
        "airway_fast_over_drake": Metric(
            fast_rate / drake_rate, "", "surrogate speed over the Drake attempt", ""),
        "airway_sweep_speedup_2_workers": Metric(
            timings[1] / timings[2], "", "Dask sweep of Drake attempts: 1 worker / 2 workers",
            f"{attempts} attempts in batches of 1, cluster start included; "
            f"{os.cpu_count()} cores"),
        "airway_sweep_drake_attempts_per_s": Metric(
            attempts / timings[2], "1/s",
            "Drake attempts per second through a Dask sweep, 2 workers",
            f"the same sweep: {attempts} design-1 attempts in {timings[2]:.1f} s, cluster start "
            "and Parquet writes included"),
    }


@bench_entry("arm_schedules")
def _arm_schedules(params: Params, quick: bool) -> dict[str, Metric]:
    """Robot 1's muscle-force paths and plant schedules against the 1 ms full-rate reference."""
    from plants.arm.params import load_arm
    from plants.arm.speed import (
        CANDIDATES,
        REFERENCE,
        Schedule,
        best_run,
        compare_schedules,
        tip_errors,
    )

    arm = load_arm("robot1")
    duration, repeats = 2.0, params.repeats
    reference = best_run(REFERENCE.apply(arm), repeats, duration_s=duration)
    spatial = best_run(REFERENCE.apply(arm), repeats, duration_s=duration,
                       muscle_forces="spatial_reference")
    travel = np.linalg.norm(reference.tip - reference.tip[0], axis=1).max()
    step = f"muscle 1 full step, {duration:g} s, tip travel {travel:.2f} m"
    out = {
        "arm_vectorized_tip_max_diff_m": Metric(
            tip_errors(spatial, reference)[1], "m",
            "Robot 1 tip: spatial-force muscles vs generalized forces, largest difference",
            f"{step}; 1 ms full rate; CPU RTF {spatial.rtf_cpu:.2f} (spatial) vs "
            f"{reference.rtf_cpu:.2f} (generalized)"),
    }
    adopted = Schedule.of(arm)
    results = compare_schedules(arm, list(CANDIDATES) + [adopted], duration, repeats, reference)
    for r in results[:-1]:
        s = r.schedule
        what = (f"{s.time_step_ms:g} ms {s.discrete_contact_approximation} plant, muscles every "
                f"{s.muscle_update_ms:g} ms")
        out[f"arm_rtf_schedule_{s.name}"] = Metric(
            r.rtf_cpu, "x real time", f"Robot 1 plant and muscles, {what}",
            f"process CPU time, best of {max(1, repeats)}; wall {r.rtf_wall:.2f}x; {step}")
        out[f"arm_tip_rms_mm_schedule_{s.name}"] = Metric(
            1e3 * r.tip_rms_m, "mm", f"Robot 1 tip RMS error vs 1 ms full rate, {what}",
            f"largest {1e3 * r.tip_max_m:.2f} mm; {step}; sampled at 100 Hz")
    mine = results[-1]
    out["arm_step_ms_adopted"] = Metric(adopted.time_step_ms, "ms", "adopted plant step",
                                        "arms.yaml time_step_ms")
    out["arm_muscle_update_ms_adopted"] = Metric(adopted.muscle_update_ms, "ms",
                                                 "adopted muscle and valve update",
                                                 "arms.yaml muscle_update_ms; held between")
    out["arm_adopted_tip_rms_error_mm"] = Metric(
        1e3 * mine.tip_rms_m, "mm", "Robot 1 tip RMS error of the adopted schedule",
        f"vs 1 ms full rate; largest {1e3 * mine.tip_max_m:.2f} mm; CPU RTF "
        f"{mine.rtf_cpu:.2f}x (wall {mine.rtf_wall:.2f}x); {step}")
    return out
