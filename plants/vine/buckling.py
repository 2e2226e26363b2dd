"""Self-buckling of an inflated vine robot (Haggerty 2023, Sec. 2.3.2).

Transverse buckling: the pressurised body resists a side load with the
wrinkling moment M = pi P R^3 (eq. 2.4). A tip that meets a wall at incidence
theta (from the wall normal) with friction mu buckles sideways, at no extra
pressure, when theta exceeds theta_min given by eq. 2.6,

    R / L = (sin theta - mu cos theta) / (cos theta + mu sin theta),

which is tan(theta - atan mu), so theta_min = atan(R / L) + atan(mu).

Axial buckling: Fichter's inflated-beam load (eq. 2.7) with the pressure
force as the load gives the quadratic eq. 2.8 whose positive root is the
critical pressure of eq. 2.9. The membrane enters through E t and G t, so the
module works with those membrane stiffnesses (N/m) as well as with (E, G, t).
"""

from __future__ import annotations

import numpy as np
from scipy.optimize import brentq

from plants.common.validation import (
    require_friction,
    require_in_range,
    require_positive,
)


def restoring_moment(pressure, radius):
    """Wrinkling moment M_int = pi P R^3 (N m) of eq. 2.4."""
    pressure = require_positive("pressure", pressure)
    radius = require_positive("radius", radius)
    return np.pi * pressure * radius**3


def transverse_buckling_load(pressure, radius, free_length):
    """Side load F_tr = M_int / L (N) at the tip that buckles the body (eq. 2.4)."""
    free_length = require_positive("free_length", free_length)
    return restoring_moment(pressure, radius) / free_length


def incidence_residual(theta, radius, free_length, mu):
    """Left minus right side of eq. 2.6; zero at theta = theta_min."""
    theta = require_in_range("theta", theta, 0.0, np.pi / 2)
    radius = require_positive("radius", radius)
    free_length = require_positive("free_length", free_length)
    mu = require_friction("mu", mu)
    ratio = (np.sin(theta) - mu * np.cos(theta)) / (np.cos(theta) + mu * np.sin(theta))
    return radius / free_length - ratio


def incidence_threshold(radius, free_length, mu):
    """atan(R / L) + atan(mu) (rad), the root of eq. 2.6; may reach pi/2 or more.

    Where it is >= pi/2 no incidence below 90 degrees buckles the body
    sideways. ``theta_min`` is the checked form that raises there.
    """
    radius = require_positive("radius", radius)
    free_length = require_positive("free_length", free_length)
    mu = require_friction("mu", mu)
    return np.arctan(radius / free_length) + np.arctan(mu)


def theta_min(radius, free_length, mu):
    """Smallest incidence angle (rad) that buckles the body sideways (eq. 2.6).

    Args:
        radius: robot radius R (m).
        free_length: unsupported length L (m) from the tip to the nearest
            constrained point.
        mu: friction coefficient between the robot and the wall, in [0, 2).

    Raises:
        ValueError: if the geometry cannot buckle sideways at any incidence
            below 90 degrees (mu R / L >= 1).
    """
    angle = incidence_threshold(radius, free_length, mu)
    if np.any(angle >= np.pi / 2):
        ratio = np.asarray(radius, dtype=float) / np.asarray(free_length, dtype=float)
        ratio = np.broadcast_to(ratio, np.shape(angle))[angle >= np.pi / 2].flat[0]
        raise ValueError(
            "radius/free_length and mu cannot buckle transversely: theta_min would be "
            f">= 90 deg (R/L = {ratio:g}, need mu * R/L < 1)"
        )
    return angle


def transverse_buckles(incidence, radius, free_length, mu):
    """True where a tip meeting a wall at ``incidence`` (rad) buckles sideways.

    Geometry that cannot buckle sideways (see ``theta_min``) raises.
    """
    incidence = require_in_range("incidence", incidence, 0.0, np.pi / 2)
    return incidence > theta_min(radius, free_length, mu)


def membrane_stiffness(youngs_modulus, shear_modulus, thickness):
    """Membrane stiffnesses (E t, G t) in N/m from moduli (Pa) and thickness (m)."""
    youngs_modulus = require_positive("youngs_modulus", youngs_modulus)
    shear_modulus = require_positive("shear_modulus", shear_modulus)
    thickness = require_positive("thickness", thickness)
    return youngs_modulus * thickness, shear_modulus * thickness


def _fichter_terms(radius, free_length, axial_stiffness, shear_stiffness):
    """Bending term E I pi^2 / L^2 and shear term G pi R t of eq. 2.7 (N)."""
    radius = require_positive("radius", radius)
    free_length = require_positive("free_length", free_length)
    axial_stiffness = require_positive("axial_stiffness", axial_stiffness)
    shear_stiffness = require_positive("shear_stiffness", shear_stiffness)
    # Thin-walled tube: I = pi R^3 t, so E I = pi R^3 (E t).
    bending = axial_stiffness * np.pi * radius**3 * np.pi**2 / free_length**2
    shear = shear_stiffness * np.pi * radius
    return bending, shear


def fichter_critical_load(pressure_force, radius, free_length, axial_stiffness, shear_stiffness):
    """Fichter's critical axial load F_cr (N) of an inflated beam (eq. 2.7).

    Args:
        pressure_force: P A, the force due to internal pressure (N), > 0.
        radius: beam radius R (m).
        free_length: unconstrained length L (m).
        axial_stiffness: membrane stiffness E t (N/m).
        shear_stiffness: membrane shear stiffness G t (N/m).
    """
    pressure_force = require_positive("pressure_force", pressure_force)
    bending, shear = _fichter_terms(radius, free_length, axial_stiffness, shear_stiffness)
    return bending * (pressure_force + shear) / (bending + pressure_force + shear)


def critical_pressure(radius, free_length, axial_stiffness, shear_stiffness):
    """Axial self-buckling pressure P_cr (Pa), the closed form of eq. 2.9.

    With a = E I pi^2 / L^2, b = G pi R t and x = P_cr A, eq. 2.8 is
    x^2 + b x - a b = 0, whose positive root is returned as x / A. The root is
    written as 2ab / (b + sqrt(b^2 + 4ab)) to avoid cancellation when a << b.
    """
    bending, shear = _fichter_terms(radius, free_length, axial_stiffness, shear_stiffness)
    force = 2.0 * bending * shear / (shear + np.sqrt(shear**2 + 4.0 * bending * shear))
    return force / (np.pi * radius**2)


def critical_pressure_from_moduli(radius, free_length, youngs_modulus, shear_modulus, thickness):
    """Eq. 2.9 with the membrane given by E, G (Pa) and wall thickness t (m)."""
    axial, shear = membrane_stiffness(youngs_modulus, shear_modulus, thickness)
    return critical_pressure(radius, free_length, axial, shear)


def critical_pressure_root(radius, free_length, axial_stiffness, shear_stiffness):
    """Eq. 2.8 solved directly for P_cr (Pa) by bracketing; a check on eq. 2.9.

    Scalar arguments only. The root lies in (0, a / A): the right side of
    eq. 2.8 never exceeds the bending term a.
    """
    area = np.pi * float(require_positive("radius", radius)) ** 2

    def residual(pressure):
        return pressure * area - fichter_critical_load(
            pressure * area, radius, free_length, axial_stiffness, shear_stiffness
        )

    bending, _ = _fichter_terms(radius, free_length, axial_stiffness, shear_stiffness)
    upper = float(bending) / area
    return brentq(residual, upper * 1e-12, upper, xtol=1e-15 * upper, maxiter=500)
