"""Every chapter notebook runs end to end with a real kernel, without Graphviz, and is
committed clean; the notebook helper they share works with and without ``dot``."""

import ast
import os
import shutil
from pathlib import Path

import nbformat
import pytest
from nbclient import NotebookClient
from pydrake.systems.framework import DiagramBuilder
from pydrake.systems.primitives import ConstantVectorSource, Gain

from studies import notebook

ROOT = Path(__file__).parents[2]
NOTEBOOKS = sorted((ROOT / "studies" / "notebooks").glob("*.ipynb"))


def _path_without_dot() -> str:
    """PATH with every folder that holds a ``dot`` executable left out."""
    return os.pathsep.join(d for d in os.environ.get("PATH", "").split(os.pathsep)
                           if d and shutil.which("dot", path=d) is None)


def _imported_modules(path: Path) -> set[str]:
    """Every module a notebook's code cells import (``from a import b`` counts a.b too)."""
    names = set()
    for cell in nbformat.read(path, as_version=4).cells:
        if cell.cell_type != "code":
            continue
        for node in ast.walk(ast.parse(cell.source)):
            if isinstance(node, ast.Import):
                names.update(alias.name for alias in node.names)
            elif isinstance(node, ast.ImportFrom) and node.module:
                names.add(node.module)
                names.update(f"{node.module}.{alias.name}" for alias in node.names)
    return names


def _small_diagram():
    builder = DiagramBuilder()
    source = builder.AddNamedSystem("source", ConstantVectorSource([1.0]))
    gain = builder.AddNamedSystem("gain", Gain(2.0, 1))
    builder.Connect(source.get_output_port(), gain.get_input_port())
    diagram = builder.Build()
    diagram.set_name("small")
    return diagram


def test_there_is_a_notebook_per_chapter():
    names = {p.stem for p in NOTEBOOKS}
    assert {"ch2_vine_paths", "ch3_srm_vine", "ch4_arm_koopman_lqr", "ch4_catch_throw",
            "ch5_airway"} <= names


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.stem)
def test_committed_without_outputs(path):
    nb = nbformat.read(path, as_version=4)
    for cell in nb.cells:
        if cell.cell_type == "code":
            assert cell.outputs == [] and cell.execution_count is None, path.name


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.stem)
def test_imports_only_the_library_and_the_notebook_helper(path):
    helper = "studies.notebook"
    others = sorted(m for m in _imported_modules(path) if m.startswith("studies.")
                    and m != helper and not m.startswith(helper + "."))
    assert not others, (f"{path.name} imports {others}; notebooks use the library packages "
                        f"and {helper} only")


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.stem)
def test_runs_end_to_end(path, tmp_path, monkeypatch):
    """With a real kernel, quick, and no Graphviz on the PATH (diagrams print as DOT)."""
    monkeypatch.setenv("SOFTROBOTS_NOTEBOOK_QUICK", "1")
    monkeypatch.setenv("SOFTROBOTS_NOTEBOOK_OUT", str(tmp_path))
    monkeypatch.setenv("MPLBACKEND", "Agg")
    monkeypatch.setenv("PATH", _path_without_dot())
    monkeypatch.setenv("PYTHONPATH", os.pathsep.join([str(ROOT), os.environ.get("PYTHONPATH",
                                                                                 "")]))
    nb = nbformat.read(path, as_version=4)
    NotebookClient(nb, timeout=900, kernel_name="python3",
                   resources={"metadata": {"path": str(ROOT)}}).execute()
    assert list(tmp_path.glob("*.html")), "the notebook saves its Meshcat replay"
    printed = "".join(out.get("text", "") for cell in nb.cells if cell.cell_type == "code"
                      for out in cell.outputs)
    if "show_diagram(" in "".join(cell.source for cell in nb.cells):
        assert notebook.GRAPHVIZ_HINT in printed and "digraph" in printed


def test_show_diagram_prints_dot_source_and_a_hint_without_graphviz(capsys, monkeypatch,
                                                                     tmp_path):
    monkeypatch.setenv("PATH", str(tmp_path))
    notebook.show_diagram(_small_diagram(), max_depth=1)
    lines = capsys.readouterr().out.splitlines()
    assert lines[0] == notebook.GRAPHVIZ_HINT and "graphviz" in lines[0]
    source = "\n".join(lines[1:])
    assert source.startswith("digraph") and "gain" in source and "source" in source


@pytest.mark.skipif(shutil.which("dot") is None, reason="Graphviz's dot is not installed")
def test_show_diagram_draws_svg_with_graphviz(capsys):
    notebook.show_diagram(_small_diagram())
    out = capsys.readouterr().out
    assert notebook.GRAPHVIZ_HINT not in out and "SVG" in out


def test_quick_and_output_dir_follow_the_environment(monkeypatch, tmp_path):
    monkeypatch.setenv("SOFTROBOTS_NOTEBOOK_QUICK", "1")
    assert notebook.quick()
    monkeypatch.setenv("SOFTROBOTS_NOTEBOOK_QUICK", "0")
    assert not notebook.quick()
    monkeypatch.delenv("SOFTROBOTS_NOTEBOOK_QUICK")
    assert not notebook.quick()
    monkeypatch.setenv("SOFTROBOTS_NOTEBOOK_OUT", str(tmp_path / "new"))
    assert notebook.output_dir() == tmp_path / "new" and (tmp_path / "new").is_dir()


def test_save_replay_writes_the_static_html(monkeypatch, tmp_path):
    from pydrake.geometry import Meshcat, Sphere

    monkeypatch.setenv("SOFTROBOTS_NOTEBOOK_OUT", str(tmp_path))
    meshcat = Meshcat()
    meshcat.SetObject("ball", Sphere(0.1))
    path = notebook.save_replay(meshcat, "replay")
    assert path == tmp_path / "replay.html"
    assert path.read_text() == meshcat.StaticHtml()
