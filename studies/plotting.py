"""Matplotlib on the Agg backend, and saving figures into a study's folder."""

from __future__ import annotations

import shutil
from pathlib import Path

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402

from studies.report import Figure  # noqa: E402


def new_figure(ncols: int = 1, nrows: int = 1, width: float = 6.4, height: float = 4.2):
    """A figure and its axes, sized per panel."""
    return plt.subplots(nrows, ncols, figsize=(width * ncols, height * nrows), squeeze=False)


def save(fig, out_dir: Path, filename: str, caption: str) -> Figure:
    """Writes ``fig`` as PNG into ``out_dir`` and returns its report entry."""
    fig.tight_layout()
    fig.savefig(Path(out_dir) / filename, dpi=120)
    plt.close(fig)
    return Figure(filename=filename, caption=caption)


def write_diagram(diagram, out_dir: Path, name: str = "diagram") -> str:
    """Writes the diagram's Graphviz source and, if ``dot`` is installed, its SVG.

    Returns the report's Markdown link to the SVG, or why it is missing.
    """
    dot = diagram.GetGraphvizString(max_depth=1)
    (Path(out_dir) / f"{name}.dot").write_text(dot)
    if not shutil.which("dot"):
        return "not rendered: Graphviz's dot is not installed"
    import pydot

    (graph,) = pydot.graph_from_dot_data(dot)
    graph.write_svg(str(Path(out_dir) / f"{name}.svg"))
    return f"[{name}.svg]({name}.svg)"
