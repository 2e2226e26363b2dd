"""Study ``arm-plant``: the pneumatic soft arms in Drake, Robot 1, Robot 2 or your own (Ch. 4).

The study is the class registered in ``studies/arm_plant/study.py``; run it with
``python -m studies run arm-plant [--quick]``. Its parameters are ``params.Params``.
"""

__all__: list[str] = []
