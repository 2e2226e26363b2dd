"""Study ``vine-sim``: the Drake vine robot against the closed forms of Ch. 2-3.

The study is the class registered in ``studies/vine_sim/study.py``; run it with
``python -m studies run vine-sim [--quick]``. Its parameters are ``params.Params``.
"""

__all__: list[str] = []
