"""Test setup: a headless matplotlib backend for every test."""

import os

os.environ.setdefault("MPLBACKEND", "Agg")

# Simulated arm episodes are cached; tests keep theirs out of the user's cache.
if "SOFTROBOTS_CACHE" not in os.environ:
    import tempfile

    os.environ["SOFTROBOTS_CACHE"] = tempfile.mkdtemp(prefix="softrobots-test-cache-")
