"""Eversion pressure of a vine robot in free space (Haggerty 2023, Sec. 2.3.1).

The pressure needed to evert new material at the tip has a path-independent
part (yield, plus a Lockhart-Ortega style velocity term) and a path-dependent
part (friction of the inverted tail along the body and capstan friction where
the tail passes a curve):

    P A = Y A + (v / phi)^(1/n) A + mu_s w L + sum_i C exp(mu_c theta_i)    (2.1)

The text prints the velocity term as ``(1/phi)^(1/n) A``; the tip velocity
``v`` it defines belongs inside the bracket (Blumenschein et al. 2018), which
is how it is implemented here. Dropping the velocity and length terms gives
eq. 2.2. All functions take SI units and broadcast over numpy arrays.
"""

from __future__ import annotations

import numpy as np

from plants.common.validation import (
    require_friction,
    require_nonnegative,
    require_positive,
)


def cross_section_area(radius):
    """Area pi R^2 (m^2) of a robot of radius ``radius`` (m)."""
    radius = require_positive("radius", radius)
    return np.pi * radius**2


def capstan_tension(hold_tension, mu, wrap_angle):
    """Output tension T_out = T_hold exp(mu theta) after a wrap (eq. 2.3).

    Args:
        hold_tension: tension before the curve, T_hold (N), >= 0.
        mu: capstan friction coefficient, in [0, 2).
        wrap_angle: total angle the tail is wrapped through, theta (rad), >= 0.

    Returns:
        The tension after the curve (N).
    """
    hold_tension = require_nonnegative("hold_tension", hold_tension)
    mu = require_friction("mu", mu)
    wrap_angle = require_nonnegative("wrap_angle", wrap_angle)
    return hold_tension * np.exp(mu * wrap_angle)


def eversion_pressure(
    yield_pressure,
    radius,
    tail_tension=0.0,
    velocity=0.0,
    extensibility=None,
    exponent=1.0,
    tail_friction_per_length=0.0,
    length=0.0,
):
    """Pressure (Pa) needed to evert at tip speed ``velocity`` (eq. 2.1).

    Args:
        yield_pressure: Y (Pa), pressure to evert material at zero speed.
        radius: robot radius R (m).
        tail_tension: sum of the capstan tensions of the tail at the tip,
            sum_i C exp(mu_c theta_i) (N).
        velocity: tip speed v (m/s), >= 0.
        extensibility: phi (m/(s Pa^n)); None drops the velocity term.
        exponent: n, close to one.
        tail_friction_per_length: mu_s w (N/m), friction of the tail lying
            along the body.
        length: body length L (m) over which that friction acts.
    """
    yield_pressure = require_positive("yield_pressure", yield_pressure)
    area = cross_section_area(radius)
    tail_tension = require_nonnegative("tail_tension", tail_tension)
    velocity = require_nonnegative("velocity", velocity)
    exponent = require_positive("exponent", exponent)
    if extensibility is None:
        speed_term = 0.0
    else:
        extensibility = require_positive("extensibility", extensibility)
        speed_term = (velocity / extensibility) ** (1.0 / exponent)
    tail_friction_per_length = require_nonnegative(
        "tail_friction_per_length", tail_friction_per_length
    )
    length = require_nonnegative("length", length)
    return (
        yield_pressure
        + speed_term
        + (tail_friction_per_length * length + tail_tension) / area
    )


def threshold_pressure(yield_pressure, radius, tail_tension=0.0):
    """Pressure (Pa) below which the robot does not grow: eq. 2.2, Y + T / A."""
    return eversion_pressure(yield_pressure, radius, tail_tension)


def growth_velocity(pressure, yield_pressure, radius, tail_tension, extensibility, exponent=1.0):
    """Tip speed (m/s) at ``pressure`` (Pa): eq. 2.1 solved for v.

    Below the threshold pressure of eq. 2.2 the robot does not grow and the
    speed is zero; above it v = phi (P - P_thr)^n.
    """
    pressure = require_nonnegative("pressure", pressure)
    extensibility = require_positive("extensibility", extensibility)
    exponent = require_positive("exponent", exponent)
    excess = pressure - threshold_pressure(yield_pressure, radius, tail_tension)
    return extensibility * np.maximum(excess, 0.0) ** exponent


def extensibility_from_speed_share(yield_pressure, speed, share, exponent=1.0):
    """phi such that the speed term is ``share`` of Y at tip speed ``speed``.

    Sec. 2.3.1 states that below 0.05 m/s the velocity term is roughly 5 % of
    the yield term; with n = 1 this fixes phi = v / (share Y).
    """
    yield_pressure = require_positive("yield_pressure", yield_pressure)
    speed = require_positive("speed", speed)
    share = require_positive("share", share)
    exponent = require_positive("exponent", exponent)
    return speed / (share * yield_pressure) ** exponent
