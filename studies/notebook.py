"""Helpers for the chapter notebooks: quick mode, diagrams, Meshcat replays.

``quick()`` is True when ``SOFTROBOTS_NOTEBOOK_QUICK=1`` (the tests set it);
``show_diagram`` renders a Drake diagram as SVG when Graphviz's ``dot`` is
installed and shows its DOT source otherwise; ``save_replay`` writes a
Meshcat scene to ``notebook_output/<name>.html`` (or the folder in
``SOFTROBOTS_NOTEBOOK_OUT``).
"""

import os
import shutil
import subprocess
from pathlib import Path


def quick() -> bool:
    """True when the notebooks should shorten every long part."""
    return os.environ.get("SOFTROBOTS_NOTEBOOK_QUICK") == "1"


def show_diagram(diagram, max_depth=None) -> None:
    """Displays ``diagram`` as SVG, or its Graphviz source when ``dot`` is missing."""
    from IPython.display import SVG, display

    source = (diagram.GetGraphvizString() if max_depth is None
              else diagram.GetGraphvizString(max_depth=max_depth))
    dot = shutil.which("dot")
    if dot is None:
        print("Graphviz's `dot` is not installed (apt-get install graphviz): the diagram's "
              "DOT source follows.")
        print(source)
        return
    svg = subprocess.run([dot, "-Tsvg"], input=source.encode(), capture_output=True,
                         check=True).stdout
    display(SVG(svg))


def save_replay(meshcat, name: str) -> Path:
    """Writes ``meshcat``'s scene (with any published recording) as a standalone HTML file."""
    folder = Path(os.environ.get("SOFTROBOTS_NOTEBOOK_OUT", "notebook_output"))
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / f"{name}.html"
    path.write_text(meshcat.StaticHtml())
    return path
