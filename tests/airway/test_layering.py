"""The airway package is library code: it never imports the studies or matplotlib."""

import ast
from pathlib import Path

import pytest

import airway

MODULES = sorted(Path(airway.__file__).parent.glob("*.py"))


@pytest.mark.parametrize("path", MODULES, ids=lambda p: p.stem)
def test_imports_neither_studies_nor_matplotlib(path):
    imported = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            imported.update(alias.name.split(".")[0] for alias in node.names)
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            imported.add(node.module.split(".")[0])
    assert not imported & {"studies", "matplotlib"}, path.name


def test_all_names_the_modules():
    assert sorted(airway.__all__) == sorted(p.stem for p in MODULES if p.stem != "__init__")
