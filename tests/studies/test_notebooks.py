"""Every chapter notebook runs end to end with a real kernel, and is committed clean."""

import os
from pathlib import Path

import nbformat
import pytest
from nbclient import NotebookClient

NOTEBOOKS = sorted((Path(__file__).parents[2] / "studies" / "notebooks").glob("*.ipynb"))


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
def test_runs_end_to_end(path, tmp_path, monkeypatch):
    monkeypatch.setenv("SOFTROBOTS_NOTEBOOK_QUICK", "1")
    monkeypatch.setenv("SOFTROBOTS_NOTEBOOK_OUT", str(tmp_path))
    monkeypatch.setenv("MPLBACKEND", "Agg")
    nb = nbformat.read(path, as_version=4)
    root = Path(__file__).parents[2]
    monkeypatch.setenv("PYTHONPATH", os.pathsep.join([str(root), os.environ.get("PYTHONPATH",
                                                                                 "")]))
    NotebookClient(nb, timeout=900, kernel_name="python3",
                   resources={"metadata": {"path": str(root)}}).execute()
    assert list(tmp_path.glob("*.html")), "the notebook saves its Meshcat replay"
