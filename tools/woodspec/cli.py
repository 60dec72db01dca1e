"""Command line interface: ``woodspec_cli.py PRESET [options]`` or ``python3 -m woodspec``."""
import argparse
import os
import sys

from .rings import DEFAULT_RING, CALIB_B
from .errors import SpecimenError
from .params import Params, PRESETS, VERSION
from .specimen import build
from .datafile import write_outputs
from .lattices import LATTICES, lattice_defaults

PROG = "woodspec"


class _Parser(argparse.ArgumentParser):
    def error(self, message):
        # one-line message, exit code 2 (argparse's convention), no usage dump
        self.exit(2, f"{PROG}: error: {message}\n")


class _Fmt(argparse.ArgumentDefaultsHelpFormatter):
    def _get_help_string(self, action):
        if action.default in (None, False) or action.default is argparse.SUPPRESS:
            return action.help
        return super()._get_help_string(action)


def make_parser():
    ap = _Parser(prog=PROG, description="Generate WOODBEAM specimens (2D hexagonal Timoshenko-beam "
                 "lattice of soft-wood, Wittel et al.) as a LAMMPS data file (atom_style bpm/sphere, "
                 "units micro) plus a JSON sidecar.", allow_abbrev=False,
                 formatter_class=_Fmt)
    ap.add_argument("preset", choices=list(PRESETS), help="specimen type")
    ap.add_argument("-o", "--output", default=None, help="data file (default: PRESET.data)")
    ap.add_argument("--json", default=None, help="JSON sidecar (default: data file with .json)")
    ap.add_argument("--png", default=None, help="also draw the specimen into this PNG file")
    g = ap.add_argument_group("specimen geometry")
    g.add_argument("--size", choices=["default", "large"], default="default",
                   help="large = paper-size (all preset lengths x2.5, rt: 6 x 3 mm)")
    g.add_argument("--length", type=float, default=None, metavar="MM",
                   help="extent along the loading axis (global x), mm [preset]")
    g.add_argument("--width", type=float, default=None, metavar="MM", help="extent along global y, mm [preset]")
    g.add_argument("--beta", type=float, default=None, metavar="DEG",
                   help="angle of R to the specimen axis x [rt 0, tr 90, rt45 45, block/nail 0]")
    g.add_argument("--periodic", action="store_true",
                   help="block only: periodic box of whole lattice periods (beta 0 or 90)")
    g.add_argument("--notch-depth", type=float, default=None, metavar="MM", help="edge notch depth, mm [0.3]")
    g.add_argument("--notch-width", type=float, default=None, metavar="MM", help="edge notch width, mm [0.05]")
    g.add_argument("--notch-shape", choices=["round", "straight"], default="round",
                   help="slot with a semicircular tip or a straight (flat-ended) slot")
    g.add_argument("--lp-offset", type=float, default=0.1, metavar="F",
                   help="loading points lie F x width outside the end faces")
    g.add_argument("--grips", choices=["bonds", "fix"], default="bonds",
                   help="bonds: a tie bond from every border node to its loading point; fix: no tie "
                        "bonds, the border nodes get molecule ID 2 (left) or 3 (right), the ties are "
                        "made by fix beam/grip (memory independent of the number of ties)")
    g = ap.add_argument_group("lattice")
    g.add_argument("--lattice", choices=list(LATTICES), default="paper",
                   help="named microstructure (lattices.py): paper = the paper's regular cell; spruce = "
                        "the ring-graded cell calibrated to the spruce moduli; sets the defaults of the "
                        "options below")
    g.add_argument("--cell-size", type=float, default=30.0, metavar="UM",
                   help="tangential cell extent h + 2 l sin(theta), um")
    g.add_argument("--h-over-l", type=float, default=1.5, help="h / l")
    g.add_argument("--theta", type=float, default=12.0, metavar="DEG", help="angle of the l walls, in (0, 90)")
    g.add_argument("--cell-shape", choices=["regular", "graded"], default="regular",
                   help="regular: one cell shape (the paper's simplification); graded: the radial cell "
                        "size follows the ring (h and l sin(theta) of the cell above stay)")
    g.add_argument("--radial-size", type=float, nargs=2, default=[40.0, 12.0], metavar=("EARLY", "LATE"),
                   help="graded: radial cell size at ring start and end, um")
    g = ap.add_argument_group("annual rings (eq. 5: rho = rho_min (1 + 2 a x^b e^(c x)))")
    g.add_argument("--ring-width", type=float, default=1.0, metavar="MM", help="ring width d_jr, mm")
    g.add_argument("--ring-tilt", type=float, default=0.0, metavar="DEG",
                   help="tilt of the ring interfaces from the T direction")
    g.add_argument("--ring-phase", type=float, default=0.25, metavar="X",
                   help="relative ring position x (0 = ring start/earlywood) at the notch tip (notched presets) or the specimen centre")
    g.add_argument("--rho-min", type=float, default=DEFAULT_RING.rho_min, metavar="KGM3", help="rho_min, kg/m^3")
    g.add_argument("--ring-a", type=float, default=DEFAULT_RING.a, help="a")
    g.add_argument("--ring-b", type=float, default=CALIB_B, help="b")
    g.add_argument("--ring-c", type=float, default=DEFAULT_RING.c, help="c")
    g.add_argument("--calibrate", type=float, nargs=3, default=None, metavar=("RHO_MIN", "RHO_MAX", "RHO_MEAN"),
                   help="choose rho_min, a, c so that rho(0)=RHO_MIN, rho(1)=RHO_MAX, ring mean=RHO_MEAN (keeps b)")
    g.add_argument("--rho-c", type=float, default=1500.0, metavar="KGM3", help="cell wall density, kg/m^3")
    g = ap.add_argument_group("beams and masses")
    g.add_argument("--ntypes", type=int, default=64, help="number of wall bond types (thickness bins)")
    g.add_argument("--Ec", type=float, default=1.1e7,
                   help="beam Young's modulus in pg/(um us^2) (= 1e3 Pa; 1.1e7 = 11 GPa)")
    g.add_argument("--Gc", type=float, default=None, help="beam shear modulus, same units [Ec/2]")
    g.add_argument("--depth", type=float, default=1.0, metavar="UM", help="out-of-plane depth, um")
    g.add_argument("--mass-model", choices=["wall", "cell"], default="wall",
                   help="wall: m = rho_c w L depth per wall; cell: overlap-corrected (eq. 6)")
    g.add_argument("--max-nodes", type=int, default=4_000_000, help="refuse larger specimens")
    ap.add_argument("--version", action="version", version=f"{PROG} {VERSION}")
    return ap


def params_from_args(a):
    if a.calibrate is not None and (a.ring_a != DEFAULT_RING.a or a.ring_c != DEFAULT_RING.c
                                    or a.rho_min != DEFAULT_RING.rho_min):
        raise SpecimenError("--calibrate cannot be combined with --rho-min/--ring-a/--ring-c")
    return Params(preset=a.preset, size=a.size, length_mm=a.length, width_mm=a.width, beta_deg=a.beta,
                  periodic=a.periodic, notch_depth_mm=a.notch_depth, notch_width_mm=a.notch_width,
                  notch_shape=a.notch_shape, cell_size_um=a.cell_size, h_over_l=a.h_over_l,
                  theta_deg=a.theta, ring_width_mm=a.ring_width, ring_tilt_deg=a.ring_tilt,
                  ring_phase=a.ring_phase, rho_min=a.rho_min, ring_a=a.ring_a, ring_b=a.ring_b,
                  ring_c=a.ring_c, calibrate=tuple(a.calibrate) if a.calibrate else None,
                  rho_c=a.rho_c, ntypes=a.ntypes, Ec=a.Ec, Gc=a.Gc, depth_um=a.depth,
                  lp_offset=a.lp_offset, mass_model=a.mass_model, max_nodes=a.max_nodes,
                  cell_shape=a.cell_shape, radial_size_um=tuple(a.radial_size), grips=a.grips)


def main(argv=None):
    ap = make_parser()
    a = ap.parse_args(argv)
    if a.lattice != "paper":             # the named lattice's defaults, explicit options win
        ap.set_defaults(**lattice_defaults(a.lattice))
        a = ap.parse_args(argv)
    data = a.output or f"{a.preset}.data"
    js = a.json or (os.path.splitext(data)[0] + ".json")
    dv = os.path.splitext(data)[0] + ".vars"    # the decks' include file: ${spec}.vars beside ${spec}.data
    try:
        if os.path.abspath(js) == os.path.abspath(data) or (a.png and os.path.abspath(a.png) in
                                                             (os.path.abspath(js), os.path.abspath(data))):
            raise SpecimenError("output files must have different names")
        if os.path.abspath(dv) == os.path.abspath(data):
            raise SpecimenError("output files must have different names")
        for path in (data, js, a.png):
            if path and not os.path.isdir(os.path.dirname(os.path.abspath(path))):
                raise SpecimenError(f"output directory of '{path}' does not exist")
        spec = build(params_from_args(a))
        for note in spec.meta["notes"]:
            print(f"{PROG}: note: {note}", file=sys.stderr)
        write_outputs(spec, data, js, a.png, vars_path=dv)
    except SpecimenError as e:
        print(f"{PROG}: error: {e}", file=sys.stderr)
        return 2
    except OSError as e:
        print(f"{PROG}: error: {e.strerror or e}: {e.filename or ''}".rstrip(": "), file=sys.stderr)
        return 1
    c = spec.meta["counts"]
    print(f"{PROG}: wrote {data} ({c['atoms']} atoms, {c['bonds']} bonds, {c['bond_types']} bond types), {js}, {dv}"
          + (f", {a.png}" if a.png else ""))
    return 0


if __name__ == "__main__":
    sys.exit(main())
