"""Sagittal drawings of an attempt's Drake state: every collision geometry, as posed."""

import matplotlib.patches as mpatches
import numpy as np
from pydrake.geometry import Box, Cylinder, Role, Sphere

_COLORS = {"vine": "#d9a441", "placed": "#b89a5a", "airway": "#c96b6b", "world": "#8c8c8c"}


def draw_state(ax, plant, plant_context, title: str = "") -> None:
    """Draws the plant's collision geometry in the x-y (sagittal) plane, in cm."""
    query = plant.get_geometry_query_input_port().Eval(plant_context)
    inspector = query.inspector()
    for gid in inspector.GetAllGeometryIds(Role.kProximity):
        shape = inspector.GetShape(gid)
        X = query.GetPoseInWorld(gid)
        name = inspector.GetName(gid)
        color = next((c for k, c in _COLORS.items() if name.startswith(k)), _COLORS["world"])
        p = X.translation()[:2] * 100
        if isinstance(shape, (Sphere, Cylinder)):
            ax.add_patch(mpatches.Circle(p, shape.radius() * 100, fc=color, ec="k", lw=0.3,
                                         alpha=0.8))
        elif isinstance(shape, Box):
            R = X.rotation().matrix()[:2, :2]
            half = np.array([shape.width(), shape.depth()]) * 50
            corners = np.array([[-1, -1], [1, -1], [1, 1], [-1, 1]]) * half
            ax.add_patch(mpatches.Polygon(p + corners @ R.T, closed=True, fc=color, ec="k",
                                          lw=0.3, alpha=0.45))
    ax.set_aspect("equal")
    ax.autoscale_view()
    ax.set_xlabel("x, posterior of the incisors (cm)")
    ax.set_ylabel("y, superior (cm)")
    if title:
        ax.set_title(title, fontsize=9)
