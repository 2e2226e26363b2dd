"""Study ``vine-environment``: vine robots in constrained paths (Haggerty 2023, Ch. 2).

The study is the class registered in ``studies/vine_environment/study.py``; run it with
``python -m studies run vine-environment [--quick]``. Its parameters are ``params.Params``.
"""

__all__: list[str] = []
