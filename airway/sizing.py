"""Device sizes for design 1: contiguous depth windows over the ITG distribution (Fig. 5.2)."""

import numpy as np

from plants.common.validation import require_positive


def tile_centers(itg_cm: np.ndarray, half_window_cm: float, sizes: int = 3) -> np.ndarray:
    """Centres (cm) of ``sizes`` abutting windows of +/- ``half_window_cm`` that cover most draws.

    The windows tile [c - w, c + w] without gaps; the offset of the tiling is
    the one that covers the largest share of ``itg_cm``.
    """
    half = float(require_positive("half_window_cm", half_window_cm))
    x = np.sort(np.asarray(itg_cm, float))
    span = 2 * half * sizes
    # the best tiling's lower edge lies at one of the draws
    lows = x[x <= x[-1]]
    covered = np.searchsorted(x, lows + span, side="right") - np.arange(lows.size)
    low = lows[int(np.argmax(covered))]
    return low + half * (2 * np.arange(sizes) + 1)


def coverage(itg_cm: np.ndarray, centers_cm, half_window_cm: float) -> float:
    """Share of ``itg_cm`` within +/- ``half_window_cm`` of some centre."""
    x = np.asarray(itg_cm, float)[:, None]
    return float(np.mean(np.any(np.abs(x - np.asarray(centers_cm)[None, :]) <= half_window_cm,
                                axis=1)))


def nearest_size(sizes: dict[str, float], itg_cm: float) -> str:
    """The size whose centre is closest to ``itg_cm``."""
    return min(sizes, key=lambda name: abs(sizes[name] - itg_cm))
