"""Plot helpers the figure modules share."""

from __future__ import annotations

import numpy as np


def deg_axis(ax, top=360, step=45):
    """An x axis of rotor angle in degrees from 0 to ``top``, ticks every ``step``, a light grid."""
    ax.set_xlim(0, top)
    ax.set_xticks(np.arange(0, top + 1, step))
    ax.grid(True, alpha=0.3)
