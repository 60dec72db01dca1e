#!/usr/bin/python3
"""Time to failure against error: the notched tension test (RT, TR) to final failure.

Every protocol variant (pull protocol constant/static, pull rate, dt, damping) runs the
example deck (examples/common/tension.lmp with -var overrides, dumps off) for each seed;
its wall time is set against its error relative to the slow reference of the same seed
(1/4 of the deck's pull rate, dt 0.0008; default size: the constant pull; large: RT's
static start at 1/4 of its rate, or --reference constant; REFERENCES): the errors in the peak
load and in the displacement at the peak (relative), the overlap of the broken-wall sets
(Jaccard |A n B| / |A u B|) and the ruptures and peels (relative). Beside it the seed
spread of the references: the standard deviation over the seeds (relative to the mean)
of the same quantities and the mean Jaccard between the broken sets of two seeds; an
error below the spread is no difference. Pareto PNG per test with the decks' default
marked, JSON in bench/results/bench_fracture.json (--quick: bench/results/quick/).

    /usr/bin/python3 bench/bench_fracture.py [--presets rt tr] [--size default|large]
        [--reference NAME] [--seeds 4711 1234 777] [--variants NAME ...] [--np 1]
        [--jobs 2] [--quick] [--list]

Runs are cached by their deck and the included decks' text (WORK/fracture/<preset>_<size>/
<hash>/result.json): a second call with more variants runs only the new ones (--fresh: run
all again); a change of examples/common/*.lmp runs them again.
"""
import argparse
import hashlib
import json
import os
import statistics
import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
import common as C  # noqa: E402

sys.path.insert(0, str(C.REPO / "tools"))
sys.path.insert(0, str(C.REPO / "examples" / "common"))
from summary import peak  # noqa: E402
from woodspec.events import ATOMS, MECH, PEEL, RUPTURE  # noqa: E402
from woodspec.lammps_io import read_events  # noqa: E402

COMMON = C.REPO / "examples" / "common"
# the slow references (variants below) per size: --reference NAME, default the first.
# default size: constant at 1/4 of the default pull rate; large: RT's default (static
# sequentially linear pre-load to 0.9, then 0.02) at 1/4 of its pull rate (the same static
# pre-load, the damage phase at 0.005), the constant pull at 0.01, TR's constant pull with
# the 75 us ramp at 1/4 rate. The variants of the removed deck protocols elastic and
# adaptive (the linear pre-load through Python; the braking pull) are in git's history;
# their results stay in bench/results/ (not tabled in bench/README.md).
REFERENCES = {"default": {"constant": "const_v0.025_dt0.0008",
                          # the static start at 0.025 at 1/4 of its rate (the same static pre-load)
                          "static_quarter": "static_sla_c0.95_v0.00625_dt0.0008"},
              "large": {"sla_quarter": "static_sla_c0.9_v0.005_dt0.0008",
                        "constant": "const_v0.01_dt0.0008",
                        "constant_ramp75": "const_v0.01_dt0.0008_ramp75"}}
# variants: name -> deck variables (over the deck's defaults; every one sets what it
# varies, so that a change of the deck's defaults does not change a cached variant)
VARIANTS = {
    "const_v0.025_dt0.0008": dict(protocol="constant", vel=0.025, dt=0.0008),
    "const_v0.01_dt0.0008": dict(protocol="constant", vel=0.01, dt=0.0008, nsteps_max=1000000),
    "const_v0.1_dt0.0004": dict(protocol="constant", vel=0.1, dt=0.0004),
    "const_v0.1_dt0.0008": dict(protocol="constant", vel=0.1, dt=0.0008),
    "const_v0.1_dt0.0016": dict(protocol="constant", vel=0.1, dt=0.0016),
    "const_v0.05_dt0.0016": dict(protocol="constant", vel=0.05, dt=0.0016),
    "const_v0.2_dt0.0016": dict(protocol="constant", vel=0.2, dt=0.0016),
    "const_v0.1_dt0.0024": dict(protocol="constant", vel=0.1, dt=0.0024),
    "const_v0.1_dt0.0012": dict(protocol="constant", vel=0.1, dt=0.0012),
    "const_v0.1_dt0.002": dict(protocol="constant", vel=0.1, dt=0.002),
    "const_v0.1_dt0.0016_ramp13": dict(protocol="constant", vel=0.1, dt=0.0016, t_ramp=13.0),
    "const_v0.05_dt0.0016_ramp13": dict(protocol="constant", vel=0.05, dt=0.0016, t_ramp=13.0),
    # the deck default with a 3 % shorter ramp: how much a trivial change moves the fracture
    "const_v0.1_dt0.0008_ramp29": dict(protocol="constant", vel=0.1, dt=0.0008, t_ramp=29.0),
    # fix beam/load's corotational static pre-load (PETSc) to es_target, then vel (-var protocol static)
    "static_c0.95_v0.1_dt0.0008": dict(protocol="static", es_target=0.95, vel=0.1, dt=0.0008),
    "static_c0.9_v0.1_dt0.0008": dict(protocol="static", es_target=0.9, vel=0.1, dt=0.0008),
    "static_c0.9_v0.05_dt0.0008": dict(protocol="static", es_target=0.9, vel=0.05, dt=0.0008),
    "static_c0.9_v0.02_dt0.0008": dict(protocol="static", es_target=0.9, vel=0.02, dt=0.0008),
    # TR (and RT45) at the paper size: the deck's defaults there (tension.lmp, size large; the
    # bench decks do not pass size, so they are set here) and the reference at 1/4 of its rate
    "const_v0.04_dt0.0008_ramp75": dict(protocol="constant", vel=0.04, dt=0.0008, t_ramp=75.0, nsteps_max=600000),
    "const_v0.01_dt0.0008_ramp75": dict(protocol="constant", vel=0.01, dt=0.0008, t_ramp=75.0, nsteps_max=2000000),
    # the sequentially linear start of the RT deck: static pre-load with isolated static breaks
    "static_sla_c0.95_v0.1_dt0.0008": dict(protocol="static", es_target=0.95, es_breaks=8, vel=0.1, dt=0.0008),
    "static_sla_c0.9_v0.02_dt0.0008": dict(protocol="static", es_target=0.9, es_breaks=8, vel=0.02, dt=0.0008),
    "static_sla_c0.9_v0.005_dt0.0008": dict(protocol="static", es_target=0.9, es_breaks=8, vel=0.005, dt=0.0008,
                                            nsteps_max=2000000),
    "static_sla_c0.99_v0.02_dt0.0008": dict(protocol="static", es_target=0.99, es_breaks=8, vel=0.02, dt=0.0008),
    # the same with the old fixed cap of CG iterations on an old factor (fix beam/load reuse 30)
    "static_sla_c0.99_v0.02_dt0.0008_reuse30": dict(protocol="static", es_target=0.99, es_breaks=8, vel=0.02,
                                                    dt=0.0008, reuse=30),
    "static_sla_c0.97_v0.1_dt0.0008": dict(protocol="static", es_target=0.97, es_breaks=8, vel=0.1, dt=0.0008),
    "static_sla_c0.97_v0.02_dt0.0008": dict(protocol="static", es_target=0.97, es_breaks=8, vel=0.02, dt=0.0008),
    "static_sla_c0.95_v0.02_dt0.0008": dict(protocol="static", es_target=0.95, es_breaks=8, vel=0.02, dt=0.0008),
    "static_sla_c0.95_v0.025_dt0.0008": dict(protocol="static", es_target=0.95, es_breaks=8, vel=0.025, dt=0.0008),
    "static_sla_c0.95_v0.00625_dt0.0008": dict(protocol="static", es_target=0.95, es_breaks=8, vel=0.00625,
                                               dt=0.0008, nsteps_max=1000000),
}
# the variant that is the decks' default at this size (marked in the plot): RT's deck
# (in.rt_tension) starts static, TR and RT45 keep tension.lmp's ramped constant pull
DECK_DEFAULT = {"default": "static_sla_c0.95_v0.1_dt0.0008", "large": "static_sla_c0.99_v0.02_dt0.0008"}
DECK_DEFAULT_CONSTANT = {"default": "const_v0.1_dt0.0008", "large": "const_v0.04_dt0.0008_ramp75"}


def deck_default(preset, size):
    """The variant that is the deck's default for this preset and size (only RT starts static)."""
    return (DECK_DEFAULT if preset == "rt" else DECK_DEFAULT_CONSTANT)[size]
QUICK = ["const_v0.1_dt0.0016", "static_sla_c0.95_v0.1_dt0.0008"]


# ----------------------------------------------------------------- one run
# the run's history every 250 steps (hook_run of the deck): displacement, loads of the
# pulled and the held loading point, criticality (f_brk[5]), broken walls
HOOK = """variable crit equal f_brk[5]
fix pcrit all print 250 "$(step) ${disp} ${load} ${load_left} ${crit} $(f_brk[3])" file out/history.txt screen no
"""


def deck_text(preset, spec, seed, var):
    v = dict(preset=preset, common=COMMON, spec=spec, seed=seed,
             dump_every=10 ** 9, final="no", hook_run="hookhistory", **var)
    L = ["# bench/bench_fracture.py: the example deck, dumps off, the broken walls at the end"]
    L += [f"variable {k} index {x}" for k, x in v.items()]
    L += [f"include {COMMON / 'tension.lmp'}",
          "write_dump all local out/cracks.final.dump f_brk[*] modify ${crack_header}"]
    return "\n".join(L) + "\n"


def broken_walls(ev):
    """The broken walls of an event table: {(atom1, atom2): mechanism}."""
    ids = ev[:, ATOMS].astype(np.int64)
    return {(int(a), int(b)): int(m) for (a, b), m in zip(ids, ev[:, MECH])}


def load_table(d, stem):
    return np.genfromtxt(d / "out" / f"{stem}_load_displacement.csv", delimiter=",", names=True)


def included_decks(commit=None):
    """The text of every deck a run includes (examples/common/*.lmp), as in the work tree
    or, with ``commit``, as at that git commit (the key of a run made with those decks)."""
    if commit is None:
        return "".join(f"{f.name}\n{f.read_text()}" for f in sorted(COMMON.glob("*.lmp")))
    git = lambda *a: subprocess.run(["git", "-C", str(C.REPO), *a], check=True, capture_output=True,  # noqa: E731
                                    text=True).stdout
    rel = COMMON.relative_to(C.REPO).as_posix()
    names = sorted(n for n in git("ls-tree", "--name-only", commit, f"{rel}/").split() if n.endswith(".lmp"))
    return "".join(f"{Path(n).name}\n{git('show', f'{commit}:{n}')}" for n in names)


def case_key(deck, np_, decks_at=None):
    """The cache key of a run: its deck without the history hook, the rank count and the
    text of every deck it includes (examples/common/*.lmp: a change of a default there
    changes the run; ``decks_at``: their text at that commit, included_decks())."""
    text = deck.replace("variable hook_run index hookhistory\n", "") + f"np{np_}" + included_decks(decks_at)
    return hashlib.sha1(text.encode()).hexdigest()[:12]


def run_case(preset, size, seed, var, np_=1, fresh=False, decks_at=None):
    """Run (or read back) one case: peak, displacement at the peak, counts, broken set,
    steps, wall and loop time, the dt the deck printed. ``decks_at``: read back the run
    made with the decks of that commit (it must be cached: this tree runs its own decks)."""
    # the decks' default grips (fix beam/grip; the specimen tool's default is tie bonds)
    data, _ = C.specimen(preset, f"{preset}_{size}", ["--size", size, "--grips", "fix"])
    deck = deck_text(preset, data.stem, seed, var)
    key = case_key(deck, np_, decks_at)
    d = C.WORK / "fracture" / f"{preset}_{size}" / key
    res = d / "result.json"
    if res.exists() and not fresh:
        # the peak from the kept table (its definition may have changed since the run)
        return {**json.loads(res.read_text()), **peak(load_table(d, data.stem))}
    if decks_at is not None:
        raise RuntimeError(f"no cached run {d} with the decks of {decks_at} ({preset} {size} seed {seed} {var}, "
                           f"np {np_}): run it with a checkout of that commit")
    d.mkdir(parents=True, exist_ok=True)
    for ext in ("data", "json", "vars"):
        link = d / f"{data.stem}.{ext}"
        if not link.exists():
            link.symlink_to(data.with_suffix(f".{ext}"))
    (d / "in.bench").write_text(deck)
    (d / "hookhistory.lmp").write_text(HOOK)
    (d / "out").mkdir(exist_ok=True)
    cmd = ["nice"] + C.mpi_cmd(np_) + [C.find_lmp(), "-in", "in.bench", "-log", "log.lammps", "-screen", "none"]
    t0, load0 = time.time(), os.getloadavg()
    p = subprocess.run(cmd, cwd=d, env=C.mpi_env(), capture_output=True, text=True)
    wall = time.time() - t0
    log = (d / "log.lammps").read_text() if (d / "log.lammps").exists() else ""
    if p.returncode != 0 or "Loop time" not in log:
        raise RuntimeError(f"lmp failed in {d} (rc {p.returncode}):\n{p.stdout[-2000:]}\n{log[-2000:]}")
    ld = load_table(d, data.stem)
    walls = broken_walls(read_events(d / "out" / "cracks.final.dump"))
    loops = [float(x) for x in __import__("re").findall(r"Loop time of (\S+) on", log)]
    steps = [int(x) for x in __import__("re").findall(r"Loop time of \S+ on \d+ procs for (\d+) steps", log)]
    r = dict(history_summary=history_summary(np.loadtxt(d / "out" / "history.txt", comments="#")),
             preset=preset, size=size, seed=seed, var={k: str(x) for k, x in var.items()}, np=np_,
             wall_s=wall, loop_s=sum(loops), loadavg_start=load0, loadavg_end=os.getloadavg(), steps=sum(steps), walls=sorted([list(k) + [m] for k, m in walls.items()]),
             printed=[ln for ln in log.splitlines() if ln.startswith(("WOODBEAM: dt", "WOODBEAM: fix beam/load"))], **peak(ld))
    res.write_text(json.dumps(r) + "\n")
    return r


def cached_run(preset, size, seed, var, nps, commits):
    """The first cached run of (preset, size, seed, var) over the rank counts ``nps`` and
    the deck commits ``commits`` (run_case's decks_at)."""
    for c in commits:
        for n in nps:
            try:
                r = run_case(preset, size, seed, var, n, decks_at=c)
            except RuntimeError:
                continue
            # a run stopped by nsteps_max (the deck's 200 000 unless the variant sets it)
            # did not reach final failure: no reference
            if r["steps"] < int(var.get("nsteps_max", 200000)):
                return r
    raise RuntimeError(f"no cached run of {preset} {size} seed {seed} {var} with np {nps} and the decks of {commits}")


def history_summary(h):
    """From the history (step, disp, load, load_left, criticality, broken): the
    displacement and step of the first break, and the inertia on the rise: the held
    loading point's load over the pulled one's, smallest between 20 % of the first-break
    load and the first break (1 = quasi-static)."""
    broken = h[:, 5] > 0
    i1 = int(np.argmax(broken)) if broken.any() else len(h) - 1
    rise = (h[:, 2] > 0.2 * h[i1, 2]) & (np.arange(len(h)) <= i1)
    ratio = h[rise, 3] / h[rise, 2] if rise.any() else np.array([1.0])
    return dict(first_break_step=int(h[i1, 0]), first_break_disp_um=float(h[i1, 1]),
                held_over_pulled_min=float(ratio.min()), held_over_pulled_at_break=float(h[i1, 3] / h[i1, 2]))


# ----------------------------------------------------------------- errors
def wall_set(r, mech=None):
    return {(a, b) for a, b, m in r["walls"] if mech is None or m == mech}


def jaccard(a, b):
    return len(a & b) / len(a | b) if (a or b) else 1.0


def errors(r, ref):
    """Errors of run r against the reference run of its seed (relative; Jaccard)."""
    rel = lambda k: (r[k] - ref[k]) / ref[k] if ref[k] else float(r[k] != ref[k])  # noqa: E731
    return dict(peak=rel("peak_load_nN"), disp_at_peak=rel("disp_at_peak_um"),
                jaccard=jaccard(wall_set(r), wall_set(ref)), ruptures=rel("ruptures"), peels=rel("peels"))


def seed_spread(refs):
    """The spread of the references over the seeds: std/mean of peak, displacement at the
    peak, ruptures, peels; the mean Jaccard of the broken sets of two different seeds."""
    out = {}
    for name, k in (("peak", "peak_load_nN"), ("disp_at_peak", "disp_at_peak_um"), ("ruptures", "ruptures"),
                    ("peels", "peels")):
        x = [r[k] for r in refs]
        out[name] = statistics.stdev(x) / statistics.mean(x) if len(x) > 1 and statistics.mean(x) else 0.0
    pairs = [(a, b) for i, a in enumerate(refs) for b in refs[i + 1:]]
    out["jaccard"] = statistics.mean(jaccard(wall_set(a), wall_set(b)) for a, b in pairs) if pairs else 1.0
    return out


def summarise(runs, ref_runs):
    """Per variant: mean wall/loop time and steps over the seeds, mean and max |error|."""
    by_seed = {r["seed"]: r for r in ref_runs}
    errs = [errors(r, by_seed[r["seed"]]) for r in runs]
    s = dict(wall_s=statistics.mean(r["wall_s"] for r in runs), loop_s=statistics.mean(r["loop_s"] for r in runs),
             steps=statistics.mean(r["steps"] for r in runs), per_seed=errs,
             peak_MPa=[r["peak_stress_MPa"] for r in runs], printed=runs[0]["printed"],
             per_seed_run=[dict(seed=r["seed"], reference=r.get("reference"), steps=r["steps"], loop_s=r["loop_s"], wall_s=r["wall_s"],
                                loadavg_start=r.get("loadavg_start"), first_break_disp_um=
                                r["history_summary"]["first_break_disp_um"], peak_load_nN=r["peak_load_nN"],
                                disp_at_peak_um=r["disp_at_peak_um"], ruptures=r["ruptures"], peels=r["peels"])
                           for r in runs])
    for k in ("peak", "disp_at_peak", "ruptures", "peels"):
        s[f"{k}_err_mean"] = statistics.mean(e[k] for e in errs)
        s[f"{k}_err_max"] = max(abs(e[k]) for e in errs)
    s["jaccard_min"] = min(e["jaccard"] for e in errs)
    s["jaccard_mean"] = statistics.mean(e["jaccard"] for e in errs)
    return s


# ----------------------------------------------------------------- plot
def plot(test, res, spread, png, default=None):
    """Steps to failure (the cost: on a shared machine the wall time is noise, the time
    per step a property of the specimen) against |peak error|, |error of the displacement
    at the peak| and 1 - Jaccard, the default marked, the seed spread
    as shaded bands (an error inside the band is no difference)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axs = plt.subplots(1, 3, figsize=(13, 4.2))
    panels = (("peak_err_max", 100.0 * spread["peak"], "max |peak error| over seeds (%)"),
              ("disp_at_peak_err_max", 100.0 * spread["disp_at_peak"], "max |error of disp. at peak| (%)"),
              ("jaccard_min", 100.0 * (1.0 - spread["jaccard"]), "1 - min Jaccard of broken walls (%)"))
    for ax, (key, band, label) in zip(axs, panels):
        ax.axhspan(0.0, band, color="0.85", label="seed spread")
        for name, s in res.items():
            y = 100.0 * (1.0 - s[key]) if key == "jaccard_min" else 100.0 * s[key]
            mk = dict(marker="*", ms=14, color="C3") if name == default else dict(marker="o", ms=6, color="C0")
            ax.plot(s["steps"], y, ls="none", **mk)
            ax.annotate(name, (s["steps"], y), fontsize=6, xytext=(3, 3), textcoords="offset points")
        ax.set_xscale("log")
        ax.set_xlabel("steps to failure (the cost; wall time per step: JSON)")
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
    axs[0].legend(fontsize=7)
    fig.suptitle(f"{test}: cost to failure against error vs the slow reference (red star: deck default; "
                 f"grey: seed spread)")
    fig.tight_layout()
    fig.savefig(png, dpi=110)
    plt.close(fig)


# ----------------------------------------------------------------- main
def parse_args(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--presets", nargs="+", default=["rt", "tr"])
    ap.add_argument("--size", default="default", choices=["default", "large"])
    ap.add_argument("--reference", nargs="+", help="the slow reference (a variant) of the size, or several: "
                    "with --reference-decks per seed the first cached one: "
                    + "; ".join(f"{k}: {list(v)}" for k, v in REFERENCES.items()) + " (default: the first)")
    ap.add_argument("--seeds", nargs="+", type=int, default=[4711, 1234, 777])
    ap.add_argument("--variants", nargs="+", default=list(VARIANTS), help=f"of {list(VARIANTS)}")
    ap.add_argument("--np", type=int, default=1, dest="np_")
    ap.add_argument("--jobs", type=int, default=2, help="runs at once (1 rank each)")
    ap.add_argument("--fresh", action="store_true", help="run again what is cached")
    ap.add_argument("--quick", action="store_true", help=f"RT, seed 4711, variants {QUICK}")
    ap.add_argument("--list", action="store_true", help="print the variants and exit")
    ap.add_argument("--no-reference", action="store_true", help="run the variants only (no errors)")
    ap.add_argument("--reference-np", type=int, nargs="+", default=None,
                    help="rank counts of the reference runs, the first cached one per seed (default --np; "
                    "the errors do not depend on it beyond round-off)")
    ap.add_argument("--reference-decks", nargs="+", default=None, metavar="COMMIT",
                    help="read back the reference runs made with the decks (examples/common/*.lmp) of one of "
                    "these commits (the first cached per seed), e.g. 6603963 636241c: after a change of the "
                    "decks the references are not run again")
    ap.add_argument("--tag", default="", help="suffix of the result files (JSON, PNG)")
    a = ap.parse_args(argv)
    unknown = set(a.variants) - set(VARIANTS)
    if unknown:
        ap.error(f"unknown variants {sorted(unknown)}; known: {list(VARIANTS)}")
    refs = REFERENCES[a.size]
    a.reference = a.reference or [next(iter(refs))]
    bad = [r for r in a.reference if r not in refs]
    if bad:
        ap.error(f"--reference {bad}: the {a.size} size has {list(refs)}")
    if len(a.reference) > 1 and a.reference_decks is None:
        ap.error("several --reference need --reference-decks (they are read back, the first cached per seed)")
    a.reference_variants = [refs[r] for r in a.reference]
    a.reference_variant = a.reference_variants[0]
    if a.quick:
        C.use_quick_results()
        a.presets, a.seeds, a.variants = ["rt"], a.seeds[:1], QUICK
    return a


def run_all(a):
    """Every (preset, seed) reference and variant, a.jobs at once; slowest first."""
    ref = VARIANTS[a.reference_variant]
    ref_np = a.reference_np or [a.np_]
    cases = [] if a.no_reference else [(p, s, "reference", ref) for p in a.presets for s in a.seeds]
    cases += [(p, s, n, VARIANTS[n]) for p in a.presets for n in a.variants for s in a.seeds]
    out = {}
    C.find_lmp()    # the binary's snapshot, once, before the threads

    def one(p, s, n, var):
        if n != "reference":
            return run_case(p, a.size, s, var, a.np_, a.fresh)
        if a.reference_decks is None:
            return run_case(p, a.size, s, var, ref_np[0], a.fresh)
        for name in a.reference_variants:
            try:
                return {**cached_run(p, a.size, s, VARIANTS[name], ref_np, a.reference_decks), "reference": name}
            except RuntimeError as e:
                err = e
        raise err
    with ThreadPoolExecutor(max_workers=a.jobs) as ex:
        futs = {c[:3]: ex.submit(one, *c) for c in cases}
        for (p, s, n), f in futs.items():
            r = f.result()
            C.log(f"  {p} seed {s} {n}: peak {r['peak_stress_MPa']:.4f} MPa at {r['disp_at_peak_um']:.3f} um, "
                  f"{r['ruptures']} + {r['peels']} walls, {r['steps']} steps, wall {r['wall_s']:.1f} s")
            out.setdefault(p, {}).setdefault(n, []).append(r)
    return out


def main(argv=None):
    a = parse_args(argv)
    if a.list:
        for n, v in VARIANTS.items():
            print(n, v)
        return
    runs = run_all(a)
    if a.no_reference:
        return
    result = dict(reference=a.reference_variants, reference_vars=[VARIANTS[v] for v in a.reference_variants],
                  reference_decks=a.reference_decks, reference_np=a.reference_np, deck_default={p: deck_default(p, a.size) for p in a.presets}, size=a.size, seeds=a.seeds, np=a.np_, jobs=a.jobs,
                  variants={n: VARIANTS[n] for n in a.variants}, tests={},
                  note="wall_s: whole lmp process, `nice`, a.jobs runs at once on the shared machine")
    for p, by in runs.items():
        refs = by.pop("reference")
        spread = seed_spread(refs)
        res = {n: summarise(rs, refs) for n, rs in by.items()}
        res["reference"] = summarise(refs, refs)
        result["tests"][p] = dict(seed_spread=spread, variants=res)
        png = C.RESULTS / f"bench_fracture_{p}_{a.size}{a.tag}.png"
        plot(f"{p.upper()} {a.size}", res, spread, png, deck_default(p, a.size))
        C.log(f"{p}: seed spread {json.dumps({k: round(v, 4) for k, v in spread.items()})}; wrote {png.name}")
        for n, s in res.items():
            C.log(f"  {n:30s} wall {s['wall_s']:7.1f} s  steps {s['steps']:8.0f}  peak err max {100 * s['peak_err_max']:.2f} %"
                  f"  disp {100 * s['disp_at_peak_err_max']:.2f} %  Jaccard min {s['jaccard_min']:.3f}"
                  f"  rup {100 * s['ruptures_err_max']:.1f} %  peel {100 * s['peels_err_max']:.1f} %")
    C.save(f"bench_fracture_{a.size}{a.tag}", result)


if __name__ == "__main__":
    main()
