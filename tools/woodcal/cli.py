"""CLI: woodcal_cli.py [--cell-shape graded|regular] [--target E_R E_T G_RT NU_RT] [options]."""
import argparse
import sys

from woodspec import Params
from .fit import BOUNDS, TABLE_RADIAL_UM, TABLE_WALL_UM, calibrate, sensitivities, trade_off
from .model import KEYS, SPRUCE, fit_params, ring_moduli

TABLE_GC_RATIO = 2.6 / 10.0     # Wittel et al., cell wall table: G_T / E_T of the wall


def make_parser():
    ap = argparse.ArgumentParser(prog="woodcal", description="Fit the lattice microstructure to target "
                                 "moduli (exact periodic frame of one ring; default target: spruce).")
    ap.add_argument("--cell-shape", choices=["regular", "graded"], default="graded")
    ap.add_argument("--target", type=float, nargs=4, metavar=("E_R", "E_T", "G_RT", "NU_RT"),
                    default=[SPRUCE[k] for k in KEYS], help="MPa, MPa, MPa, -")
    ap.add_argument("--weights", type=float, nargs=4, metavar=("W_R", "W_T", "W_G", "W_NU"),
                    default=[1.0, 1.0, 1.0, 1.0], help="weights of the log residuals")
    ap.add_argument("--h-over-l", type=float, default=1.5)
    ap.add_argument("--theta", type=float, default=12.0, help="start value, deg")
    ap.add_argument("--Ec", type=float, default=1.1e7, help="start value, 1e3 Pa")
    ap.add_argument("--Gc-ratio", type=float, default=0.5,
                    help=f"wall G_c / E_c, fixed (0.5: the paper's b = 2a; {TABLE_GC_RATIO:g}: its wall table)")
    ap.add_argument("--radial-size", type=float, nargs=2, default=[40.0, 12.0], help="start, um")
    ap.add_argument("--ring-width", type=float, default=1.0, metavar="MM")
    ap.add_argument("--columns", type=int, nargs="+", default=None,
                    help="graded: try only these column counts per ring (default: search all within the table)")
    ap.add_argument("--trade-off", choices=list(KEYS), default=None,
                    help="also print the best front: refits with this modulus' weight varied")
    return ap


def _row(name, m, target):
    return f"{name:<22}" + "".join(f"{m[k]:>10.4g} ({100 * (m[k] / target[k] - 1):+6.1f} %)" for k in KEYS)


def _params_line(p):
    s = f"h/l = {p.h_over_l:.5g}, theta = {p.theta_deg:.5g} deg, Ec = {p.Ec * 1e-6:.4g} GPa, Gc/Ec = {p.Gc / p.Ec:.3g}"
    return s + (f", radial size {p.radial_size_um[0]:.4g} -> {p.radial_size_um[1]:.4g} um" if p.graded else "")


def _at_bounds(p, names):
    """Fitted parameters at a bound of BOUNDS (relative 1e-6)."""
    from .fit import _values
    out = []
    vals = dict(zip(names, _values(p, names)))
    if p.graded:
        vals.update(d_early=p.radial_size_um[0], d_late=p.radial_size_um[1])
    for n, v in vals.items():
        if n in BOUNDS:
            for side, b in zip(("lower", "upper"), BOUNDS[n]):
                if abs(v / b - 1) < 1e-6:
                    out.append(f"{n} = {v:.4g} at its {side} bound")
    return out


def _lattice_lines(spec):
    """The fitted lattice's cell sizes and wall thicknesses against the paper's table."""
    lat, th = spec.meta["lattice"], spec.meta["thickness"]["range_um"]
    lines = [f"wall thickness {th[0]:.3g}-{th[1]:.3g} um (table {TABLE_WALL_UM[0]:g}-{TABLE_WALL_UM[1]:g} um; "
             "follows from the eq. 5 density and the local cell, not fitted)"]
    if lat.get("cell_shape") == "graded":
        rs = lat["radial_size_um"]
        lines.insert(0, f"lattice: radial cell size {rs[0]:.3g}-{rs[1]:.3g} um (table {TABLE_RADIAL_UM[0]:g}-"
                        f"{TABLE_RADIAL_UM[1]:g}), tangential {lat['tangential_size_um']:.3g} um (table 30), "
                        f"{lat['cells_per_ring']} cells per ring (ring width {spec.params.ring_width_mm:g} mm)")
    return lines


def _woodspec_args(p):
    args = (f"--cell-shape {p.cell_shape} --h-over-l {p.h_over_l:.6g} --theta {p.theta_deg:.6g} "
            f"--Ec {p.Ec:.6g} --Gc {p.Gc:.6g} --ring-width {p.ring_width_mm:g}")
    if p.graded:
        args += f" --radial-size {p.radial_size_um[0]:.6g} {p.radial_size_um[1]:.6g}"
    return args


def _report(p, m, res, m0, target, names):
    where = " at the best column count" if res.scan else ""
    print(f"woodcal: cell shape {p.cell_shape}, fitted {', '.join(names)} ({res.nfev} evaluations{where}, "
          f"{res.message})")
    print(f"{'':<22}" + "".join(f"{k:>21}" for k in KEYS))
    print(_row("target", target, target))
    print(_row("start", m0, target))
    print(_row("fit", m, target))
    print("parameters: " + _params_line(p))
    for line in _at_bounds(p, names) + _lattice_lines(ring_moduli(p)[1]):
        print(line)
    if res.scan:
        print("column count per ring: cost 0.5 sum (w ln(modulus/target))^2 = "
              + ", ".join(f"{n}: {c:.4g}" for n, c in res.scan)
              + (f"; no graded walls on the fit's path at {', '.join(map(str, res.failed))}" if res.failed else ""))
    S, snames = sensitivities(p)
    print("sensitivities d ln(modulus) / d ln(parameter):")
    print(f"{'':<8}" + "".join(f"{n:>11}" for n in snames))
    for k, row in zip(KEYS, S):
        print(f"{k:<8}" + "".join(f"{v:>11.3f}" for v in row))
    print(f"woodspec options: {_woodspec_args(p)}")


def main(argv=None):
    a = make_parser().parse_args(argv)
    target = dict(zip(KEYS, a.target))
    base = Params(preset="block", cell_shape=a.cell_shape, h_over_l=a.h_over_l, theta_deg=a.theta, Ec=a.Ec,
                  Gc=a.Gc_ratio * a.Ec, radial_size_um=tuple(a.radial_size), ring_width_mm=a.ring_width)
    m0 = ring_moduli(base)[0]
    try:
        p, m, res = calibrate(base, target, weights=a.weights, columns=a.columns)
    except ValueError as e:
        print(f"woodcal: error: {e}", file=sys.stderr)
        return 2
    _report(p, m, res, m0, target, fit_params(base.graded))
    if a.trade_off:
        print(f"trade-off (weight of {a.trade_off} varied, the others 1):")
        for w, q, mq in trade_off(base, target, a.trade_off, columns=a.columns):
            print(_row(f"weight {w:g}", mq, target) + "   " + _params_line(q))
    return 0


if __name__ == "__main__":
    sys.exit(main())
