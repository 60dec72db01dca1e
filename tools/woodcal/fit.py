"""Least squares on the log moduli residuals (scipy), sensitivities, the trade-off front.

Bounds (BOUNDS, one place): the radial cell size profile within the paper's table
(Wittel et al., cell wall table: radial size l_R 12-40 um); the tangential size
(l_T = 30 um) is not fitted (Params.cell_size_um). E_c within 5-40 GPa (the table's
transverse wall modulus is 10 GPa, the paper's choice 11 GPa, the wall along the fibre
~35-40 GPa: a wider range would make E_c a free scale factor without a measured limit).
theta (graded: with h/l fixed, the one T shape parameter s/h) 2-45 deg: convex cells
with inclined walls neither flat nor steeper than the regular cell's; h/l (regular)
0.5-4. The wall thickness is no parameter: it follows from the measured density (eq. 5)
and the local cell, and is reported against the table's 1.6-5 um.
"""
import math

import numpy as np

from woodspec.errors import SpecimenError

from .model import KEYS, fit_params, ring_moduli, sizes_for_columns, with_values

TABLE_RADIAL_UM = (12.0, 40.0)      # Wittel et al., cell wall table, radial size l_R
TABLE_WALL_UM = (1.6, 5.0)          # same table, wall thickness t (reported, not fitted)
BOUNDS = dict(h_over_l=(0.5, 4.0), theta_deg=(2.0, 45.0), Ec=(5.0e6, 4.0e7),  # Ec: 1e3 Pa
              d_early=TABLE_RADIAL_UM, d_late=TABLE_RADIAL_UM)


def _values(p, names):
    def one(n):
        return {"d_early": p.radial_size_um[0], "d_late": p.radial_size_um[1],
                "size_ratio": p.radial_size_um[1] / p.radial_size_um[0]}.get(n, getattr(p, n, None))
    return np.array([one(n) for n in names], float)


def residuals(p, target, keys=KEYS):
    m = ring_moduli(p)[0]
    return np.array([math.log(m[k] / target[k]) for k in keys]), m


def _gaps_per_ring(base):
    """r -> exact number of gaps of one ring for the size profile (1, r) (the quadrature
    of graded.ring_columns, with eq. 5 evaluated once)."""
    from woodspec.graded import RadialProfile
    from woodspec.rings import RingFunction
    ring = RingFunction(base.rho_min, base.ring_a, base.ring_b, base.ring_c)
    x = np.linspace(0.0, 1.0, 20001)
    f = 1.0 - RadialProfile(1.0, 0.0).size(ring, x)      # the profile's ring fraction
    W, dx = base.ring_width_mm * 1e3, np.diff(x)

    def gaps(r):
        g = 2.0 / (1.0 + (r - 1.0) * f)
        return W * float(np.sum(0.5 * (g[1:] + g[:-1]) * dx))
    return gaps


def ratio_bounds(base, n_columns, sizes=TABLE_RADIAL_UM):
    """Interval of the size ratio late/early (<= 1: latewood cells not larger) for which a
    ring of n_columns gaps has both radial sizes within ``sizes``, or None. At fixed
    column count d_early falls and d_late rises with the ratio (monotone), so each bound
    is one root."""
    from scipy.optimize import brentq
    lo_um, hi_um = sizes
    n_of = _gaps_per_ring(base)

    def de(r):
        return n_of(r) / n_columns

    def dl(r):
        return r * n_of(r) / n_columns
    r_min, r_max = 1e-3, 1.0
    if de(r_max) > hi_um or dl(r_max) < lo_um or de(r_min) < lo_um:
        return None
    lo = max(r_min if de(r_min) <= hi_um else brentq(lambda r: de(r) - hi_um, r_min, r_max, xtol=1e-13),
             r_min if dl(r_min) >= lo_um else brentq(lambda r: dl(r) - lo_um, r_min, r_max, xtol=1e-13))
    hi = r_max
    if dl(r_max) > hi_um:
        hi = brentq(lambda r: dl(r) - hi_um, r_min, r_max, xtol=1e-13)
    if de(r_max) < lo_um:
        hi = min(hi, brentq(lambda r: de(r) - lo_um, r_min, r_max, xtol=1e-13))
    lo, hi = lo * (1 + 1e-9), hi * (1 - 1e-9)          # strictly inside after round-off
    return (lo, hi) if lo < hi else None


def _fit(base, target, names, wts, n_columns, x_start=None):
    from scipy.optimize import least_squares
    bounds = dict(BOUNDS)
    if n_columns is not None:
        bounds["size_ratio"] = ratio_bounds(base, n_columns)
    lo = np.log([bounds[n][0] for n in names])
    hi = np.log([bounds[n][1] for n in names])
    x0 = np.log(_values(base, names)) if x_start is None else x_start
    x0 = np.clip(x0, lo + 1e-9 * (hi - lo), hi - 1e-9 * (hi - lo))

    def f(x):
        return wts * residuals(with_values(base, names, np.exp(x), n_columns), target)[0]
    res = least_squares(f, x0, bounds=(lo, hi), diff_step=1e-4, xtol=1e-10, ftol=1e-12)
    return with_values(base, names, np.exp(res.x), n_columns), res


def feasible_columns(base):
    """Even column counts of one ring whose radial sizes can lie within the table."""
    W = base.ring_width_mm * 1e3
    lo_um, hi_um = TABLE_RADIAL_UM
    Ns = range(2 * int(math.floor(W / hi_um)), 2 * int(math.ceil(W / lo_um)) + 1, 2)
    return [N for N in Ns if N >= 4 and ratio_bounds(base, N) is not None]


def calibrate(base, target, names=None, weights=None, columns=None, coarse=8):
    """Fit the parameters ``names`` of Params ``base`` to the target moduli (MPa). Graded:
    theta, Ec and the size ratio late/early (bounded so that both radial sizes stay in
    the table) at fixed column counts; the count is searched outside the least squares
    (it would make the moduli jump): ``columns`` (a list) or every ``coarse``-th feasible
    count, then a walk by 2 from the best while the cost falls; a count whose fit meets a
    lattice without graded walls (SpecimenError) is skipped. Returns (params, moduli, scipy
    result), the result with ``.n_columns``, ``.scan`` [(count, cost)] and ``.failed`` (counts)."""
    names = names or fit_params(base.graded)
    wts = np.ones(len(KEYS)) if weights is None else np.asarray(weights, float)
    if "size_ratio" not in names:
        p, res = _fit(base, target, names, wts, None)
        res.n_columns, res.scan, res.failed = None, [], []
        return p, ring_moduli(p)[0], res
    feas = feasible_columns(base)
    if not feas:
        raise ValueError("no column count of the ring has radial sizes within the table")
    done, failed = {}, []

    def run(N):
        if N not in done and N not in failed and N in feas:
            try:
                done[N] = _fit(base, target, names, wts, N)
            except SpecimenError:            # no walls give every cell eq. 5 on the fit's path
                failed.append(N)
        return done.get(N)
    todo = list(columns) if columns else feas[::coarse] + [feas[-1]]
    for N in todo:
        run(N)
    if not done:
        raise ValueError(f"none of the column counts {todo} is feasible within the table"
                         + (f" (no graded walls at {failed})" if failed else ""))
    if not columns:                          # walk from the best count while the cost falls
        for step in (2, -2):
            N = min(done, key=lambda n: done[n][1].cost)
            while run(N + step) is not None and done[N + step][1].cost < done[N][1].cost:
                N += step
    N = min(done, key=lambda n: done[n][1].cost)
    p, res = done[N]
    res.n_columns = N
    res.scan = sorted((n, float(r.cost)) for n, (_, r) in done.items())
    res.failed = sorted(failed)
    return p, ring_moduli(p)[0], res


def sensitivities(p, names=None, h=5e-3):
    """d ln(modulus) / d ln(parameter) by central differences (rows: KEYS)."""
    names = names or fit_params(p.graded)
    x = np.log(_values(p, names))
    N = None
    if p.graded:
        from woodspec.graded import graded_lattice_of
        N = graded_lattice_of(p)[0].N
    S = np.zeros((len(KEYS), len(names)))
    for j in range(len(names)):
        mp = ring_moduli(with_values(p, names, np.exp(x + h * np.eye(len(x))[j]), N))[0]
        mm = ring_moduli(with_values(p, names, np.exp(x - h * np.eye(len(x))[j]), N))[0]
        S[:, j] = [(math.log(mp[k]) - math.log(mm[k])) / (2 * h) for k in KEYS]
    return S, names


def trade_off(base, target, key, weights=(0.3, 1.0, 3.0, 10.0), columns=None):
    """Best front of the residuals: refit with the weight of ``key`` varied."""
    rows = []
    i = KEYS.index(key)
    for w in weights:
        wt = np.ones(len(KEYS))
        wt[i] = w
        p, m, _ = calibrate(base, target, weights=wt, columns=columns)
        rows.append((w, p, m))
    return rows
