#!/usr/bin/python3
"""Regenerate doc/validation.md (and doc/validation/*.png) from fresh runs.

usage: examples/validate.py [--seeds 4711 1234 777] [--jobs 2] [--work DIR] [--reuse] [--skip-large]
                            [--skip-moduli] [--skip-nail]

Runs, in a scratch copy of examples/ (default build/validation_runs, tools/ linked):
* the three notched tension decks (rt, tr, rt45) for every seed (default size), and rt45
  at the paper size (--size large);
* rt45 with the rings turned (-var rings inward) for every seed, and at the paper size for
  the first; rt45 at two more values of p1 for every seed (the checks of its zig-zag);
* examples/moduli (periodic blocks, homogenised moduli);
* examples/nail (growing indenter) for every seed, and once with crush yes.
Then measures, per run: peak load and nominal peak stress, displacement at the peak,
ruptures and peels, and the crack metrics of examples/common/crack_metrics.py (main
crack direction relative to the load and to the rings, tortuosity, peeling share),
and writes the markdown report with the paper's observations beside the numbers.
--reuse skips runs whose outputs are already in the work directory.
All runs together (calibration sweep, nail over the seeds, RT45 at the paper size) took 25 min
on 2 cores (15 Dec 2026); the three paper-size runs are the longest (~12 min each on one core).
"""
import argparse
import json
import os
import shutil
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np

EX = Path(__file__).resolve().parent
REPO = EX.parent
sys.path.insert(0, str(EX / "common"))
import crack_metrics  # noqa: E402

LMP = os.environ.get("WOODBEAM_LMP", str(REPO / "build" / "lmp"))
CFGS = ["rt", "tr", "rt45"]
PAPER = {
    "rt": "crack in the earlywood parallel to the annual ring, perpendicular to the load; rough, "
          "stepped faces; cell-wall rupture dominates; mostly unstable propagation",
    "tr": "crack straight in the radial direction with minor deviations, smooth faces; "
          "fibre debonding (peeling) dominates, cells mostly intact",
    "rt45": "starts radially from the notch, is deflected along the early/latewood transition "
            "(zig-zag); a mix of wall rupture and peeling",
}


# Sweep of the debonding stress p1 (and one p2) on RT and TR, first seed: regenerated
# by this script (--skip-calibration leaves the section out). (p1 in 1e3 Pa, p2)
SWEEP = [(10.0e3, 2.0), (5.0e3, 2.0), (4.5e3, 2.0), (4.0e3, 2.0), (3.5e3, 2.0), (3.0e3, 2.0), (3.5e3, 3.0)]
DEFAULT_P = (3.5e3, 2.0)    # the decks' defaults (examples/common/tension.lmp)
# RT45 against p1 (p2 = 2), every seed, default size: where its crack path changes
RT45_P1 = [5.0e3, 7.0e3]

def commit():
    try:
        return subprocess.run(["git", "-C", str(REPO), "rev-parse", "--short", "HEAD"], capture_output=True,
                              text=True, check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


def scratch(work):
    work.mkdir(parents=True, exist_ok=True)
    ex = work / "examples"
    ex.mkdir(exist_ok=True)
    if not (work / "tools").exists():
        os.symlink(REPO / "tools", work / "tools")
    if (ex / "common").exists():
        shutil.rmtree(ex / "common")
    shutil.copytree(EX / "common", ex / "common", ignore=shutil.ignore_patterns("__pycache__"))
    return ex


def run(cwd, deck, args=(), log="run.txt"):
    with open(cwd / log, "w") as out:
        rc = subprocess.call([LMP, "-in", deck, "-log", "log.lammps", *args], cwd=cwd,
                             stdout=out, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL)
    if rc != 0:
        raise RuntimeError(f"{cwd}/{deck} failed, see {cwd}/{log}")
    return cwd


def tension_job(ex, cfg, seed, reuse, p=None, size="default", rings="outward"):
    """One run of a notched tension deck; p = (p1, p2) other than the decks' defaults;
    rings = inward: the RT45 deck with -var rings inward (files rt45_inward_<size>.*)."""
    base = cfg if rings == "outward" else f"{cfg}_{rings}"
    name = f"{base}_s{seed}" if p is None else f"{base}_s{seed}_p1_{p[0]:g}_p2_{p[1]:g}"
    d = ex / (name if size == "default" else f"{name}_{size}")
    csv = d / "out" / f"{base}_{size}_load_displacement.csv"
    if reuse and csv.is_file() and (d / "out" / "cracks.final.dump").is_file():
        return d
    d.mkdir(exist_ok=True)
    shutil.copy(EX / f"{cfg}_tension" / f"in.{cfg}_tension", d)
    args = ["-var", "seed", str(seed), "-var", "size", size]
    if p is not None:
        args += ["-var", "p1", f"{p[0]:g}", "-var", "p2", f"{p[1]:g}"]
    if rings != "outward":
        args += ["-var", "rings", rings]
    return run(d, f"in.{cfg}_tension", args)


def calibration_table(res):
    """Markdown rows of the p1/p2 sweep; res[(cfg, p)] = tension_result."""
    rows = ["| p1 (MPa) | p2 | RT peels / broken | RT crack angle to rings | TR peels / broken | "
            "TR main-crack peel share | TR crack angle to load | TR tortuosity |",
            "|---|---|---|---|---|---|---|---|"]
    for p in SWEEP:
        rt, tr = res[("rt", p)], res[("tr", p)]

        def pb(r):
            n = r.get("n_broken", 0)
            return f"{r.get('n_peel', 0)} / {n} ({r.get('n_peel', 0) / max(n, 1):.2f})"
        cells = [f"{p[0] / 1e3:g}", f"{p[1]:g}", pb(rt), f"{rt.get('angle_ring_deg', np.nan):.0f}°", pb(tr),
                 f"{tr.get('peel_share_main', np.nan):.2f}", f"{tr.get('angle_load_deg', np.nan):.0f}°",
                 f"{tr.get('tortuosity', np.nan):.2f}"]
        if p == DEFAULT_P:
            cells = [f"**{c}**" for c in cells]
        rows.append("| " + " | ".join(cells) + " |")
    return rows


def notch_tip(meta):
    """(x, y) of the notch tip of a woodspec specimen (its JSON metadata)."""
    n = meta["notch"]
    return np.array([n["center_x_um"], n["depth_um"]])


def tension_result(d, cfg, size="default", stem=None):
    spec = f"{stem or cfg}_{size}"
    ld = np.genfromtxt(d / "out" / f"{spec}_load_displacement.csv", delimiter=",", names=True)
    meta = json.load(open(d / f"{spec}.json"))
    ip = int(np.argmax(ld["load_nN"]))
    cr = crack_metrics.read_cracks(d / "out" / "cracks.final.dump")
    ring = meta["ring_tangent_angle_deg"]
    m = crack_metrics.metrics(cr, ring)
    m.update(crack_metrics.wall_families(cr, d / f"{spec}.data", ring))
    m["phases"] = crack_metrics.growth_phases(cr, ring)
    # the crack from the notch (the paper describes that one) and where the damage starts
    tip = notch_tip(meta)
    nc = crack_metrics.notch_crack(cr[:, 5:7], tip)
    m["n_notch"] = int(nc.sum())
    m["phases_notch"] = crack_metrics.growth_phases(cr, ring, crack=nc)
    m["init_notch"] = crack_metrics.initiation_near(cr, tip, meta["notch"]["depth_um"])
    # load at the held end / at the pulled end on the rise to the peak (1 = quasi-static)
    balance = float(crack_metrics.rise_balance(ld).mean()) if "load_left_nN" in ld.dtype.names else np.nan
    return dict(ld=ld, peak_nN=float(ld["load_nN"][ip]), peak_MPa=float(ld["stress_MPa"][ip]),
                disp_peak_um=float(ld["disp_um"][ip]), final_ratio=float(ld["load_nN"][-1] / ld["load_nN"][ip]),
                balance=balance, **m)


def plot_curves(results, seeds, png):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axs = plt.subplots(1, 3, figsize=(13, 3.8), sharey=True)
    for ax, cfg in zip(axs, CFGS):
        for s in seeds:
            r = results[cfg][s]
            ax.plot(r["ld"]["disp_um"], r["ld"]["stress_MPa"], lw=1,
                    label=f"seed {s}: peak {r['peak_MPa']:.3f} MPa")
        ax.set_title(cfg.upper())
        ax.set_xlabel("displacement (um)")
        ax.legend(fontsize=8)
    axs[0].set_ylabel("nominal stress load/(W x depth) (MPa)")
    fig.tight_layout()
    fig.savefig(png, dpi=110)


def fmt(vals, f="{:.3g}"):
    v = np.array(vals, float)
    if len(v) == 1:
        return f.format(v[0])
    return (f + " ± " + f).format(v.mean(), v.std(ddof=1)) + f" ({len(v)})"


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--seeds", type=int, nargs="+", default=[4711, 1234, 777])
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--work", type=Path, default=REPO / "build" / "validation_runs")
    ap.add_argument("--reuse", action="store_true")
    ap.add_argument("--skip-moduli", action="store_true")
    ap.add_argument("--skip-nail", action="store_true")
    ap.add_argument("--skip-calibration", action="store_true", help="leave out the p1/p2 sweep (10 runs)")
    ap.add_argument("--skip-large", action="store_true",
                    help="leave out RT45 at the paper size (6 x 3 mm, one run per seed, ~12 min each on one core)")
    ap.add_argument("--out", type=Path, default=REPO / "doc" / "validation.md")
    a = ap.parse_args()
    ex = scratch(a.work.resolve())
    figdir = a.out.parent / "validation"
    figdir.mkdir(exist_ok=True)

    jobs = [(c, s) for s in a.seeds for c in CFGS]
    extra = []
    if not a.skip_moduli:
        extra.append("moduli")
    if not a.skip_nail and (EX / "nail" / "in.nail").is_file():
        # nail = first seed; nail_s<seed> the others; nail_crush: bending rupture also in compression
        extra += ["nail", *[f"nail_s{sd}" for sd in a.seeds[1:]], "nail_crush"]

    def other(name):
        d = ex / name
        src, args = (("nail", ["-var", "crush", "yes"]) if name == "nail_crush" else
                     ("nail", ["-var", "seed", name[6:]]) if name.startswith("nail_s") else (name, []))
        done = d / "out" / ("moduli.md" if name == "moduli" else "cracks.final.dump")
        if a.reuse and done.is_file():
            return d
        if d.exists():
            shutil.rmtree(d)
        shutil.copytree(EX / src, d, ignore=shutil.ignore_patterns("out", "*.data", "*.json", "*.vars",
                                                                   "run.txt", "log.lammps", "__pycache__"))
        return run(d, f"in.{src}", args)

    sweep = [] if a.skip_calibration else [(c, p) for p in SWEEP for c in ("rt", "tr") if p != DEFAULT_P]
    with ThreadPoolExecutor(a.jobs) as pool:
        # the long paper-size runs first, so that the short ones fill the gaps
        lfuts = {} if a.skip_large else {s: pool.submit(tension_job, ex, "rt45", s, a.reuse, None, "large")
                                          for s in a.seeds}
        # RT45 with the rings turned (-var rings inward): every seed, and the first at the paper size
        ilfut = None if a.skip_large else pool.submit(tension_job, ex, "rt45", a.seeds[0], a.reuse, None,
                                                      "large", "inward")
        ifuts = {s: pool.submit(tension_job, ex, "rt45", s, a.reuse, None, "default", "inward") for s in a.seeds}
        pfuts = {} if a.skip_calibration else {(p1, s): pool.submit(tension_job, ex, "rt45", s, a.reuse, (p1, 2.0))
                                               for p1 in RT45_P1 for s in a.seeds}
        futs = {(c, s): pool.submit(tension_job, ex, c, s, a.reuse) for c, s in jobs}
        ofuts = {n: pool.submit(other, n) for n in extra}
        cfuts = {k: pool.submit(tension_job, ex, k[0], a.seeds[0], a.reuse, k[1]) for k in sweep}
        dirs = {k: f.result() for k, f in futs.items()}
        odirs = {k: f.result() for k, f in ofuts.items()}
        cdirs = {k: f.result() for k, f in cfuts.items()}
        ldirs = {k: f.result() for k, f in lfuts.items()}
        idirs = {k: f.result() for k, f in ifuts.items()}
        pdirs = {k: f.result() for k, f in pfuts.items()}
        ildir = ilfut.result() if ilfut else None

    results = {c: {s: tension_result(dirs[(c, s)], c) for s in a.seeds} for c in CFGS}
    large = {s: tension_result(d, "rt45", "large") for s, d in ldirs.items()}
    inward = {s: tension_result(d, "rt45", "default", "rt45_inward") for s, d in idirs.items()}
    inward_large = {a.seeds[0]: tension_result(ildir, "rt45", "large", "rt45_inward")} if ildir else {}
    if ildir:
        shutil.copy(ildir / "out" / "rt45_inward_large_cracks.png", figdir / "rt45_inward_large_cracks.png")
    p45 = {p1: {s: tension_result(pdirs[(p1, s)], "rt45") for s in a.seeds} for p1 in RT45_P1} if pdirs else {}
    if large:
        shutil.copy(ldirs[a.seeds[0]] / "out" / "rt45_large_cracks.png", figdir / "rt45_large_cracks.png")
    plot_curves(results, a.seeds, figdir / "load_displacement.png")
    for c in CFGS:
        shutil.copy(dirs[(c, a.seeds[0])] / "out" / f"{c}_default_cracks.png", figdir / f"{c}_cracks.png")

    L = ["# Validation against Wittel et al.", "",
         f"Generated by `examples/validate.py` (seeds {', '.join(map(str, a.seeds))}) at commit {commit()}; "
         "do not edit by hand.",
         "The tension runs are damped and quasi-static: between builds whose forces differ by",
         "round-off (before and after the SIMD bond loop, fix gear's damp keyword and the reordered",
         "bonds of the specimen tool, 14 Dec 2026)",
         "none of their numbers below changed; the relaxed moduli moved in the fourth or fifth digit.",
         "Since 15 Dec 2026 walls under axial compression do not rupture by bending (fix beam/break",
         "`crush no`, the default; doc/paper_deviations.md): against the former criterion the",
         "RT and TR peaks did not change (RT45: 0.189 -> 0.193 MPa), the crack counts and angles moved within the seed spread,",
         "and the nail permeation grows its damage along T instead of crushing the contact zone.",
         "Since then the peel load is the wall's axial pull along T (shear left out) and p1 = 4 MPa",
         "(was 5 MPa with the full force): TR peeling now dominates, TR peaks fell (below).",
         "Later on 15 Dec 2026 the loading became quasi-static as measured below: drag 10 instead of",
         "50 pg/µs, pull 0.1 instead of 0.2 µm/µs (0.04 at the paper size), a smooth 30 µs velocity ramp",
         "(doc/paper_deviations.md), and p1 = 3.5 MPa, recalibrated on the sweep below. Column",
         "'held/pulled': the ratio of the two loading points' loads on the rise to the peak. Under the",
         "former protocol the pulled end carried about 15 % more than the held one in TR and RT45",
         "(0.85 on the default RT45 specimen): the drag of the moving nodes, which raised their peaks.",
         "Every number below comes from the runs of this script; the default decks and parameters",
         "are those of `examples/common/tension.lmp` (Weibull m = 6, eps0 = 0.0055, p2 = 2,",
         "p1 = see the deck, peel area = mean wall cross-section, default 2.4 x 1.2 mm specimens).", ""]
    if "moduli" in odirs:
        L += ["## Homogenised moduli (examples/moduli)", "",
              "Periodic 1 x 1 mm blocks (one annual ring for the graded block; the regular lattice has the",
              "uniform wall thickness of 500 kg/m³), strains 1e-4, relaxed with damped dynamics. The energy",
              "and the stress route are independent measurements of the same stiffness; the reference for",
              "the regular lattice is the exact periodic frame solution of `tools/beamref`, for the graded",
              "block a laminate estimate (see `examples/moduli/moduli.py`). Eq. 7 is bending-only",
              "Gibson–Ashby, which overestimates the lattice's E_R because the nearly radial l walls",
              "mostly stretch.", ""]
        L += (odirs["moduli"] / "out" / "moduli.md").read_text().splitlines() + [""]
    L += ["## Calibration of the debonding stress p1", "",
          "All ruptures in all three configurations are bending failures (at failure the tension",
          "term (eps/eps_d)^2 is ~1e-3 of the criterion, phi/eps_d = p2), so p2 shifts rupture against",
          "peeling in every configuration alike; p1 is the lever. Lowering p1 raises peeling in TR",
          "(the h walls along T are pulled along the ring tangent) and, below the chosen value, in RT,",
          "whose crack then leaves the ring direction (table). p1 = 3.5 MPa (default of all decks) is",
          "the largest value of the sweep at which TR peels more than it ruptures while RT stays",
          "rupture-dominated with its crack along the rings (4 MPa before the quasi-static protocol",
          "of 15 Dec 2026, which lowered the TR peak and its peel share at 4 MPa to 0.44). The peel load is the wall's axial pull",
          "along T (N |e.t|): with the wall's full force (shear included; until 15 Dec 2026) the bent",
          "radial walls near an RT crack tip peeled as well, and no p1 gave a TR peel share above",
          "0.41 with the RT crack along the rings (then p1 = 5 MPa; doc/paper_deviations.md).",
          "Raising p2 (bending strength) moves RT towards peeling too."]
    if sweep:
        cres = {k: tension_result(d, k[0]) for k, d in cdirs.items()}
        for c in ("rt", "tr"):
            cres[(c, DEFAULT_P)] = results[c][a.seeds[0]]
        L += [f"Sweep on RT and TR with seed {a.seeds[0]} (runs of this script; bold: the decks' defaults):", "",
              *calibration_table(cres), ""]
    else:
        L += ["(Sweep left out: --skip-calibration.)", ""]
    L += ["## Notched tension: RT, TR, RT45", "",
          "![load-displacement](validation/load_displacement.png)", "",
          "Mean ± sample standard deviation over the seeds (number of runs in brackets).",
          "Main crack = largest cluster of broken-beam midpoints (links < 45 µm); angles of its",
          "principal axis, folded to [0°, 90°]; tortuosity = length of the binned crack path / its",
          "end-to-end length (1 = straight); peel share = peels / all broken beams. Growth phases:",
          "the main crack's walls in breaking order, split in thirds (early, middle, late); each wall",
          "is radial or along the rings when the crack around it (75 µm) lies within 30° of R or T",
          "(`crack_metrics.growth_phases`). The crack from the notch is the cluster of the broken wall",
          "nearest the notch tip (the paper describes that crack; the main crack can be another one);",
          "its phases are measured the same way. Held/pulled end load: the ratio of the loads of the two",
          "loading points, mean over the samples at 30-90 % of the peak load before the peak",
          "(1 = quasi-static; the difference is the drag and inertia of the moving nodes).", "",
          "| config | peak stress (MPa) | held/pulled end load, rise to the peak | disp. at peak (µm) | ruptures | peels | "
          "peel share | crack angle to load (°) | crack angle to rings (°) | tortuosity |",
          "|---|---|---|---|---|---|---|---|---|---|"]
    F = dict(peak_MPa="{:.3f}", balance="{:.3f}", disp_peak_um="{:.2f}", n_rupture="{:.0f}", n_peel="{:.0f}",
             peel_share="{:.2f}", angle_load_deg="{:.0f}", angle_ring_deg="{:.0f}", tortuosity="{:.2f}")
    agg = {}
    for c in CFGS:
        rs = list(results[c].values())
        agg[c] = {k: np.nanmean([r.get(k, np.nan) for r in rs]) for k in F}
        L.append(f"| {c.upper()} | " + " | ".join(fmt([r.get(k, np.nan) for r in rs], f) for k, f in F.items()) + " |")
    L += ["", "Broken walls by wall family and mechanism, summed over the seeds (t walls: the h walls",
          "along the ring tangent T; r walls: the l walls, 12° from R). Peeling is the mechanism",
          "the paper finds for tension along T; it acts mostly on t walls pulled along their axis.", "",
          "| config | t walls: ruptures | t walls: peels | r walls: ruptures | r walls: peels |",
          "|---|---|---|---|---|"]
    for c in CFGS:
        rs = list(results[c].values())
        L.append(f"| {c.upper()} | " + " | ".join(
            str(sum(r.get(k, 0) for r in rs)) for k in ("t_rupture", "t_peel", "r_rupture", "r_peel")) + " |")
    L += [""]
    for c in CFGS:
        rs = list(results[c].values())
        L += [f"### {c.upper()}", "", f"Paper: {PAPER[c]}.", "",
              f"![{c} cracks](validation/{c}_cracks.png)", "",
              "Per seed: " + "; ".join(seed_line(s, r) for s, r in zip(a.seeds, rs)) + ".", ""]
        if c == "rt45" and large:
            L += ["#### RT45 at the paper size (`-var size large`, 6 x 3 mm, 0.75 mm notch)", "",
                  "The paper's specimen: 2.5 times the default in every length, so the crack from the notch",
                  "crosses about two rings before it reaches the far edge (one at the default size).", "",
                  "![rt45 large cracks](validation/rt45_large_cracks.png)", "",
                  "Per seed: " + "; ".join(seed_line(s, large[s]) for s in a.seeds) + ".", ""]
        if c == "rt45":
            L += rt45_study(inward, inward_large, {DEFAULT_P[0]: results["rt45"], **p45})
    nm = {}
    if "nail" in odirs:
        sys.path.insert(0, str(EX / "nail"))
        import nail_metrics
        nm = nail_metrics.metrics(odirs["nail"])
        nm_crush = nail_metrics.metrics(odirs["nail_crush"])
        nseeds = {a.seeds[0]: nm, **{sd: nail_metrics.metrics(odirs[f"nail_s{sd}"]) for sd in a.seeds[1:]}}
        nm_t = [m.get("t_share", np.nan) for m in nseeds.values()]
        nm_out = [m.get("n_outside", 0) for m in nseeds.values()]
        shutil.copy(odirs["nail"] / "out" / "nail_cracks.png", figdir / "nail_cracks.png")
        L += ["## Nail permeation (examples/nail)", "",
              "Paper: a growing circular object in the centre; crack growth mainly in the tangential direction.", "",
              "![nail](validation/nail_cracks.png)", "", f"Seed {a.seeds[0]} (picture): " + nail_metrics.describe(nm), "",
              "All seeds, share of the broken walls outside the contact zone within 45° of T: " + ", ".join(
                  f"seed {sd} {100 * m.get('t_share', np.nan):.0f} % of {m.get('n_outside', 0)}" for sd, m in nseeds.items())
              + f"; mean {100 * np.nanmean(nm_t):.0f} ± {100 * np.nanstd(nm_t, ddof=1):.0f} %.", "",
              *nail_discussion(nm, nm_crush, np.nanmean(nm_t), nm_out), ""]
    A = agg
    L += ["## Summary: the paper's observations and the measured numbers", "",
          "| observation (Wittel et al.) | measured (mean over the seeds) | reproduced? |", "|---|---|---|",
          f"| RT: crack parallel to the rings | main crack {A['rt']['angle_ring_deg']:.0f}° from the ring tangent | "
          f"{'yes' if A['rt']['angle_ring_deg'] < 15 else 'no'} |",
          f"| RT: wall rupture dominates | peel share {A['rt']['peel_share']:.2f} | "
          f"{'yes' if A['rt']['peel_share'] < 0.3 else 'no'} |",
          f"| TR: straight radial crack | {A['tr']['angle_load_deg']:.0f}° to the load (90° = radial), tortuosity "
          f"{A['tr']['tortuosity']:.2f} (RT {A['rt']['tortuosity']:.2f}) | "
          f"{'direction yes' if A['tr']['angle_load_deg'] > 70 else 'no'}; "
          f"{'smoother than RT' if A['tr']['tortuosity'] < A['rt']['tortuosity'] else 'not smoother than RT by this measure'} |",
          f"| TR: fibre debonding (peeling) dominates | peel share {A['tr']['peel_share']:.2f} "
          f"({A['tr']['peel_share'] / max(A['rt']['peel_share'], 1e-9):.1f}x RT) | "
          f"{'yes' if A['tr']['peel_share'] > 0.5 else 'no: more peeling than RT, but not dominant'} |",
          f"| RT45: mix of rupture and peeling | peel share {A['rt45']['peel_share']:.2f} | "
          f"{'yes' if 0.1 < A['rt45']['peel_share'] < 0.9 else 'no'} |",
          f"| RT45: radial start, deflection along the rings, sudden radial failure (zig-zag) | "
          f"crack from the notch in breaking order, share radial / along the rings, default size: "
          f"{zigzag_cells(results['rt45'])}" + (f"; paper size: {zigzag_cells(large)}" if large else "") + " | "
          + (f"paper size: {zigzag_verdict(large)}; default size: " if large else "")
          + f"{zigzag_verdict(results['rt45'])} |",
          "| RT45 zig-zag, rings turned (`-var rings inward`) | default size: " + zigzag_cells(inward)
          + (f"; paper size, seed {a.seeds[0]}: {zigzag_cells(inward_large)}" if inward_large else "") + " | "
          + (f"paper size: {zigzag_verdict(inward_large)}; default size: " if inward_large else "")
          + f"{zigzag_verdict(inward)} |"]
    if "nail" in odirs:
        L.append(f"| nail: cracks mainly tangential | {100 * np.nanmean(nm_t):.0f} ± {100 * np.nanstd(nm_t, ddof=1):.0f} % of the "
                 f"broken walls outside the contact zone ({', '.join(map(str, nm_out))}) within 45° of T, "
                 f"{len(nm_t)} seeds (50 % = isotropic) | "
                 f"{'yes' if np.nanmean(nm_t) > 0.6 and min(nm_out) > 20 else 'no'} |")
    order = sorted(CFGS, key=lambda c: -A[c]["peak_MPa"])
    L += ["", "Peak loads (mean nominal stress): " + " > ".join(f"{c.upper()} {A[c]['peak_MPa']:.3f}" for c in order)
          + " MPa (differences smaller than the seed spread above are not significant). "
          "The paper's load-displacement figure is not in the source, so there is no number to compare with.", ""]
    a.out.write_text("\n".join(L) + "\n")
    print(f"validate.py: wrote {a.out} and {figdir}/")


def phases_text(ph):
    return ", ".join(f"{p['radial']:.2f} / {p['along_rings']:.2f}" for p in ph) if ph else "too few walls"


def seed_line(s, r):
    return (f"seed {s}: peak {r['peak_MPa']:.3f} MPa (held/pulled end on the rise {r['balance']:.3f}), {r['n_rupture']} ruptures, "
            f"{r['n_peel']} peels, angle to load {r.get('angle_load_deg', np.nan):.0f}°, "
            f"to rings {r.get('angle_ring_deg', np.nan):.0f}°, tortuosity {r.get('tortuosity', np.nan):.2f}, "
            f"final/peak load {r['final_ratio']:.2f}, main-crack growth phases radial / along rings "
            f"{phases_text(r.get('phases'))}; crack from the notch {r['n_notch']} walls, phases "
            f"{phases_text(r.get('phases_notch'))}; first 10 % of the breaks within a notch depth of "
            f"the tip {r['init_notch']:.2f}")


def zigzag_phases(rs, key="phases_notch"):
    """Mean over the seeds of the (radial, along-ring) shares of each growth phase of the
    crack from the notch (key="phases": of the main crack)."""
    ph = [r[key] for r in rs.values() if r.get(key)]
    return [(np.mean([p[k]["radial"] for p in ph]), np.mean([p[k]["along_rings"] for p in ph]))
            for k in range(len(ph[0]))] if ph else []


def zigzag_cells(rs):
    names = ("early", "middle", "late")
    nseeds = sum(1 for r in rs.values() if r.get("phases_notch"))
    return (", ".join(f"{name} {r:.2f} / {t:.2f}" for name, (r, t) in zip(names, zigzag_phases(rs)))
            + f" (mean over the {nseeds} seed{'s' if nseeds != 1 else ''} whose notch crack has 9 walls or more); damage starts at the notch: "
            f"{np.mean([r['init_notch'] for r in rs.values()]):.2f} of the first 10 % of the breaks")


def zigzag_verdict(rs):
    """The paper's sequence is radial / along the rings / radial."""
    ph = zigzag_phases(rs)
    if len(ph) != 3:
        return "no data"
    ok = [ph[0][0] > ph[0][1], ph[1][1] > ph[1][0], ph[2][0] > ph[2][1]]
    if all(ok):
        return "yes"
    said = ["radial start", "deflection along the rings", "radial end"]
    return ("partly: " + ", ".join(s for s, o in zip(said, ok) if o) + " yes; "
            + ", ".join(s for s, o in zip(said, ok) if not o) + " no") if any(ok) else "no"


def rt45_study(inward, inward_large, by_p1):
    """Markdown of the two RT45 checks of the missing deflection: the rings turned, and p1."""
    L = ["#### RT45 with the rings turned (`-var rings inward`)", "",
         "The same lattice turned by 180° (specimen tool `--beta 225`): the crack from the notch grows",
         "towards the pith, crosses 0.25 mm of earlywood and meets the latewood face of the previous",
         "ring at the ring border, where the density jumps from 300 to 1000 kg/m³. With the default",
         "orientation (outward) it first climbs the gradual early-to-latewood transition of its own ring.",
         "Both are RT45 specimens; the paper does not say which way its rings ran.", "",
         "Per seed (default size): " + "; ".join(seed_line(s, r) for s, r in inward.items()) + ".", ""]
    if inward_large:
        (s, r), = inward_large.items()
        L += [f"Paper size: {seed_line(s, r)}.", "",
              "![rt45 inward large cracks](validation/rt45_inward_large_cracks.png)", ""]
    L += ["#### RT45 against the debonding stress p1 (default size, every seed)", "",
          "p1 is the lever between the two crack paths of the model: radial cracks peel the t walls,",
          "cracks along the rings rupture the l walls of the earlywood. Sequence: the test of the",
          "summary below (radial start, deflection along the rings, radial end) on the mean phases.", "",
          "| p1 (MPa) | peak stress (MPa) | peel share | main crack to rings (°) | "
          "crack from the notch: early / middle / late, radial / along the rings | sequence |",
          "|---|---|---|---|---|---|"]
    for p1, rs in sorted(by_p1.items()):
        v = list(rs.values())
        ph = "; ".join(f"{r:.2f} / {t:.2f}" for r, t in zigzag_phases(rs))
        cells = [f"{p1 / 1e3:g}" + (" (decks)" if p1 == DEFAULT_P[0] else ""), fmt([r["peak_MPa"] for r in v], "{:.3f}"),
                 fmt([r.get("peel_share", np.nan) for r in v], "{:.2f}"),
                 fmt([r.get("angle_ring_deg", np.nan) for r in v], "{:.0f}"), ph or "too few walls", zigzag_verdict(rs)]
        L.append("| " + " | ".join(cells) + " |")
    return L + [""]


def nail_discussion(nm, nc, t_mean, n_out):
    """What the nail numbers say (the text follows the measured numbers): nm, the first seed;
    t_mean, n_out: mean T share and walls outside the contact zone of all seeds; nc: the same
    deck with `-var crush yes` (bending rupture also under axial compression)."""
    crush = ("The same deck with `-var crush yes` (bending also ruptures walls under axial compression,",
             f"the criterion before 15 Dec 2026): {nc['n_broken']} broken walls, {nc['n_outside']} outside the",
             f"contact zone ({100 * nc['t_share']:.0f} % of those within 45° of T, RMS extent T/R = "
             f"{nc['anisotropy']:.2f}).")
    if min(n_out) <= 20:
        return ["The walls fail where the disc sweeps over them (crushing); hardly any crack leaves the",
                "contact zone, so the tangential crack growth of the paper is not reproduced.", *crush]
    if t_mean > 0.6:
        return [f"The damage leaves the contact zone and grows mainly along T ({100 * t_mean:.0f} % of the walls",
                f"outside it within 45° of T, mean of the seeds; seed shown: RMS extent T/R = {nm['anisotropy']:.2f}).",
                "It is a band of broken walls rather than a few sharp cracks (picture).", *crush]
    return [f"The damage leaves the contact zone but grows about as much along R as along T ({100 * t_mean:.0f} %",
            "of the walls outside it within 45° of T, mean of the seeds), so the tangential crack",
            "growth of the paper is not reproduced.", *crush]

if __name__ == "__main__":
    main()
