"""What the chapter notebooks share: quick mode, diagrams and saved Meshcat replays."""

import os
import shutil
from pathlib import Path


def quick() -> bool:
    """Whether the notebook runs shortened (the tests set SOFTROBOTS_NOTEBOOK_QUICK=1)."""
    return os.environ.get("SOFTROBOTS_NOTEBOOK_QUICK") == "1"


def show_diagram(diagram, max_depth=None) -> None:
    """Displays a Drake diagram as SVG, or its DOT source when Graphviz is missing."""
    from IPython.display import SVG, display

    dot = (diagram.GetGraphvizString() if max_depth is None
           else diagram.GetGraphvizString(max_depth=max_depth))
    if shutil.which("dot") is None:
        print(dot)
        print("(install graphviz for the rendered diagram: apt-get install graphviz)")
        return
    import pydot

    (graph,) = pydot.graph_from_dot_data(dot)
    display(SVG(graph.create_svg()))


def save_replay(meshcat, name: str) -> Path:
    """Writes ``notebook_output/<name>.html`` (a self-contained Meshcat replay) and returns it."""
    out = Path(os.environ.get("SOFTROBOTS_NOTEBOOK_OUT", "notebook_output"))
    out.mkdir(parents=True, exist_ok=True)
    path = out / f"{name}.html"
    path.write_text(meshcat.StaticHtml())
    return path
