"""Saving and loading training episodes (NumPy .npz, one file per episode)."""

from pathlib import Path

import numpy as np

EPISODE_KEYS = ("time", "inputs", "markers", "tip", "pressures", "settled", "step")


def save_episode(path: Path, episode: dict, **metadata) -> None:
    """Writes ``episode`` (and scalar metadata such as the seed) to ``path``."""
    missing = [k for k in EPISODE_KEYS if k not in episode]
    if missing:
        raise ValueError(f"episode lacks {missing}")
    arrays = {k: np.asarray(episode[k]) for k in EPISODE_KEYS}
    arrays.update({f"meta_{k}": np.asarray(v) for k, v in metadata.items()})
    np.savez_compressed(path, **arrays)


def load_episode(path: Path) -> tuple[dict, dict]:
    """(episode, metadata) from a file written by ``save_episode``."""
    with np.load(path) as data:
        episode = {k: data[k] for k in EPISODE_KEYS}
        metadata = {k[5:]: data[k].item() for k in data.files if k.startswith("meta_")}
    return episode, metadata
