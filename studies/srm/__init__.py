"""Study ``srm``: the steering-reeling mechanism's closed-form models (Haggerty 2023, Ch. 3).

The study is the class registered in ``studies/srm/study.py``; run it with
``python -m studies run srm [--quick]``. Its parameters are ``params.Params``.
"""

__all__: list[str] = []
