"""CLI: woodcal_cli.py [--cell-shape graded|regular] [--target E_R E_T G_RT NU_RT] [woodspec options]."""
import argparse
import sys

import numpy as np

from woodspec import Params
from .fit import calibrate, sensitivities, trade_off
from .model import KEYS, SPRUCE, fit_params, ring_moduli


def make_parser():
    ap = argparse.ArgumentParser(prog="woodcal", description="Fit the lattice microstructure to target "
                                 "moduli (exact periodic frame of one ring; default target: spruce).")
    ap.add_argument("--cell-shape", choices=["regular", "graded"], default="graded")
    ap.add_argument("--target", type=float, nargs=4, metavar=("E_R", "E_T", "G_RT", "NU_RT"),
                    default=[SPRUCE[k] for k in KEYS], help="MPa, MPa, MPa, -")
    ap.add_argument("--h-over-l", type=float, default=1.5)
    ap.add_argument("--theta", type=float, default=12.0)
    ap.add_argument("--Ec", type=float, default=1.1e7, help="start value, 1e3 Pa")
    ap.add_argument("--radial-size", type=float, nargs=2, default=[40.0, 12.0])
    ap.add_argument("--ring-width", type=float, default=1.0, metavar="MM")
    ap.add_argument("--trade-off", choices=list(KEYS), default=None,
                    help="also print the best front: refits with this modulus' weight varied")
    return ap


def _row(name, m, target):
    return f"{name:<22}" + "".join(f"{m[k]:>10.4g} ({100 * (m[k] / target[k] - 1):+6.1f} %)" for k in KEYS)


def main(argv=None):
    a = make_parser().parse_args(argv)
    target = dict(zip(KEYS, a.target))
    base = Params(preset="block", cell_shape=a.cell_shape, h_over_l=a.h_over_l, theta_deg=a.theta, Ec=a.Ec,
                  radial_size_um=tuple(a.radial_size), ring_width_mm=a.ring_width)
    m0 = ring_moduli(base)[0]
    p, m, res = calibrate(base, target)
    print(f"woodcal: cell shape {a.cell_shape}, fitted {', '.join(fit_params(base.graded))} "
          f"({res.nfev} evaluations, {res.message})")
    print(f"{'':<22}" + "".join(f"{k:>21}" for k in KEYS))
    print(_row("target", target, target))
    print(_row("start", m0, target))
    print(_row("fit", m, target))
    print(f"parameters: h/l = {p.h_over_l:.5g}, theta = {p.theta_deg:.5g} deg, Ec = {p.Ec:.5g} "
          f"(= {p.Ec * 1e-6:.4g} GPa), Gc = Ec/2" + (f", radial size {p.radial_size_um[0]:.5g} -> "
                                                      f"{p.radial_size_um[1]:.5g} um" if p.graded else ""))
    S, names = sensitivities(p)
    print("sensitivities d ln(modulus) / d ln(parameter):")
    print(f"{'':<8}" + "".join(f"{n:>11}" for n in names))
    for k, row in zip(KEYS, S):
        print(f"{k:<8}" + "".join(f"{v:>11.3f}" for v in row))
    args = (f"--cell-shape {a.cell_shape} --h-over-l {p.h_over_l:.6g} --theta {p.theta_deg:.6g} "
            f"--Ec {p.Ec:.6g} --ring-width {a.ring_width:g}")
    if p.graded:
        args += f" --radial-size {p.radial_size_um[0]:.6g} {p.radial_size_um[1]:.6g}"
    print(f"woodspec options: {args}")
    if a.trade_off:
        print(f"trade-off (weight of {a.trade_off} varied):")
        for w, q, mq in trade_off(base, target, a.trade_off):
            print(_row(f"weight {w:g}", mq, target))
    return 0


if __name__ == "__main__":
    sys.exit(main())
