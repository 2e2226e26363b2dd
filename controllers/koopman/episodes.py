"""Episodes: the unit of training data for the Koopman models.

An episode is one uninterrupted record at a fixed rate: states x[k] (T, n),
inputs u[k] (T, p) with x[k+1] following from x[k] under u[k], and
optionally a mask of settled samples (x[k] at rest under the held u[k]) and
the index of the held step each sample belongs to. Lifting and snapshot
pairs never reach across two episodes.
"""

import dataclasses as dc

import numpy as np


@dc.dataclass
class Episode:
    """One record of states and inputs.

    Attributes:
        states: (T, n) measured states (for the arms, marker coordinates in m).
        inputs: (T, p) inputs; inputs[k] acts between states[k] and states[k+1].
        settled: (T,) bool, states[k] settled under inputs[k] (static data);
            None: no sample is settled.
        step: (T,) int, which held step each sample belongs to; None: one step.
        name: a label for messages.
    """

    states: np.ndarray
    inputs: np.ndarray
    settled: np.ndarray | None = None
    step: np.ndarray | None = None
    name: str = "episode"

    def __post_init__(self):
        self.states = _finite_2d(f"{self.name}.states", self.states)
        self.inputs = _finite_2d(f"{self.name}.inputs", self.inputs)
        T = len(self.states)
        if len(self.inputs) != T:
            raise ValueError(f"{self.name}: inputs have {len(self.inputs)} samples but states "
                             f"have {T} (off by {len(self.inputs) - T:+d})")
        for key in ("settled", "step"):
            value = getattr(self, key)
            if value is None:
                continue
            value = np.asarray(value)
            if value.shape != (T,):
                raise ValueError(f"{self.name}.{key} must have shape ({T},), got {value.shape}")
            setattr(self, key, value.astype(bool if key == "settled" else int))

    @property
    def length(self) -> int:
        return len(self.states)

    @property
    def state_dim(self) -> int:
        return self.states.shape[1]

    @property
    def input_dim(self) -> int:
        return self.inputs.shape[1]

    def head(self, samples: int) -> "Episode":
        """The first ``samples`` samples."""
        return Episode(self.states[:samples], self.inputs[:samples],
                       None if self.settled is None else self.settled[:samples],
                       None if self.step is None else self.step[:samples], self.name)


def _finite_2d(name: str, value) -> np.ndarray:
    array = np.asarray(value, dtype=float)
    if array.ndim == 1:
        array = array[:, None]
    if array.ndim != 2:
        raise ValueError(f"{name} must be a (T, dim) array, got shape {array.shape}")
    bad = ~np.isfinite(array)
    if bad.any():
        rows = np.unique(np.nonzero(bad)[0])
        raise ValueError(f"{name} has {bad.sum()} NaN or infinite entries (first at sample "
                         f"{rows[0]}, {len(rows)} samples affected)")
    return array


def check_episodes(episodes) -> tuple[int, int]:
    """Validates a list of episodes; returns their common (state dim, input dim)."""
    episodes = list(episodes)
    if not episodes:
        raise ValueError("episodes must hold at least one Episode, got none")
    for e in episodes:
        if not isinstance(e, Episode):
            raise ValueError(f"episodes must be Episode objects, got {type(e).__name__}")
    n, p = episodes[0].state_dim, episodes[0].input_dim
    for e in episodes[1:]:
        if (e.state_dim, e.input_dim) != (n, p):
            raise ValueError(f"{e.name} has state/input dims ({e.state_dim}, {e.input_dim}), "
                             f"{episodes[0].name} has ({n}, {p})")
    return n, p


def split_samples(episodes, samples: int, min_length: int = 2) -> list[Episode]:
    """The first ``samples`` samples over the episodes in order (a training budget).

    A last piece shorter than ``min_length`` is dropped (too short for a snapshot pair).
    """
    out, left = [], int(samples)
    for e in episodes:
        if left <= 0:
            break
        if min(left, e.length) >= min_length:
            out.append(e.head(min(left, e.length)))
        left -= e.length
    return out


def skip_samples(episodes, samples: int) -> list[Episode]:
    """What ``split_samples`` leaves: the episodes after their first ``samples`` samples."""
    out, left = [], int(samples)
    for e in episodes:
        if left >= e.length:
            left -= e.length
            continue
        start, left = left, 0
        out.append(Episode(e.states[start:], e.inputs[start:],
                           None if e.settled is None else e.settled[start:],
                           None if e.step is None else e.step[start:], e.name))
    return out


def from_arm_record(record: dict, states: str = "markers", name: str = "arm") -> Episode:
    """An Episode from a soft-arm training record (``plants.arm.training``).

    In such a record, ``markers[k]`` is the sample the sensor took at the
    start of the k-th period and ``inputs[k]`` is held over that period, so
    ``inputs[k]`` carries ``markers[k]`` to ``markers[k + 1]``: the rows line
    up as they are. A sample is settled when the record marks its input
    settled.
    """
    settled = record.get("settled")
    step = record.get("step")
    return Episode(np.asarray(record[states], dtype=float),
                   np.asarray(record["inputs"], dtype=float), settled, step, name)
