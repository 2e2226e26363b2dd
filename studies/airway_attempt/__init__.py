"""Study ``airway-attempt``: sizes, and first passes of the two devices (Ch. 5).

The study is the class registered in ``studies/airway_attempt/study.py``; run it with
``python -m studies run airway-attempt [--quick]``. Its parameters are ``params.Params``.
"""

__all__: list[str] = []
