"""Study scripts that reproduce the dissertation's numbers; see ``python -m studies list``.

Each study is a module (or package) with ``NAME``, ``TITLE``, a parameter
dataclass ``Params`` with its default YAML file ``DEFAULT_PARAMS``,
``validate(params)`` that raises ``ValueError`` naming the bad YAML key,
``run(params, *, quick, seed, out_dir) -> StudyResult`` and
``main(argv=None) -> int``.
"""

import importlib

# Study name -> module; modules are imported only when a study is run.
STUDIES = {
    "vine-environment": "studies.vine_environment",
    "srm": "studies.srm",
    "vine-sim": "studies.vine_sim",
    "arm-plant": "studies.arm_plant",
    "arm-koopman": "studies.arm_koopman",
    "arm-control": "studies.arm_control",
    "catch-throw": "studies.catch_throw",
    "airway-attempt": "studies.airway_attempt",
    "airway-sweep": "studies.airway_sweep",
    "airway-trial": "studies.airway_trial",
    "bench": "studies.bench",
}


def load_study(name: str):
    """Imports the module of study ``name``; raises KeyError for an unknown name."""
    if name not in STUDIES:
        raise KeyError(name)
    return importlib.import_module(STUDIES[name])
