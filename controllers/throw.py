"""Throwing with the Koopman model: ballistic landing and a CasADi plan of inputs and release.

A ball released at p with velocity v flies ballistically (no drag) and lands
on the plane z = z_land after the positive root t of

    p_z + v_z t - g t^2 / 2 = z_land.

``plan_throw`` chooses duty cycles u_0 ... u_{N-1} in the valves' range and a
release step k over the lifted model z+ = A z + B u (x = C z), with the tip
velocity estimated from the delay states, v_k = (tip(z_k) - tip(z_k, one
sample back)) / dt, so that the flight from release lands on the bin. For
each candidate release step, CasADi's Opti (IPOPT) minimises the input
changes subject to the dynamics, the bounds and the landing constraint; the
feasible plan of least cost wins.
"""

import dataclasses as dc
import time

import numpy as np

GRAVITY = 9.81


def flight_time(position, velocity, z_land: float, gravity: float = GRAVITY) -> float:
    """Time until a ball at ``position`` with ``velocity`` reaches height ``z_land`` falling.

    Raises:
        ValueError: if it never gets there (below the plane and not rising enough).
    """
    pz, vz = float(position[2]), float(velocity[2])
    disc = vz**2 + 2 * gravity * (pz - z_land)
    if disc < 0:
        raise ValueError(f"the ball never reaches z = {z_land:g} m (it peaks below it)")
    t = (vz + np.sqrt(disc)) / gravity
    if t <= 0:
        raise ValueError(f"the ball is already below z = {z_land:g} m and falling")
    return float(t)


def landing_point(position, velocity, z_land: float, gravity: float = GRAVITY) -> np.ndarray:
    """Where the ballistic flight crosses z = z_land on the way down."""
    t = flight_time(position, velocity, z_land, gravity)
    p, v = np.asarray(position, float), np.asarray(velocity, float)
    return p + v * t + np.array([0.0, 0.0, -0.5 * gravity * t**2])


@dc.dataclass
class ThrowPlan:
    """A planned throw.

    Attributes:
        inputs: (N, p) duty cycles.
        release_step: the input step after which the magnet lets go.
        flight_s: planned flight time.
        tip: (N + 1, 3) planned tip positions; tip_velocity at release.
        cost: the objective; status: IPOPT's return status.
        seconds: wall time of the whole search.
        candidates: release steps tried, and which were feasible.
    """

    inputs: np.ndarray
    release_step: int
    flight_s: float
    tip: np.ndarray
    tip_velocity: np.ndarray
    cost: float
    status: str
    seconds: float
    candidates: dict


def _tip(z, tip: slice, n: int, back: int = 0):
    start = back * n
    return z[start + tip.start:start + tip.stop]


def plan_throw(model, z0, bin_xy, z_land: float, horizon: int, duty_range,
               release_steps=None, tip: slice | None = None, smooth: float = 1.0,
               tolerance_m: float = 1e-3) -> ThrowPlan:
    """Inputs and release step that land the ball on ``bin_xy`` (see the module docstring).

    Args:
        model: a KoopmanModel with at least one delay (for the velocity).
        z0: the lifted state at the start.
        bin_xy: the bin's centre (x, y), m.
        z_land: the height of the bin's rim, m.
        horizon: N input steps.
        duty_range: [low, high].
        release_steps: candidate release steps (default: every 3rd from N/3 to N).
        tip: the state coordinates of the tip marker (default: the last three).
        smooth: weight of the input-change penalty against the input deviation.
        tolerance_m: the landing constraint is met within this.

    Raises:
        ValueError: if no candidate gives a feasible plan (the bin is out of reach).
    """
    import casadi as ca

    if model.observables.delays < 1:
        raise ValueError("the throw needs a model with at least one delay (the tip velocity)")
    if horizon < 2:
        raise ValueError(f"horizon must be >= 2 steps, got {horizon}")
    n, p = model.state_dim, model.input_dim
    tip = tip if tip is not None else slice(n - 3, n)
    low, high = duty_range
    mid = 0.5 * (low + high)
    dt = model.dt
    if release_steps is None:
        release_steps = range(max(2, horizon // 3), horizon + 1, 3)
    A, B = model.A, model.B
    start = time.perf_counter()
    best, tried = None, {}
    for k in release_steps:
        opti = ca.Opti()
        U = opti.variable(k, p)
        T = opti.variable()
        z = ca.DM(np.asarray(z0, float))
        cost = 0
        previous = ca.DM(np.full(p, mid)).T
        for i in range(k):
            u = U[i, :]
            z = ca.mtimes(ca.DM(A), z) + ca.mtimes(ca.DM(B), u.T)
            cost += smooth * ca.sumsqr(u - previous) + 1e-3 * ca.sumsqr(u - mid)
            previous = u
        position = _tip(z, tip, n)
        velocity = (position - _tip(z, tip, n, back=1)) / dt
        landing = position + velocity * T
        landing[2] = landing[2] - 0.5 * GRAVITY * T**2
        opti.minimize(cost)
        opti.subject_to(opti.bounded(low, ca.vec(U), high))
        opti.subject_to(opti.bounded(0.02, T, 3.0))
        opti.subject_to(landing[2] == z_land)
        opti.subject_to(ca.sumsqr(landing[:2] - ca.DM(np.asarray(bin_xy, float))) <=
                        tolerance_m**2)
        opti.set_initial(U, mid)
        opti.set_initial(T, 0.3)
        opti.solver("ipopt", {"print_time": False}, {"print_level": 0, "max_iter": 300,
                                                      "sb": "yes"})
        try:
            sol = opti.solve()
            status = sol.stats()["return_status"]
        except RuntimeError:
            tried[int(k)] = False
            continue
        tried[int(k)] = True
        value = float(sol.value(cost))
        if best is None or value < best[0]:
            inputs = np.atleast_2d(sol.value(U)).reshape(k, p)
            best = (value, k, inputs, float(sol.value(T)), status)
    if best is None:
        raise ValueError(f"no feasible throw to bin {tuple(bin_xy)} within {horizon} steps "
                         f"(release steps tried: {sorted(tried)}): out of reach")
    value, k, inputs, flight, status = best
    z = model.simulate(np.asarray(z0, float), inputs)
    tips = z[:, tip]
    velocity = (tips[-1] - z[-1][n + tip.start:n + tip.stop]) / dt
    return ThrowPlan(inputs, int(k), flight, tips, velocity, value, status,
                     time.perf_counter() - start, tried)
