"""Study ``arm-control``: Koopman-LQR with the static pregain on the arms (Haggerty 2023, Ch. 4).

The study is the class registered in ``studies/arm_control/study.py``; run it with
``python -m studies run arm-control [--quick]``. Its parameters are ``params.Params``.
"""

__all__: list[str] = []
