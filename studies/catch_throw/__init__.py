"""Study ``catch-throw``: catching a swinging ball and throwing it into bins (Ch. 4).

The study is the class registered in ``studies/catch_throw/study.py``; run it with
``python -m studies run catch-throw [--quick]``. Its parameters are ``params.Params``.
"""

__all__: list[str] = []
