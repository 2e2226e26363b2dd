"""Study ``airway-trial``: the head-to-head cadaver trial of Sec. 5.2.6, emulated.

The study is the class registered in ``studies/airway_trial/study.py``; run it with
``python -m studies run airway-trial [--quick]``. Its parameters are ``params.Params``.
"""

__all__: list[str] = []
