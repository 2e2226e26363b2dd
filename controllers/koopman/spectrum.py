"""Koopman eigenvalues, modes, eigenfunctions, mode power, and reduced models.

Modes v_i are the right eigenvectors of A (columns of V); the left vectors
w_i are normalised so that <v_i, w_j> = w_j^H v_i = delta_ij, i.e. W^H =
V^-1. Eigenfunctions are phi_i(z) = <z, w_i> = w_i^H z, the coordinates of z
in the mode basis, and |phi_i(z)| is the mode power (App. A), averaged
(Sec. 4.2.6, Fig. 4.6) or maximised (Fig. 4.8) over the training data.

Reduced model (Sec. 4.2.6): on the N most powerful modes, A~ = V^-1 A V and
B~ = V^-1 B restricted to them. A complex pair is always kept together and
written in real form: with lambda = s + i w, a = 2 Re phi and b = -2 Im phi,

    [a; b]+ = [[s, w], [-w, s]] [a; b] + [2 Re w^H B; -2 Im w^H B] u,
    z ~ Re(v) a + Im(v) b,

so the reduced (A~, B~, C~) are real.

Lifting into the reduced coordinates: the dissertation's V^-1 restricted to
the kept modes (``biorthogonal``, the exact modal coordinates), the least
squares fit of the kept modes to z (``least_squares``, psi = T^+ z, with the
modal B~), or the text's formula with V^-1 read as the pseudo-inverse of the
kept modes (``pseudo_inverse``: A~ = T^+ A T, B~ = T^+ B, psi = T^+ z). They
agree when every mode is kept. When A is far from normal (an ill-conditioned
V), many dropped modes of small power can still cancel to a large part of
z, and then the biorthogonal lift reconstructs z poorly.
"""

import dataclasses as dc

import numpy as np

from controllers.koopman.hdmdc import KoopmanModel, snapshot_matrices


@dc.dataclass
class KoopmanSpectrum:
    """Eigen-decomposition of a model's A.

    Attributes:
        eigenvalues: (m,) complex.
        modes: V (m, m), right eigenvectors as columns.
        left: W (m, m), left eigenvectors as columns, W^H V = I.
        dt: sample period (s).
    """

    eigenvalues: np.ndarray
    modes: np.ndarray
    left: np.ndarray
    dt: float

    @property
    def frequency_hz(self) -> np.ndarray:
        """|arg lambda| / (2 pi dt)."""
        return np.abs(np.angle(self.eigenvalues)) / (2 * np.pi * self.dt)

    @property
    def damping_ratio(self) -> np.ndarray:
        """zeta = -Re(log lambda) / |log lambda| (1 for a real positive lambda < 1)."""
        s = np.log(self.eigenvalues.astype(complex))
        magnitude = np.abs(s)
        with np.errstate(invalid="ignore", divide="ignore"):
            return np.where(magnitude > 0, -s.real / magnitude, 0.0)

    def eigenfunctions(self, Z: np.ndarray) -> np.ndarray:
        """phi_i(z_k) for rows z_k of Z: (K, m) -> (K, m) complex."""
        return np.asarray(Z) @ self.left.conj()

    def mode_power(self, Z: np.ndarray, how: str = "mean") -> np.ndarray:
        """|phi_i| over the rows of Z, averaged (``mean``) or at its largest (``max``)."""
        power = np.abs(self.eigenfunctions(Z))
        if how == "mean":
            return power.mean(axis=0)
        if how == "max":
            return power.max(axis=0)
        raise ValueError(f"how must be 'mean' or 'max', got {how!r}")

    def biorthogonality_error(self) -> float:
        """max |W^H V - I|."""
        return float(np.abs(self.left.conj().T @ self.modes - np.eye(len(self.modes))).max())


def spectrum(model: KoopmanModel) -> KoopmanSpectrum:
    """Eigenvalues and right and bi-orthonormal left eigenvectors of ``model.A``."""
    eigenvalues, V = np.linalg.eig(model.A)
    W = np.linalg.solve(V, np.eye(len(V))).conj().T
    return KoopmanSpectrum(eigenvalues, V, W, model.dt)


def conjugate_partner(eigenvalues: np.ndarray, i: int) -> int | None:
    """Index of the complex conjugate of eigenvalue i (None if it is real).

    LAPACK returns the eigenvalues of a real matrix either exactly real or
    in exactly conjugate pairs, so realness is tested exactly.
    """
    lam = eigenvalues[i]
    if lam.imag == 0:
        return None
    distance = np.abs(eigenvalues - np.conj(lam))
    distance[i] = np.inf
    return int(np.argmin(distance))


def output_weighted_power(spec: KoopmanSpectrum, power: np.ndarray,
                          C: np.ndarray) -> np.ndarray:
    """Mode power times the size of the mode in the output, |phi_i| ||C v_i||.

    A mode of large power can be invisible in the measured state x = C z
    (the delay slots of a lifted state cancel in it); weighting by ||C v_i||
    ranks the modes by how much of x they carry.
    """
    power = np.asarray(power, dtype=float)
    if power.shape != spec.eigenvalues.shape:
        raise ValueError(f"power must have shape {spec.eigenvalues.shape}, got {power.shape}")
    if C.shape[1] != len(spec.modes):
        raise ValueError(f"C must have {len(spec.modes)} columns, got {C.shape}")
    return power * np.linalg.norm(C @ spec.modes, axis=0)


def select_modes(spec: KoopmanSpectrum, power: np.ndarray, count: int) -> np.ndarray:
    """Indices of the ``count`` most powerful modes, closed under conjugate pairs.

    When the last pick is one half of a pair its partner joins, so the
    selection can hold count + 1 modes.
    """
    if not 1 <= count <= len(power):
        raise ValueError(f"count must be in [1, {len(power)}], got {count}")
    chosen: list[int] = []
    for i in np.argsort(-np.asarray(power), kind="stable"):
        if len(chosen) >= count:
            break
        if i in chosen:
            continue
        chosen.append(int(i))
        partner = conjugate_partner(spec.eigenvalues, i)
        if partner is not None and partner not in chosen:
            chosen.append(partner)
    return np.array(chosen)


@dc.dataclass
class ReducedModel:
    """Real reduced model psi+ = A psi + B u, x = C psi, psi = P z, z ~ T psi.

    Attributes:
        A, B, C: the reduced real matrices.
        projection: P (r, m), lifted state to reduced coordinates.
        basis: T (r columns, m x r), reduced coordinates back to the lifted state.
        modes: indices of the kept modes in the spectrum.
        observables, dt: of the full model.
    """

    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    projection: np.ndarray
    basis: np.ndarray
    modes: np.ndarray
    observables: object
    dt: float

    @property
    def order(self) -> int:
        return self.A.shape[0]

    def one_step(self, episodes):
        """As KoopmanModel.one_step, through the reduced coordinates."""
        Z, Zn, U, _ = snapshot_matrices(episodes, self.observables)
        psi = Z @ self.projection.T
        full_C = self.observables.output_matrix(self.C.shape[0])
        return (psi @ self.A.T + U @ self.B.T) @ self.C.T, Zn @ full_C.T, Z @ full_C.T

    def simulate_episode(self, episode):
        d = self.observables.delays
        psi = self.projection @ self.observables.lift_history(episode.states[:d + 1])
        out = [self.C @ psi]
        for u in episode.inputs[d:-1]:
            psi = self.A @ psi + self.B @ u
            out.append(self.C @ psi)
        return np.array(out), episode.states[d:]


PROJECTIONS = ("biorthogonal", "least_squares", "pseudo_inverse")


def reduce_model(model: KoopmanModel, spec: KoopmanSpectrum, modes,
                 projection: str = "biorthogonal") -> ReducedModel:
    """The real reduced model on ``modes`` (indices, closed under conjugate pairs).

    ``projection`` picks the lift z -> psi (module docstring); A~ and B~
    are the modal ones either way.
    """
    if projection not in PROJECTIONS:
        raise ValueError(f"projection must be one of {PROJECTIONS}, got {projection!r}")
    modes = [int(i) for i in modes]
    lam, V, W = spec.eigenvalues, spec.modes, spec.left
    A_blocks, P_rows, T_cols = [], [], []
    done = set()
    for i in modes:
        if i in done:
            continue
        partner = conjugate_partner(lam, i)
        if partner is None:
            A_blocks.append(np.array([[lam[i].real]]))
            P_rows.append(W[:, i].conj().real[None])
            T_cols.append(V[:, i].real[:, None])
            done.add(i)
            continue
        if partner not in modes:
            raise ValueError(f"mode {i} is kept without its conjugate partner {partner}")
        if lam[i].imag < 0:
            i = partner
        s, w = lam[i].real, lam[i].imag
        A_blocks.append(np.array([[s, w], [-w, s]]))
        wh = W[:, i].conj()
        P_rows.append(np.stack([2 * wh.real, -2 * wh.imag]))
        T_cols.append(np.stack([V[:, i].real, V[:, i].imag], axis=1))
        done.update((i, partner))
    r = sum(b.shape[0] for b in A_blocks)
    A = np.zeros((r, r))
    at = 0
    for b in A_blocks:
        A[at:at + len(b), at:at + len(b)] = b
        at += len(b)
    P = np.concatenate(P_rows)
    T = np.concatenate(T_cols, axis=1)
    B = P @ model.B
    if projection in ("least_squares", "pseudo_inverse"):
        P = np.linalg.pinv(T)
    if projection == "pseudo_inverse":
        A, B = P @ model.A @ T, P @ model.B
    return ReducedModel(A, B, model.C @ T, P, T, np.array(sorted(done)), model.observables,
                        model.dt)
