#!/usr/bin/python3
"""Results at a glance: the one summary of a WOODBEAM run (tension or nail deck), after it.

usage: summary.py tension|nail SPEC OUTDIR [KEY=VALUE ...] [--plot]

Reads OUTDIR/SPEC_load_displacement.csv (tension) or OUTDIR/SPEC_radius.csv (nail) and
the run's parameters OUTDIR/SPEC_run.txt (KEY=VALUE: preset, size, seed, width_um,
depth_um, lammps_version, ...; written by the deck, common/run_record.lmp), writes
OUTDIR/SPEC_summary.json and prints one line "WOODBEAM: ..." with the same numbers (3
significant digits). KEY=VALUE pairs on the command line override the run's. --plot
draws the run's plots first (tension: plot_tension.py; nail: nail_metrics.py), in the
same Python process. Paths are relative to the current directory (run_dir), the deck's.
The plot titles of plot_tension.py and nail_metrics.py use headline() of the same dict.
"""
import argparse
import json
import math
import sys
from pathlib import Path

import numpy as np

# the deck's variable stress_mpa (common/tension.lmp), stated in the JSON
STRESS_DEFINITION = ("nominal stress = load_nN / (width_um * depth_um) * 1e-3 MPa at the pulled loading "
                     "point; width_um = the specimen's full width (not the ligament), depth_um = the 2D depth")


def sig3(x):
    """x with 3 significant digits, trailing zeros kept (0.450, 12.0, 1230)."""
    x = float(f"{float(x):.3g}")
    if x == 0.0 or not math.isfinite(x):
        return "0.00" if x == 0.0 else str(x)
    d = 2 - math.floor(math.log10(abs(x)))
    return f"{x:.{d}f}" if d >= 0 else str(int(round(x, d)))


# rows of the start transient (the CSV has a row every 100 steps), never the peak of a run
# with broken walls: a pre-load's walls broken statically are broken in the first row
START_ROWS = 3


def peak(ld):
    """Peak of a tension load-displacement table (structured array of the CSV): the row of
    the largest load_nN from the first broken wall on (none broken: of all rows) gives the
    peak load, nominal stress and displacement; the last row the final counts of broken
    walls by mechanism. Before the first break the load only rises with the pull. The
    walls the sequentially linear pre-load broke statically are broken in the first row
    already: the rows of the start (START_ROWS, 300 steps) are never the peak of a run
    with broken walls."""
    broken = (ld["ruptures"] + ld["peels"]) > 0
    if len(ld) > START_ROWS:
        broken[:START_ROWS] = False
    load = np.where(broken, ld["load_nN"], -np.inf) if broken.any() else ld["load_nN"]
    ip = int(np.argmax(load))
    return dict(peak_load_nN=float(ld["load_nN"][ip]), peak_stress_MPa=float(ld["stress_MPa"][ip]),
                disp_at_peak_um=float(ld["disp_um"][ip]), ruptures_at_peak=int(ld["ruptures"][ip]),
                peels_at_peak=int(ld["peels"][ip]), ruptures=int(ld["ruptures"][-1]), peels=int(ld["peels"][-1]))


def _value(v):
    try:
        return int(v)
    except ValueError:
        try:
            return float(v)
        except ValueError:
            return v


def _rel(p, run_dir):
    p = Path(p).resolve()
    return str(p.relative_to(run_dir) if p.is_relative_to(run_dir) else p)


def _paths(csv, out, run_dir, plots):
    """The run's output files that exist, relative to run_dir: CSV, plots, dump patterns
    (one per file prefix), restart files."""
    prefixes = sorted({p.name.split(".")[0] for p in out.glob("*.*.dump")})
    return dict(run_dir=str(run_dir), csv=_rel(csv, run_dir),
                plots=[_rel(out / p, run_dir) for p in plots if (out / p).is_file()],
                dumps=[_rel(out / f"{p}.*.dump", run_dir) for p in prefixes],
                restart=[_rel(p, run_dir) for p in sorted(out.glob("*.restart"))])


def tension(spec, out, run_dir=".", **meta):
    """Summary dict of a tension run: peak(), the stress definition, the paths."""
    out, run_dir = Path(out), Path(run_dir).resolve()
    csv = out / f"{spec}_load_displacement.csv"
    ld = np.genfromtxt(csv, delimiter=",", names=True)
    s = dict(kind="tension", spec=spec, **{k: _value(str(v)) for k, v in meta.items()}, **peak(ld),
             stress_definition=STRESS_DEFINITION)
    s.update(_paths(csv, out, run_dir, [f"{spec}_load_displacement.png", f"{spec}_cracks.png"]))
    return s


def nail(spec, out, run_dir=".", **meta):
    """Summary dict of a nail run: final nail radius and counts (last row of the radius CSV).
    The CSV has the indenter's energy, not a contact force (the net force of the centred
    disc is ~0 by symmetry), so there is no peak force."""
    out, run_dir = Path(out), Path(run_dir).resolve()
    csv = out / f"{spec}_radius.csv"
    rad = np.genfromtxt(csv, delimiter=",", names=True)
    s = dict(kind="nail", spec=spec, **{k: _value(str(v)) for k, v in meta.items()},
             radius_um=float(rad["radius_um"][-1]), indent_energy_max=float(rad["indent_energy"].max()),
             ruptures=int(rad["ruptures"][-1]), peels=int(rad["peels"][-1]))
    s.update(_paths(csv, out, run_dir, ["nail_cracks.png"]))
    return s


def headline(s):
    """The numbers of a summary in words (3 significant digits): the plot titles and the line."""
    counts = f"{s['ruptures']} ruptures, {s['peels']} peels"
    if s.get("kind") == "nail":
        return f"final radius {sig3(s['radius_um'])} um, {counts}"
    return f"peak stress {sig3(s['peak_stress_MPa'])} MPa at {sig3(s['disp_at_peak_um'])} um displacement, {counts}"


def line(s, json_path):
    """The one summary line of a run (starts with "WOODBEAM:")."""
    name = s.get("preset", s["kind"])
    paths = f"{json_path}, {s['csv']}"
    if s["plots"]:
        paths += ", plots " + " ".join(s["plots"])
    if s["dumps"]:
        paths += ", dumps " + " ".join(s["dumps"])
    return f"WOODBEAM: {name} {headline(s)}; {paths}"


def run_record(path):
    """The KEY=VALUE pairs of a run record (common/run_record.lmp), {} if there is none."""
    path = Path(path)
    if not path.is_file():
        return {}
    return dict(kv.split("=", 1) for kv in path.read_text().split() if "=" in kv)


def plot(kind, spec, out):
    """The run's plots: tension plot_tension.py, nail nail_metrics.py (from examples/nail)."""
    if kind == "tension":
        import plot_tension
        plot_tension.main(spec, out)
        return
    sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "nail"))
    import nail_metrics
    nail_metrics.main(".", out, spec)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("kind", choices=("tension", "nail"))
    ap.add_argument("spec", metavar="SPEC")
    ap.add_argument("out", metavar="OUTDIR")
    ap.add_argument("meta", nargs="*", metavar="KEY=VALUE")
    ap.add_argument("--plot", action="store_true", help="first draw the run's plots (tension: plot_tension.py, "
                    "nail: nail_metrics.py, in this process: one Python start for all)")
    a = ap.parse_args(argv)
    if any("=" not in m for m in a.meta):
        ap.error("metadata must be KEY=VALUE")
    csv = Path(a.out) / (f"{a.spec}_load_displacement.csv" if a.kind == "tension" else f"{a.spec}_radius.csv")
    if not csv.is_file():
        ap.error(f"no {csv}: run the deck first (in this directory)")
    if a.plot:
        plot(a.kind, a.spec, a.out)
    meta = {**run_record(Path(a.out) / f"{a.spec}_run.txt"), **dict(m.split("=", 1) for m in a.meta)}
    s = (tension if a.kind == "tension" else nail)(a.spec, a.out, **meta)
    json_path = Path(a.out) / f"{a.spec}_summary.json"
    json_path.write_text(json.dumps(s, indent=1) + "\n")
    print(line(s, json_path), flush=True)


if __name__ == "__main__":
    main()
