"""Least squares on the log moduli residuals (scipy), sensitivities, the trade-off front."""
import math

import numpy as np

from .model import KEYS, fit_params, ring_moduli, with_values

BOUNDS = dict(h_over_l=(0.5, 4.0), theta_deg=(2.0, 45.0), Ec=(1.0e6, 4.0e7), Gc=(2.0e5, 2.0e7),  # 1e3 Pa
              d_early=(15.0, 80.0), d_late=(5.0, 30.0), size_ratio=(0.1, 1.0))


def _values(p, names):
    def one(n):
        if n == "Gc" and p.Gc is None:
            return 0.5 * p.Ec
        return {"d_early": p.radial_size_um[0], "d_late": p.radial_size_um[1],
                "size_ratio": p.radial_size_um[1] / p.radial_size_um[0]}.get(n, getattr(p, n, None))
    return np.array([one(n) for n in names], float)


def residuals(p, target, keys=KEYS):
    m = ring_moduli(p)[0]
    return np.array([math.log(m[k] / target[k]) for k in keys]), m


def _fit(base, target, names, wts, n_columns):
    from scipy.optimize import least_squares
    lo = np.log([BOUNDS[n][0] for n in names])
    hi = np.log([BOUNDS[n][1] for n in names])
    x0 = np.clip(np.log(_values(base, names)), lo + 1e-9, hi - 1e-9)

    def f(x):
        return wts * residuals(with_values(base, names, np.exp(x), n_columns), target)[0]
    res = least_squares(f, x0, bounds=(lo, hi), diff_step=1e-4, xtol=1e-10, ftol=1e-12)
    return with_values(base, names, np.exp(res.x), n_columns), res


def calibrate(base, target, names=None, weights=None, span=3):
    """Fit the parameters ``names`` of Params ``base`` to the target moduli (MPa); graded:
    theta, Ec and the size ratio late/early at each even column count within ``span``
    steps of the start's, the best one kept. Returns (params, moduli, scipy result)."""
    names = names or fit_params(base.graded)
    wts = np.ones(len(KEYS)) if weights is None else np.asarray(weights, float)
    if "size_ratio" not in names:
        p, res = _fit(base, target, names, wts, None)
        return p, ring_moduli(p)[0], res
    from woodspec.graded import graded_lattice_of
    N0 = graded_lattice_of(base)[0].N
    best = None
    for N in range(max(4, N0 - 2 * span), N0 + 2 * span + 1, 2):
        p, res = _fit(base, target, names, wts, N)
        if best is None or res.cost < best[1].cost:
            best = (p, res)
        elif res.cost > 2 * best[1].cost:
            break
    p, res = best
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


def trade_off(base, target, key, weights=(0.3, 1.0, 3.0, 10.0)):
    """Best front of the residuals: refit with the weight of ``key`` varied."""
    rows = []
    i = KEYS.index(key)
    for w in weights:
        wt = np.ones(len(KEYS))
        wt[i] = w
        p, m, _ = calibrate(base, target, weights=wt)
        rows.append((w, p, m))
    return rows
