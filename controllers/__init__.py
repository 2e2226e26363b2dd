"""Controllers for the soft robots (Ch. 4).

Subpackages and modules (import them by name; this package imports nothing
itself, so ``plants`` may use ``controllers.koopman_lqr``'s parameters):

- ``controllers.koopman``: Koopman models with control (HDMDc, observables,
  spectra, reduced and static models);
- ``controllers.koopman_lqr``: Koopman-LQR with the static pregain, its
  design (``design_koopman_lqr``) and LeafSystem (``KoopmanLqrController``);
- ``controllers.linearized_lqr``: LQR on a direct linearization of the arm;
- ``controllers.arm_tasks``: the closed loop, references, catch and throw.
"""

__all__ = ["koopman", "koopman_lqr", "linearized_lqr", "arm_tasks"]
