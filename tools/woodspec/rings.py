"""Annual-ring density function (Wittel et al., eq. 5) and its calibration.

    rho*(x) = rho_min (1 + 2 a x^b exp(c x)),   0 <= x < 1,

x = relative position within the ring, measured from the ring interface (start of
the earlywood) along R.  Densities in kg/m^3.
"""
from dataclasses import dataclass, asdict
import math

import numpy as np

# Calibration targets of the defaults (spruce, Wittel et al. section 2(a) and the
# brief): minimum (first earlywood) density, maximum (last latewood) density,
# ring-mean density, and the shape exponent b.
CALIB_RHO_MIN = 300.0
CALIB_RHO_MAX = 1000.0
CALIB_RHO_MEAN = 500.0
CALIB_B = 2.0


def _shape_integral(b, c):
    """int_0^1 x^b exp(c x) dx."""
    from scipy.integrate import quad
    val, _ = quad(lambda x: x ** b * math.exp(c * x), 0.0, 1.0, epsabs=0, epsrel=1e-13, limit=200)
    return val


@dataclass(frozen=True)
class RingFunction:
    rho_min: float
    a: float
    b: float
    c: float

    def density(self, x):
        """Eq. 5, kg/m^3."""
        x = np.asarray(x, dtype=float)
        return self.rho_min * (1.0 + 2.0 * self.a * np.power(x, self.b) * np.exp(self.c * x))

    def mean(self):
        """Ring-mean density int_0^1 rho*(x) dx (kg/m^3)."""
        return self.rho_min * (1.0 + 2.0 * self.a * _shape_integral(self.b, self.c))

    def segment_moments(self, u0, u1, n=24):
        """(M0, M1) = int rho* du and int rho* (u - u0) / (u1 - u0) du over segments
        0 <= u0 < u1 <= 1 of one ring (arrays): the density moments of cells whose width
        is linear in u. Gauss-Legendre of order n (x^b exp(c x) is analytic inside the
        segment); on segments starting at the interface (u0 = 0) Gauss-Jacobi with the
        weight u^b, so that the x^b of a non-integer b is integrated exactly too."""
        from scipy.special import roots_jacobi, roots_legendre
        u0, u1 = np.broadcast_arrays(np.asarray(u0, float), np.asarray(u1, float))
        D = u1 - u0
        tl, wl = roots_legendre(n)
        tj, wj = roots_jacobi(n, 0.0, self.b)
        at0 = u0 == 0.0
        v = np.where(at0[..., None], 0.5 * (1.0 + tj), 0.5 * (1.0 + tl))   # (.., n) in [0, 1]
        u = u0[..., None] + D[..., None] * v
        shape = np.where(at0[..., None], np.exp(self.c * u) * (0.5 * D[..., None]) ** self.b * wj,
                         np.power(u, self.b) * np.exp(self.c * u) * wl) * (0.5 * D[..., None])
        s0, s1 = shape.sum(-1), (shape * v).sum(-1)
        k = 2.0 * self.a * self.rho_min
        return self.rho_min * D + k * s0, 0.5 * self.rho_min * D + k * s1

    def extremes(self):
        """(min, max) of rho* over 0 <= x <= 1 (exact: endpoints and the stationary
        point x = -b/c of x^b e^{cx})."""
        xs = [0.0, 1.0]
        if self.c != 0 and 0.0 < -self.b / self.c < 1.0:
            xs.append(-self.b / self.c)
        r = self.density(np.array(xs))
        return float(r.min()), float(r.max())

    def zone_means(self, x_split=0.8, n=200000):
        """Mean density of 0 <= x < x_split ('earlywood' side) and x_split <= x < 1."""
        x = (np.arange(n) + 0.5) / n
        r = self.density(x)
        return float(r[x < x_split].mean()), float(r[x >= x_split].mean())

    def as_dict(self):
        return asdict(self)


def calibrate(rho_min=CALIB_RHO_MIN, rho_max=CALIB_RHO_MAX, rho_mean=CALIB_RHO_MEAN, b=CALIB_B):
    """Ring function with rho*(0) = rho_min, rho*(1) = rho_max and ring mean rho_mean
    for a given exponent b: solves for (a, c).

    With M = rho_max/rho_min - 1 and m = rho_mean/rho_min - 1 the conditions are
    2 a e^c = M and 2 a int x^b e^{cx} dx = m, i.e.
    g(c) = int_0^1 x^b e^{c (x-1)} dx = m / M, and g is strictly decreasing in c,
    so the root is unique (bisection/brentq)."""
    from scipy.optimize import brentq
    if not (0 < rho_min < rho_mean < rho_max):
        raise ValueError("calibration needs 0 < rho_min < rho_mean < rho_max")
    if b <= 0:
        raise ValueError("calibration needs b > 0")
    M = rho_max / rho_min - 1.0
    m = rho_mean / rho_min - 1.0
    target = m / M
    # g(c) in (0, inf): g -> 1/(b+1) at c = 0, -> 0 for c -> inf, -> inf for c -> -inf
    def g(c):
        return _shape_integral(b, c) * math.exp(-c) - target
    lo, hi = -1.0, 1.0
    while g(lo) < 0:
        lo *= 2.0
        if lo < -1e4:
            raise ValueError("ring calibration failed (no root)")
    while g(hi) > 0:
        hi *= 2.0
        if hi > 1e4:
            raise ValueError("ring calibration failed (no root)")
    c = brentq(g, lo, hi, xtol=1e-15, rtol=4 * np.finfo(float).eps, maxiter=500)
    a = M / (2.0 * math.exp(c))
    return RingFunction(rho_min=float(rho_min), a=float(a), b=float(b), c=float(c))


# Defaults: calibrate() of the targets above, rounded to 4 decimals (the test
# suite checks that calibrate() reproduces them and that the mean is 500 kg/m^3).
DEFAULT_RING = RingFunction(rho_min=CALIB_RHO_MIN, a=0.6110, b=CALIB_B, c=0.6469)


SNAP = 1e-9


def ring_position(points, origin, normal_angle, ring_width, phase=0.0):
    """Relative ring position x in [0, 1) of ``points`` (n, 2).

    Ring interfaces are the lines (P - origin) . n = (k - phase) * ring_width with
    n = (cos(normal_angle), sin(normal_angle)) the growth (R) direction of the
    rings; ``phase`` is the value of x at ``origin``."""
    n = np.array([math.cos(normal_angle), math.sin(normal_angle)])
    u = (np.asarray(points) - np.asarray(origin)) @ n
    x = u / ring_width + phase
    x = x - np.floor(x)
    # points on an interface (to 1e-9 of a ring, i.e. round-off) start the next
    # ring: x = 0, so lattice rows that fall exactly on an interface are assigned
    # consistently instead of by the sign of the round-off
    x[(x < SNAP) | (x > 1.0 - SNAP)] = 0.0
    return x
