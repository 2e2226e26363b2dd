"""Observables: time delays, element-wise monomials, and both.

The lifted state at sample k with ``delays`` d and monomial ``order`` q is

    z_k = [g(x_k); g(x_{k-1}); ...; g(x_{k-d})],   g(x) = [x; x^2; ...; x^q]

(powers element-wise, Fig. 4.4). d = 0, q = 1 is the state itself; q = 1
gives Hankel DMD (Sec. 4.3.5: z_k = [x_k x_{k-1} x_{k-2}] for control);
d = 0 gives the monomials of Fig. 4.4. The first n entries of z are x_k, so
C = [I 0] (eq. 4.25, here as the n x m block that is not zero).
"""

import dataclasses as dc

import numpy as np


@dc.dataclass(frozen=True)
class Observables:
    """A dictionary of observables.

    Attributes:
        delays: number of time delays d (>= 0).
        order: highest element-wise monomial power q (>= 1).
    """

    delays: int = 0
    order: int = 1

    def __post_init__(self):
        if int(self.delays) != self.delays or self.delays < 0:
            raise ValueError(f"delays must be an integer >= 0, got {self.delays!r}")
        if int(self.order) != self.order or self.order < 1:
            raise ValueError(f"order must be an integer >= 1, got {self.order!r}")

    def dimension(self, state_dim: int) -> int:
        """m, the number of observables for an n-dimensional state."""
        return state_dim * self.order * (self.delays + 1)

    def output_matrix(self, state_dim: int) -> np.ndarray:
        """C (n x m) with x = C z."""
        C = np.zeros((state_dim, self.dimension(state_dim)))
        C[:, :state_dim] = np.eye(state_dim)
        return C

    def monomials(self, x: np.ndarray) -> np.ndarray:
        """g(x) for rows of x: (T, n) -> (T, n q)."""
        x = np.asarray(x, dtype=float)
        if self.order == 1:
            return x
        return np.concatenate([x**q for q in range(1, self.order + 1)], axis=-1)

    def lift(self, states: np.ndarray) -> np.ndarray:
        """Lifted states z_k for k = d, ..., T - 1 of one episode: (T, n) -> (T - d, m).

        Row j of the result is z at sample j + d.
        """
        g = self.monomials(states)
        d = self.delays
        T = len(g)
        if T <= d:
            raise ValueError(f"an episode of {T} samples is too short for {d} delays "
                             f"(needs at least {d + 1})")
        return np.concatenate([g[d - i:T - i] for i in range(d + 1)], axis=1)

    def lift_history(self, history: np.ndarray) -> np.ndarray:
        """z for the newest sample of ``history`` (the last d + 1 states, oldest first)."""
        history = np.atleast_2d(np.asarray(history, dtype=float))
        return self.lift(history[-(self.delays + 1):])[-1]

    def label(self) -> str:
        parts = [f"{self.delays} delays" if self.delays else "state"]
        if self.order > 1:
            parts.append(f"monomials to order {self.order}")
        return ", ".join(parts)
