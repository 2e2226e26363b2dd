"""Membrane mechanics of the vine robot's wall: burst and woven-fabric stiffness.

Burst: a thin tube of radius R and wall tension capacity N_ult = sigma_ult t
bursts when the hoop tension P R reaches N_ult, so P_burst = sigma_ult t / R
(Sec. 2.5.2: burst pressure goes with 1 / r).

Compliance (Sec. 2.5.1): a woven fabric is stiff along its threads and soft
in in-plane shear (the threads scissor). Cutting the robot's body with the
threads at an angle to its axis changes the axial and shear stiffness of the
tube. The classical transformation of an orthotropic sheet gives them:

    1/E_x  = c^4/E_1 + (1/G_12 - 2 nu_12/E_1) s^2 c^2 + s^4/E_2
    1/G_xy = 2 (2/E_1 + 2/E_2 + 4 nu_12/E_1 - 1/G_12) s^2 c^2 + (s^4 + c^4)/G_12

with c = cos(angle), s = sin(angle). At 0 deg the tube's shear stiffness is
the fabric's soft G_12; at 45 deg (the bias) the axial stiffness drops to
about 4 G_12 while the shear stiffness becomes large. The formulas hold for
stiffness per unit width (modulus times thickness, N/m) as well as for moduli.
"""

from __future__ import annotations

import numpy as np

from plants.common.validation import require_in_range, require_positive


def burst_pressure(radius, thickness, tensile_strength):
    """Gauge pressure (Pa) at which the hoop stress P R / t reaches the strength.

    Args:
        radius: tube radius R (m).
        thickness: wall thickness t (m).
        tensile_strength: sigma_ult (Pa) of the wall including its seam.
    """
    radius = require_positive("radius", radius)
    thickness = require_positive("thickness", thickness)
    tensile_strength = require_positive("tensile_strength", tensile_strength)
    return tensile_strength * thickness / radius


def hoop_stress(pressure, radius, thickness):
    """Hoop stress P R / t (Pa) of a thin-walled tube."""
    pressure = require_positive("pressure", pressure)
    radius = require_positive("radius", radius)
    thickness = require_positive("thickness", thickness)
    return pressure * radius / thickness


def off_axis_stiffness(stiffness_1, stiffness_2, shear_stiffness_12, poisson_12, angle):
    """Axial and shear stiffness of a sheet whose threads sit at ``angle`` (rad).

    Args:
        stiffness_1: E_1 (or E_1 t) along the first thread direction.
        stiffness_2: E_2 (or E_2 t) along the second thread direction.
        shear_stiffness_12: in-plane shear G_12 (or G_12 t) of the weave.
        poisson_12: nu_12, in [0, 0.5].
        angle: angle between the first thread direction and the tube axis,
            in [0, pi/2].

    Returns:
        (E_x, G_xy) in the units of the inputs: axial stiffness along the
        tube and shear stiffness in the tube's axial-hoop frame.
    """
    e1 = require_positive("stiffness_1", stiffness_1)
    e2 = require_positive("stiffness_2", stiffness_2)
    g12 = require_positive("shear_stiffness_12", shear_stiffness_12)
    nu12 = require_in_range("poisson_12", poisson_12, 0.0, 0.5, closed_high=True)
    angle = require_in_range("angle", angle, 0.0, np.pi / 2, closed_high=True)
    c2, s2 = np.cos(angle) ** 2, np.sin(angle) ** 2
    compliance_x = c2**2 / e1 + (1.0 / g12 - 2.0 * nu12 / e1) * s2 * c2 + s2**2 / e2
    compliance_xy = (
        2.0 * (2.0 / e1 + 2.0 / e2 + 4.0 * nu12 / e1 - 1.0 / g12) * s2 * c2
        + (s2**2 + c2**2) / g12
    )
    return 1.0 / compliance_x, 1.0 / compliance_xy
