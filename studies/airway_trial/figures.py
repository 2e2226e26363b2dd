"""The figure of the ``airway-trial`` study."""

from pathlib import Path

import numpy as np

from studies.plotting import new_figure, save
from studies.report import Figure


def trial_figure(out_dir: Path, curve: np.ndarray, gaps_trad_pp, gaps_device_pp,
                 power_goal: float = 0.8) -> Figure:
    """Power against the trial's size, and the provider gap per arm over the replicates.

    Args:
        curve: rows of (attempts per arm, power).
        gaps_trad_pp, gaps_device_pp: expert minus novice first-pass success (pp), one per
            replicated trial.
    """
    fig, axs = new_figure(2, 1, width=4.8, height=3.4)
    ax = axs[0][0]
    ax.plot(curve[:, 0], curve[:, 1], "o-")
    ax.axhline(power_goal, color="k", ls="--", lw=0.8)
    ax.set_xlabel("attempts per arm")
    ax.set_ylabel("power (McNemar)")
    ax = axs[0][1]
    ax.hist(gaps_trad_pp, bins=15, alpha=0.6, label="traditional")
    ax.hist(gaps_device_pp, bins=15, alpha=0.6, label="device")
    ax.set_xlabel("expert minus novice first-pass success (pp)")
    ax.legend(fontsize=7)
    return save(fig, out_dir, "trial.png",
                "The emulated trial: power against size, and the provider gap with "
                "traditional tools and with the device")
