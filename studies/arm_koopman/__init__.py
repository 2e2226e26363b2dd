"""Study ``arm-koopman``: Koopman models of the simulated soft arms (Haggerty 2023, Ch. 4).

The study is the class registered in ``studies/arm_koopman/study.py``; run it with
``python -m studies run arm-koopman [--quick]``. Its parameters are ``params.Params``.
"""

__all__: list[str] = []
