"""Test setup: a headless matplotlib backend for every test."""

import os

os.environ.setdefault("MPLBACKEND", "Agg")

# Simulated arm episodes are cached; tests keep theirs out of the user's cache. The
# pytest-xdist workers of one run share one folder (the cache writes atomically), so an
# episode two test files need is simulated once.
if "SOFTROBOTS_CACHE" not in os.environ:
    import tempfile
    from pathlib import Path

    run = os.environ.get("PYTEST_XDIST_TESTRUNUID")
    if run:
        folder = Path(tempfile.gettempdir()) / f"softrobots-test-cache-{run}"
        folder.mkdir(exist_ok=True)
        os.environ["SOFTROBOTS_CACHE"] = str(folder)
    else:
        os.environ["SOFTROBOTS_CACHE"] = tempfile.mkdtemp(prefix="softrobots-test-cache-")
