"""Hankel DMD with control: z+ = A z + B u fitted by least squares (eqs. 4.3-4.9, 4.17-4.24).

    [A B] = X_lift^+ [X_lift; U]^+                                  (4.24)

solved by the normal equations: a Cholesky factor of the Gram matrix
Omega^T Omega of the snapshot matrix Omega = [X_lift; U] and one step of
iterative refinement, about four times cheaper than the SVD of Omega at
18,000 x 141 and the same A, B to about 1e-13. The plain solve loses about
eps cond(Omega)^2 of relative accuracy and the refinement converges only
while that is small, so when the Gram matrix's condition number exceeds
``MAX_GRAM_CONDITION`` (a rank-deficient Omega among them, e.g. Robot 1's
complementary antagonists) or its factor fails, the fit takes the SVD of
Omega instead. Nothing is truncated: on the SVD path singular values are
dropped only below the numerical rank tolerance (numpy's pinv default,
max(K, m + p) eps s_max), and when that happens the fit warns and reports
the effective rank (the minimum-norm solution). An optional Tikhonov term
lam ||[A B]||_F^2 turns 1 / s into s / (s^2 + lam), or the Gram matrix G into
G + lam I.
"""

import dataclasses as dc
import json
import time
import warnings
from pathlib import Path

import numpy as np
import scipy.linalg

from controllers.koopman.episodes import Episode, check_episodes
from controllers.koopman.observables import Observables

# Above this condition number of the Gram matrix its Cholesky solution keeps fewer than
# about six significant digits (relative error ~ eps * condition, 2e-6 here), too few for
# one refinement step to be sure of the rest; the fit takes the SVD instead.
MAX_GRAM_CONDITION = 1e10
PATHS = ("normal", "svd")


class RankDeficientWarning(UserWarning):
    """The snapshot matrix has numerically zero singular values."""


@dc.dataclass
class FitInfo:
    """What a fit saw and how well posed it was.

    Attributes:
        samples: snapshot pairs K.
        episodes: episodes they came from.
        unknowns: m + p, the columns of the snapshot matrix.
        rank: its numerical rank.
        condition: s_max / s_min of the snapshot matrix (inf if rank deficient).
        effective_condition: s_max over the smallest singular value kept.
        singular_values: all of them, largest first. On the normal path they
            are the square roots of the Gram matrix's eigenvalues, the
            smallest to about eps condition^2 relative (2e-6 at the limit).
        tikhonov: the Tikhonov weight used.
        seconds: wall time of lifting and solving.
        path: how it was solved: ``"normal"`` (Cholesky of the Gram matrix)
            or ``"svd"`` (the SVD of the snapshot matrix).
    """

    samples: int
    episodes: int
    unknowns: int
    rank: int
    condition: float
    effective_condition: float
    singular_values: np.ndarray
    tikhonov: float
    seconds: float
    path: str

    def __post_init__(self):
        if self.path not in PATHS:
            raise ValueError(f"path must be one of {PATHS}, got {self.path!r}")

    def to_dict(self) -> dict:
        d = dc.asdict(self)
        d["singular_values"] = np.asarray(self.singular_values).tolist()
        return d


def snapshot_matrices(episodes, observables: Observables):
    """Lifted snapshot pairs, never across an episode boundary.

    Returns:
        (Z (K, m), Z_next (K, m), U (K, p), episode index (K,)) with
        Z_next[i] the lift of the sample after Z[i], under input U[i].
    """
    check_episodes(episodes)
    d = observables.delays
    Z, Zn, U, ids = [], [], [], []
    for i, e in enumerate(episodes):
        if e.length < d + 2:
            raise ValueError(f"{e.name} has {e.length} samples; {d} delays need at least "
                             f"{d + 2} for one snapshot pair (short by {d + 2 - e.length})")
        lifted = observables.lift(e.states)
        Z.append(lifted[:-1])
        Zn.append(lifted[1:])
        U.append(e.inputs[d:-1])
        ids.append(np.full(len(lifted) - 1, i))
    return np.concatenate(Z), np.concatenate(Zn), np.concatenate(U), np.concatenate(ids)


def solve_least_squares(omega: np.ndarray, target: np.ndarray, tikhonov: float = 0.0):
    """Rows: X with omega @ X ~ target, by SVD. Returns (X, rank, condition, singular values)."""
    if tikhonov < 0 or not np.isfinite(tikhonov):
        raise ValueError(f"tikhonov must be finite and >= 0, got {tikhonov!r}")
    left, s, right_t = np.linalg.svd(omega, full_matrices=False)
    tol = max(omega.shape) * np.finfo(float).eps * (s[0] if s.size else 0.0)
    rank = int(np.count_nonzero(s > tol))
    condition = float(s[0] / s[-1]) if rank == len(s) else float("inf")
    if tikhonov > 0:
        inverse = s / (s**2 + tikhonov)
    else:
        inverse = np.zeros_like(s)
        inverse[:rank] = 1.0 / s[:rank]
    X = right_t.T @ (inverse[:, None] * (left.T @ target))
    return X, rank, condition, s


def solve_normal_equations(omega: np.ndarray, target: np.ndarray, tikhonov: float = 0.0,
                           max_gram_condition: float = MAX_GRAM_CONDITION):
    """Rows: X with omega @ X ~ target, by Cholesky of the Gram matrix, else by SVD.

    The Cholesky solution gets one step of iterative refinement (the
    residual target - omega X recomputed), which brings it to the SVD's
    solution within about 1e-13 relative where the Gram matrix is well
    conditioned.

    The SVD (``solve_least_squares``) takes over when the Gram matrix
    G = omega^T omega has an eigenvalue below the SVD's rank tolerance
    squared (or not positive), its condition number exceeds
    ``max_gram_condition`` or its Cholesky factor fails; a rank-deficient
    omega thus always gets the SVD's minimum-norm solution. The decision is
    made on the Gram matrix without the Tikhonov term, so the rank and
    condition reported stay those of omega.

    Args:
        omega: (K, n) snapshot matrix.
        target: (K, m) right-hand sides.
        tikhonov: ridge weight lam >= 0, solved as (G + lam I) X = omega^T target.
        max_gram_condition: largest condition number of G solved by Cholesky.

    Returns:
        (X (n, m), rank, condition of omega, its singular values largest first,
        path ``"normal"`` or ``"svd"``).
    """
    if tikhonov < 0 or not np.isfinite(tikhonov):
        raise ValueError(f"tikhonov must be finite and >= 0, got {tikhonov!r}")
    if not max_gram_condition >= 1:
        raise ValueError(f"max_gram_condition must be >= 1, got {max_gram_condition!r}")
    gram = omega.T @ omega
    # Eigenvalues of G are the singular values of omega squared: the condition
    # number and FitInfo's spectrum for O(n^3) on n columns, no SVD of K rows.
    eig = np.linalg.eigvalsh(gram)[::-1]
    s = np.sqrt(np.clip(eig, 0.0, None))
    tol = max(omega.shape) * np.finfo(float).eps * (s[0] if s.size else 0.0)
    if s.size and s[-1] > tol and eig[0] <= max_gram_condition * eig[-1]:
        try:
            factor = scipy.linalg.cho_factor(gram + tikhonov * np.eye(len(gram)),
                                             check_finite=False)
        except np.linalg.LinAlgError:
            return (*solve_least_squares(omega, target, tikhonov), "svd")
        X = scipy.linalg.cho_solve(factor, omega.T @ target, check_finite=False)
        # One step of iterative refinement, the residual recomputed from omega: the plain
        # solve is off the SVD's by about eps cond(G) (5e-9 relative on bench-size arm
        # data), the refined one by about 1e-13, for about twice the solve's time.
        X += scipy.linalg.cho_solve(factor, omega.T @ (target - omega @ X) - tikhonov * X,
                                    check_finite=False)
        # Every singular value is above the SVD's rank tolerance: full rank.
        return X, len(s), float(s[0] / s[-1]), s, "normal"
    return (*solve_least_squares(omega, target, tikhonov), "svd")


@dc.dataclass
class KoopmanModel:
    """z+ = A z + B u, x = C z, on the lifted state of ``observables``.

    Attributes:
        A: (m, m). B: (m, p). C: (n, m).
        observables: the dictionary that defines z.
        dt: sample period (s).
        info: the fit's FitInfo (None for a hand-made model).
    """

    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    observables: Observables
    dt: float
    info: FitInfo | None = None

    @property
    def state_dim(self) -> int:
        return self.C.shape[0]

    @property
    def lifted_dim(self) -> int:
        return self.A.shape[0]

    @property
    def input_dim(self) -> int:
        return self.B.shape[1]

    def lift(self, states: np.ndarray) -> np.ndarray:
        return self.observables.lift(states)

    def step(self, z: np.ndarray, u: np.ndarray) -> np.ndarray:
        """z+ for z (..., m) and u (..., p)."""
        return z @ self.A.T + u @ self.B.T

    def one_step(self, episodes):
        """One-step predictions over every snapshot pair of ``episodes``.

        Returns:
            (predicted x+ (K, n), measured x+ (K, n), measured x (K, n)).
        """
        self._check_dims(episodes)
        Z, Zn, U, _ = snapshot_matrices(episodes, self.observables)
        return self.step(Z, U) @ self.C.T, Zn @ self.C.T, Z @ self.C.T

    def simulate(self, z0: np.ndarray, inputs: np.ndarray) -> np.ndarray:
        """Rolls z+ = A z + B u out from z0 under ``inputs`` (N, p); returns z (N + 1, m)."""
        inputs = np.atleast_2d(np.asarray(inputs, dtype=float))
        if inputs.shape[1] != self.input_dim:
            raise ValueError(f"inputs must have {self.input_dim} columns, got {inputs.shape[1]}")
        z = np.empty((len(inputs) + 1, self.lifted_dim))
        z[0] = z0
        for k, u in enumerate(inputs):
            z[k + 1] = self.A @ z[k] + self.B @ u
        return z

    def simulate_episode(self, episode: Episode):
        """Multi-step prediction of a whole episode from its first d + 1 states.

        Only the initial lift uses measurements; after it the model runs on
        the episode's inputs alone.

        Returns:
            (predicted x (T - d, n), measured x (T - d, n)), from sample d on.
        """
        self._check_dims([episode])
        d = self.observables.delays
        z0 = self.observables.lift_history(episode.states[:d + 1])
        z = self.simulate(z0, episode.inputs[d:-1])
        return z @ self.C.T, episode.states[d:]

    def _check_dims(self, episodes):
        n, p = check_episodes(episodes)
        if (n, p) != (self.state_dim, self.input_dim):
            raise ValueError(f"episodes have state/input dims ({n}, {p}); the model has "
                             f"({self.state_dim}, {self.input_dim})")

    # Files ------------------------------------------------------------
    def save(self, path) -> Path:
        """Writes the model as .npz (matrices) with its observables and fit info."""
        path = Path(path)
        meta = dict(delays=self.observables.delays, order=self.observables.order, dt=self.dt,
                    info=None if self.info is None else self.info.to_dict())
        np.savez(path, A=self.A, B=self.B, C=self.C, meta=json.dumps(meta))
        return path if path.suffix == ".npz" else path.with_name(path.name + ".npz")

    @classmethod
    def load(cls, path) -> "KoopmanModel":
        with np.load(Path(path)) as data:
            meta = json.loads(str(data["meta"]))
            info = meta["info"]
            if info is not None:
                info["singular_values"] = np.asarray(info["singular_values"])
                info = FitInfo(**info)
            return cls(data["A"], data["B"], data["C"],
                       Observables(meta["delays"], meta["order"]), meta["dt"], info)


def fit_hdmdc(episodes, observables: Observables, dt: float, tikhonov: float = 0.0,
              warn_rank: bool = True) -> KoopmanModel:
    """Fits A and B (eq. 4.24) to the episodes' snapshot pairs (``solve_normal_equations``).

    Args:
        episodes: list of Episode.
        observables: the lifting.
        dt: sample period (s), kept for frequencies.
        tikhonov: optional ridge weight (0: the plain pseudo-inverse).
        warn_rank: warn when the snapshot matrix is rank deficient.

    Raises:
        ValueError: on bad data, or fewer snapshot pairs than unknowns per row.
    """
    if not dt > 0:
        raise ValueError(f"dt must be > 0, got {dt!r}")
    episodes = list(episodes)
    start = time.perf_counter()
    Z, Zn, U, _ = snapshot_matrices(episodes, observables)
    K, m = Z.shape
    unknowns = m + U.shape[1]
    if K < unknowns:
        raise ValueError(f"{K} snapshot pairs are fewer than the {unknowns} unknowns per row "
                         f"(m + p = {m} + {U.shape[1]}); short by {unknowns - K}")
    X, rank, condition, s, path = solve_normal_equations(np.hstack([Z, U]), Zn, tikhonov)
    seconds = time.perf_counter() - start
    if rank < unknowns and warn_rank and tikhonov == 0:
        warnings.warn(f"snapshot matrix has rank {rank} of {unknowns}: {unknowns - rank} "
                      "directions are unidentified (minimum-norm solution)",
                      RankDeficientWarning, stacklevel=2)
    effective = float(s[0] / s[rank - 1]) if rank else float("inf")
    info = FitInfo(K, len(episodes), unknowns, rank, condition, effective, s, float(tikhonov),
                   seconds, path)
    return KoopmanModel(X[:m].T.copy(), X[m:].T.copy(), observables.output_matrix(
        episodes[0].state_dim), observables, float(dt), info)
