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


def spread_coverage(itg_cm: np.ndarray, spread_factors, half_window_cm: float,
                    sizes: int = 3) -> np.ndarray:
    """Coverage of re-tiled sizes as the ITG distribution is widened about its mean.

    Args:
        itg_cm: ITG draws (cm).
        spread_factors: factors applied to each draw's distance from the mean.
        half_window_cm: half width of a size's window (cm).
        sizes: number of sizes tiled.

    Returns:
        An (n, 2) array: the spread's SD (cm) and the coverage of ``sizes``
        windows tiled anew over the widened draws.
    """
    x = np.asarray(itg_cm, float)
    mean = x.mean()
    curve = []
    for f in spread_factors:
        scaled = mean + f * (x - mean)
        curve.append((f * x.std(), coverage(scaled, tile_centers(scaled, half_window_cm, sizes),
                                            half_window_cm)))
    return np.array(curve)


def largest_covered_sd(curve: np.ndarray, target: float) -> float:
    """The largest SD (cm) of a ``spread_coverage`` curve whose coverage reaches ``target``.

    NaN when no spread reaches it.
    """
    ok = curve[curve[:, 1] >= target, 0]
    return float(ok.max()) if ok.size else float("nan")
