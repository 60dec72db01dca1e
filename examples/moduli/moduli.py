#!/usr/bin/python3
"""Moduli table from the raw output of in.moduli.

usage: moduli.py out/moduli_raw.csv OUTDIR  ->  OUTDIR/moduli.csv, OUTDIR/moduli.md

For each lattice, the 2D stiffness C (Voigt, e = (e_RR, e_TT, g_RT)) follows
* from the stored energies e_pot of the four strain cases (V = lx ly depth):
  C11 = 2 e_xx/(V eps^2), C22 = 2 e_yy/(V eps^2), C66 = 2 e_xy/(V g^2),
  C12 = (2 e_bi/(V eps^2) - C11 - C22)/2        (the paper's E = 2 e_pot/(V eps^2));
* independently from the virial stress sigma = -p: C11 = -pxx/eps (xx), C21 = -pyy/eps (xx),
  C22 = -pyy/eps (yy), C12 = -pxx/eps (yy), C66 = -pxy/g (xy).
Moduli from S = C^-1: E_R = 1/S11, E_T = 1/S22, nu_RT = -S12/S11 (strain T / strain R under
a load along R, the convention of eq. 7), G_RT = C66. Stress unit 1e3 Pa -> MPa.

References: tools/beamref.periodic_moduli (exact periodic frame with wall bending,
stretching and shear) for the uniform regular block; for a ring block (either cell
shape) the prediction of tools/woodcal (the exact periodic frame of the block rebuilt
from its parameters, continuous eq. 5 wall thicknesses), and beside it the
exact periodic frame of the data file itself (its walls at their bond types'
thicknesses: the quantisation's share of a deviation); for the regular cell also the
laminate (layers normal to R: e_TT, s_RR, s_RT continuous) of the exact cell solution
at each ring position (neglects the cell-scale coupling between neighbouring layers);
Wittel et al.'s eq. 7 (bending only) at the mean wall thickness; the spruce values.
"""
import csv
import json
import math
import sys
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "tools"))
import beamref  # noqa: E402
from woodspec.lattice import HexLattice  # noqa: E402
from woodspec.rings import RingFunction  # noqa: E402

SPRUCE = dict(E_R=1200.0, E_T=800.0, G_RT=50.0, nu_RT=0.38)   # MPa (Wittel et al. / brief)
KEYS = ["E_R", "E_T", "G_RT", "nu_RT"]


def stiffness(rows):
    r = {row["case"]: row for row in rows}
    eps = float(r["xx"]["eps"])
    V = float(r["xx"]["lx_um"]) * float(r["xx"]["ly_um"]) * float(r["xx"]["depth_um"])
    e = {k: float(v["epot"]) for k, v in r.items()}
    s = lambda c, k: -float(r[c][k]) / float(r[c]["depth_um"]) / eps  # noqa: E731
    c11, c22, c66 = (2 * e[k] / (V * eps * eps) for k in ("xx", "yy", "xy"))
    c12 = 0.5 * (2 * e["bi"] / (V * eps * eps) - c11 - c22)
    Ce = np.array([[c11, c12, 0], [c12, c22, 0], [0, 0, c66]])
    Cs = np.array([[s("xx", "pxx"), s("yy", "pxx"), 0], [s("xx", "pyy"), s("yy", "pyy"), 0],
                   [0, 0, s("xy", "pxy")]])
    return Ce, Cs


def moduli(C):
    S = np.linalg.inv(C)
    return dict(E_R=1e-3 / S[0, 0], E_T=1e-3 / S[1, 1], G_RT=1e-3 * C[2, 2], nu_RT=-S[0, 1] / S[0, 0])


def ref_regular(meta):
    lat, bt = meta["lattice"], meta["bond_types"]
    t = float(np.atleast_1d(bt["thickness_um"])[0])
    m = beamref.periodic_moduli(lat["l_um"], lat["h_um"], math.radians(lat["theta_deg"]), t,
                                E=bt["E"], G=bt["G"], depth=bt["depth_um"])
    return dict(E_R=1e-3 * m["E1"], E_T=1e-3 * m["E2"], G_RT=1e-3 * m["G12"], nu_RT=m["nu12"]), t


def laminate(Cs):
    """Exact effective stiffness of layers normal to x1 (R) with stiffnesses Cs (n,3,3),
    equal volume fractions: e22 (along the interfaces) is uniform, and so are the
    tractions s11, s12; e11, g12 vary from layer to layer."""
    n_, t_ = [0, 2], [1]
    Cnn = Cs[:, n_][:, :, n_]
    Cnt = Cs[:, n_][:, :, t_]
    Ctn = Cs[:, t_][:, :, n_]
    Ctt = Cs[:, t_][:, :, t_]
    iCnn = np.linalg.inv(Cnn)
    A = np.linalg.inv(iCnn.mean(0))                 # s_n = A (<e_n> + B e_t)
    B = (iCnn @ Cnt).mean(0)
    D = (Ctn @ iCnn).mean(0)                        # <s_t> = D s_n + F e_t
    F = (Ctt - Ctn @ iCnn @ Cnt).mean(0)
    # s_n = A <e_n> + A B e_t ;  <s_t> = D A <e_n> + (D A B + F) e_t
    C = np.zeros((3, 3))
    C[np.ix_(n_, n_)] = A
    C[np.ix_(n_, t_)] = A @ B
    C[np.ix_(t_, n_)] = D @ A
    C[np.ix_(t_, t_)] = D @ A @ B + F
    return C


def ref_laminate(meta, n=400):
    lat, bt, rg = meta["lattice"], meta["bond_types"], meta["rings"]
    hl = HexLattice(h=lat["h_um"], l=lat["l_um"], theta=math.radians(lat["theta_deg"]))
    rf = RingFunction(rg["rho_min_kgm3"], rg["a"], rg["b"], rg["c"])
    x = (np.arange(n) + 0.5) / n
    t = hl.thickness(rf.density(x) / meta["parameters"].get("rho_c_kgm3", 1500.0))
    Cs = np.array([beamref.periodic_moduli(hl.l, hl.h, hl.theta, ti, E=bt["E"], G=bt["G"],
                                           depth=bt["depth_um"])["C"] for ti in t])
    return moduli(laminate(Cs)), float(np.mean(t))


def ref_woodcal(meta):
    """woodcal's prediction (model.moduli_of_stiffness of the exact periodic frame with
    continuous eq. 5 walls) for the block rebuilt from its parameters: for a block of
    whole rings (the graded cell shape's) the moduli woodcal fits."""
    from beamref.frame import specimen_stiffness
    from woodcal.model import moduli_of_stiffness
    from woodspec import Params, build
    d = dict(meta["parameters"], calibrate=None)
    if "radial_size_um" in d:
        d["radial_size_um"] = tuple(d["radial_size_um"])
    return moduli_of_stiffness(specimen_stiffness(build(Params(**d)), "continuous"))


def ref_data_frame(data, meta):
    """Exact periodic frame (beamref.frame) of the data file as written: its nodes and
    beams, each beam at its bond type's thickness, the periodic image by minimum image."""
    from beamref.frame import periodic_frame_stiffness
    from woodspec.lammps_io import read_data
    d = read_data(data)
    at, b, bt = d["atoms"], d["bonds"], meta["bond_types"]
    idx = np.full(int(at[:, 0].max()) + 1, -1)
    idx[at[:, 0].astype(np.int64)] = np.arange(len(at))
    pos = at[:, 5:7]
    i, j = idx[b[:, 2]], idx[b[:, 3]]
    L = np.array([d["xbox"][1] - d["xbox"][0], d["ybox"][1] - d["ybox"][0]])
    shift = -L * np.round((pos[j] - pos[i]) / L)
    t = np.asarray(bt["thickness_um"], float)[b[:, 1] - 1]
    C = periodic_frame_stiffness(pos, np.stack([i, j], 1), shift, t, L[0] * L[1], E=bt["E"], G=bt["G"],
                                 depth=bt["depth_um"])
    return moduli(C)


def references(lat, meta, datadir):
    """(reference name, moduli), further rows [(name, moduli)], mean wall thickness."""
    if meta["bond_types"]["walls"][0] == meta["bond_types"]["walls"][1]:
        ref, t = ref_regular(meta)
        return ("beamref exact periodic frame", ref), [], t
    rows = [("beamref exact frame of the data file (quantised walls)", ref_data_frame(datadir / f"{lat}.data", meta))]
    t = float(np.mean(meta["bond_types"]["thickness_um"]))
    if meta["lattice"].get("cell_shape") != "graded":
        lam, t = ref_laminate(meta)
        rows.append(("laminate of beamref exact cells (continuous eq. 5 ring)", lam))
    return ("woodcal prediction (exact frame of the block, continuous walls)", ref_woodcal(meta)), rows, t


def eq7(meta, t):
    lat, bt = meta["lattice"], meta["bond_types"]
    m = beamref.paper_eq7(lat["l_um"], lat["h_um"], math.radians(lat["theta_deg"]), t, Ec=bt["E"])
    return dict(E_R=1e-3 * m["E_R"], E_T=1e-3 * m["E_T"], G_RT=1e-3 * m["G_RT"], nu_RT=m["nu_RT"])


def main(raw, outdir, datadir=None):
    raw, outdir = Path(raw), Path(outdir)
    datadir = Path(datadir) if datadir else raw.resolve().parent.parent
    rows = list(csv.DictReader(open(raw)))
    table = []
    for lat in dict.fromkeys(r["lattice"] for r in rows):
        meta = json.load(open(datadir / f"{lat}.json"))
        Ce, Cs = stiffness([r for r in rows if r["lattice"] == lat])
        me, ms = moduli(Ce), moduli(Cs)
        (refname, ref), more, t = references(lat, meta, datadir)
        asym = abs(Cs[0, 1] - Cs[1, 0]) / abs(Cs[0, 1])
        out = [dict(lattice=lat, method="LAMMPS energy 2 e_pot/(V eps^2)", **me,
                     note=f"C12 from energies {1e-3 * Ce[0, 1]:.4g} MPa"),
                dict(lattice=lat, method="LAMMPS virial stress", **ms, note=f"stress C12/C21 asymmetry {asym:.2e}"),
                dict(lattice=lat, method=refname, **ref),
                *(dict(lattice=lat, method=n, **m) for n, m in more)]
        if meta["lattice"].get("cell_shape") != "graded":
            out.append(dict(lattice=lat, method=f"paper eq. 7 (bending only), w = {t:.3f} um", **eq7(meta, t)))
        for r in out:
            if r["method"] != refname and not r["method"].startswith("paper eq. 7"):
                r["rel_dev_from_ref"] = max(abs(r[q] / ref[q] - 1) for q in KEYS)
        table += out
    table.append(dict(lattice="spruce wood", method="measured (Wittel et al. / brief)", **SPRUCE))
    outdir.mkdir(exist_ok=True)
    with open(outdir / "moduli.csv", "w", newline="") as f:
        w = csv.DictWriter(f, ["lattice", "method", *KEYS, "rel_dev_from_ref", "note"])
        w.writeheader()
        w.writerows(table)
    md = ["| lattice | method | E_R (MPa) | E_T (MPa) | G_RT (MPa) | ν_RT | max rel. dev. from ref. |",
          "|---|---|---|---|---|---|---|"]
    for r in table:
        dev = f"{r['rel_dev_from_ref']:.1e}" if "rel_dev_from_ref" in r else ""
        md.append(f"| {r['lattice']} | {r['method']} | {r['E_R']:.1f} | {r['E_T']:.1f} | "
                  f"{r['G_RT']:.2f} | {r['nu_RT']:.3f} | {dev} |")
    (outdir / "moduli.md").write_text("\n".join(md) + "\n")
    print("\n".join(md))
    return table


if __name__ == "__main__":
    if len(sys.argv) not in (3, 4):
        sys.exit(__doc__)
    main(*sys.argv[1:])
