"""Forward model: woodspec parameters -> moduli of one ring (exact periodic frame)."""
from dataclasses import replace

import numpy as np

from beamref.frame import specimen_stiffness
from woodspec import Params, build

SPRUCE = dict(E_R=1200.0, E_T=800.0, G_RT=50.0, nu_RT=0.38)   # MPa, Wittel et al. / the brief
KEYS = ("E_R", "E_T", "G_RT", "nu_RT")


def fit_params(graded):
    """Names of the fitted Params attributes (with h and s fixed by the cell size and
    the tangential geometry, h/l and theta are one shape parameter in the graded lattice:
    theta is fitted, h/l kept)."""
    return ("theta_deg", "Ec", "size_ratio") if graded else ("h_over_l", "theta_deg", "Ec")


def sizes_for_columns(p, ratio, n_columns):
    """Radial sizes (d_early, d_late = ratio d_early) whose ring holds exactly n_columns
    gaps (size scale 1): the fit then moves no column count, which would make the moduli
    jump (the column count is searched outside the least squares)."""
    from woodspec.graded import RadialProfile, ring_columns
    from woodspec.rings import RingFunction
    ring = RingFunction(p.rho_min, p.ring_a, p.ring_b, p.ring_c)
    X, scale = ring_columns(ring, RadialProfile(1.0, ratio), p.ring_width_mm * 1e3)
    return (len(X) * scale / n_columns, ratio * len(X) * scale / n_columns)


def with_values(base, names, values, n_columns=None):
    """Params with the fitted values set (Gc follows Ec with the base ratio)."""
    kw = {}
    rs = list(base.radial_size_um)
    for n, v in zip(names, values):
        if n == "size_ratio":
            rs = list(sizes_for_columns(base, float(v), n_columns))
        elif n == "d_early":
            rs[0] = float(v)
        elif n == "d_late":
            rs[1] = float(v)
        else:
            kw[n] = float(v)
    if "Ec" in kw and "Gc" not in kw:
        kw["Gc"] = kw["Ec"] * (base.Gc / base.Ec if base.Gc else 0.5)
    return replace(base, radial_size_um=tuple(rs), **kw)


def ring_block(p):
    """The periodic block of one ring (R = x) and the fewest T periods that woodspec allows
    (its size check asks for 3 cells of the reference regular lattice)."""
    from woodspec.lattice import HexLattice
    lat = HexLattice.from_cell_size(p.cell_size_um, p.h_over_l, p.theta_deg)
    width = max(0.11, 3.0001e-3 * max(lat.cell_size_t, lat.a1))
    return replace(p, preset="block", periodic=True, beta_deg=0.0, ring_tilt_deg=0.0,
                   length_mm=p.ring_width_mm, width_mm=width, max_nodes=10 ** 7)


def moduli_of_stiffness(C):
    """MPa (stress unit of LAMMPS units micro: 1e3 Pa)."""
    S = np.linalg.inv(C)
    return dict(E_R=1e-3 / S[0, 0], E_T=1e-3 / S[1, 1], G_RT=1e-3 * C[2, 2], nu_RT=-S[0, 1] / S[0, 0])


def ring_moduli(p, thickness="continuous"):
    """Moduli (MPa) of the lattice of Params p: exact periodic frame of one ring."""
    spec = build(ring_block(p))
    return moduli_of_stiffness(specimen_stiffness(spec, thickness)), spec
