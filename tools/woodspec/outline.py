"""The specimen outline: the rectangle along the loading axis x with an optional edge
notch, and which nodes and walls it keeps (um)."""
from dataclasses import dataclass
import math

import numpy as np


@dataclass(frozen=True)
class Outline:
    """Rectangle [0, L] x [0, W] (um) with an optional edge notch from y = 0 at x = L/2."""
    L: float
    W: float
    notch_depth: float = 0.0
    notch_width: float = 0.0
    notch_shape: str = "round"

    @property
    def center(self):
        return np.array([0.5 * self.L, 0.5 * self.W])

    @property
    def tip(self):
        """Notch tip (deepest point of the notch)."""
        return np.array([0.5 * self.L, self.notch_depth])

    def in_notch(self, p):
        p = np.asarray(p)
        x, y = p[..., 0] - 0.5 * self.L, p[..., 1]
        if self.notch_depth <= 0:
            return np.zeros(x.shape, bool)
        r = 0.5 * self.notch_width
        if self.notch_shape == "straight":
            return (np.abs(x) < r) & (y < self.notch_depth)
        yc = self.notch_depth - r
        return ((np.abs(x) < r) & (y < yc)) | (x * x + (y - yc) ** 2 < r * r)

    def segment_hits_notch(self, pa, pb):
        """True for segments pa-pb that pass through the (open) notch region: exact
        slab clipping (Liang-Barsky) for the slot and segment-circle distance for
        the rounded tip."""
        xa, ya = pa[:, 0] - 0.5 * self.L, pa[:, 1]
        dx, dy = pb[:, 0] - pa[:, 0], pb[:, 1] - pa[:, 1]
        if self.notch_depth <= 0:
            return np.zeros(len(xa), bool)
        r = 0.5 * self.notch_width
        ytop = self.notch_depth if self.notch_shape == "straight" else self.notch_depth - r
        t_lo = np.zeros(len(xa))
        t_hi = np.ones(len(xa))
        ok = np.ones(len(xa), bool)
        with np.errstate(divide="ignore", invalid="ignore"):
            for alpha, beta in ((xa - r, dx), (-xa - r, -dx), (ya - ytop, dy)):
                # alpha + beta t < 0
                tc = -alpha / beta
                ok &= (beta != 0) | (alpha < 0)
                t_hi = np.where(beta > 0, np.minimum(t_hi, tc), t_hi)
                t_lo = np.where(beta < 0, np.maximum(t_lo, tc), t_lo)
        hit = ok & (t_lo < t_hi)
        if self.notch_shape == "round":
            cy = ytop
            ex, ey = xa, ya - cy
            dd = dx * dx + dy * dy
            t = np.clip(-(ex * dx + ey * dy) / np.where(dd > 0, dd, 1.0), 0.0, 1.0)
            hit |= (ex + t * dx) ** 2 + (ey + t * dy) ** 2 < r * r
        return hit

    def inside(self, p):
        p = np.asarray(p)
        x, y = p[..., 0], p[..., 1]
        return (x >= 0) & (x <= self.L) & (y >= 0) & (y <= self.W) & ~self.in_notch(p)

    @property
    def area(self):
        a = self.L * self.W
        if self.notch_depth > 0:
            r = 0.5 * self.notch_width
            if self.notch_shape == "straight":
                a -= self.notch_width * self.notch_depth
            else:
                a -= self.notch_width * (self.notch_depth - r) + 0.5 * math.pi * r * r
        return a
