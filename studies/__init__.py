"""Studies that reproduce the dissertation's numbers; see ``python -m studies list``.

Each study is a ``Study`` subclass registered under its command-line name in
``studies.framework`` (which holds the one table of study names and modules);
``studies.cli.main(["run", NAME, ...])`` runs one, ``studies.report`` writes
summary.json, report.md and the index.
"""
