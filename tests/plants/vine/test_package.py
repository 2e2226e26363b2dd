import importlib

import pytest

import plants.common
import plants.vine


@pytest.mark.parametrize("package", [plants.vine, plants.common], ids=lambda p: p.__name__)
def test_every_listed_module_imports_and_is_described(package):
    for name in package.__all__:
        module = importlib.import_module(f"{package.__name__}.{name}")
        assert module.__doc__, name
        assert f"``{name}``" in package.__doc__, name
