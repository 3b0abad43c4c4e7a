"""The dense output of :func:`.radau.radau_iia`: each step's cubic collocation polynomial, evaluated in numpy.

scipy's ``RadauDenseOutput`` (Hairer & Wanner, *Solving Ordinary Differential Equations II*, 1996, sec. IV.8:
the collocation polynomial through the step's start and its three stages), for all the steps at once and for
arrays of times. numpy only: reading a solution imports no numba.
"""

from __future__ import annotations

import numpy as np


class Dense:
    """The solution over [ts[0], ts[-1]] from the steps' boundaries ``ts`` (n + 1), the states ``ys`` there
    (n + 1, m) and the steps' coefficients ``Qs`` (n, m, 3), as :func:`.radau.radau_iia` returns them:
    ``sol(t)`` -> (m, ...) for times ``t`` of any shape (outside the steps, the first or last polynomial)."""

    def __init__(self, ts, ys, Qs):
        self.ts, self.ys, self.Qs = ts, ys, Qs

    def __call__(self, t):
        t = np.asarray(t, dtype=float)
        flat = t.ravel()
        i = np.clip(np.searchsorted(self.ts, flat, side="right") - 1, 0, len(self.Qs) - 1)
        h = self.ts[i + 1] - self.ts[i]
        x = (flat - self.ts[i]) / h
        Q = self.Qs[i]
        out = self.ys[i].T + Q[:, :, 0].T * x + Q[:, :, 1].T * x**2 + Q[:, :, 2].T * x**3
        return out.reshape((self.ys.shape[1],) + t.shape)
