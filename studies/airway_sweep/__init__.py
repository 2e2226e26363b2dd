"""Study ``airway-sweep``: first-pass success over device, anatomy and setting (Ch. 5).

The study is the class registered in ``studies/airway_sweep/study.py``; run it with
``python -m studies run airway-sweep [--quick]``. Its parameters are ``params.Params``.
"""

__all__: list[str] = []
