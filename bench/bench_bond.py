#!/usr/bin/python3
"""Cost per bond and step of bond_style timoshenko against bpm/rotational and harmonic.

The same periodic honeycomb (h = 1.5 l, theta = 12 deg, l = 10 um, ~20 000 and ~180 000
nodes, 1 rank, no pair style: no pair neighbor list is built, which is checked in the
log) is run with

  timoshenko     bond_style timoshenko     + fix nve/bpm/sphere disc  (comm_modify vel yes)
  timoshenko_off the same with newton_bond off (as bpm/rotational)
  bpm            bond_style bpm/rotational break no smooth no + fix nve/bpm/sphere disc
                 (special_bonds lj 0 1 1 coul 1 1 1, newton_bond off, comm_modify vel yes)
  harmonic       bond_style harmonic       + fix nve   (the floor)
  timoshenko@LEVEL  timoshenko with the beam loop forced to instruction-set level LEVEL
                 (WOODBEAM_BEAM_ISA=LEVEL): every level of the build this CPU runs; a
                 level it cannot run is recorded with the CPU flags and lmp's ERROR
  scene          timoshenko + fix gear (disc damp enforce2d) + fix beam/break
                 checking every step (thresholds out of reach): the whole step of the
                 fracture decks without output, against harmonic + nve
  scene@LEVEL    the scene with beam loop and Gear passes forced to LEVEL
  timoshenko_base  timoshenko with another binary (--base-lmp, e.g. the build before a
                 kernel change): before/after in the same run

from the same slightly deformed state (reference stored at the first run, then
displace_atoms random). The times are LAMMPS' own: "Bond" (the bond style's compute)
and the whole loop, divided by (number of bonds x steps). Runs alternate between the
styles and the best of ``--repeat`` is kept (the machine is shared). Ratios are
measured in this one run and written to bench/results/bench_bond.json, with the CPU
(/proc/cpuinfo model and flags) and the level each run's log names.

    /usr/bin/python3 bench/bench_bond.py [--sizes 20000 180000] [--repeat 5] [--quick]
                                         [--base-lmp DIR/lmp]
"""
import argparse
import json
import math
import os
import platform
import re
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]
sys.path[:0] = [str(REPO / "unittest" / "python"), str(REPO / "tools")]   # beamlib uses woodspec
import beamlib as bl   # noqa: E402

L_WALL, H_WALL, THETA = 10.0, 15.0, 12.0
E, W, DEPTH = 1.1e7, 3.0, 1.0             # 11 GPa in micro units (1e3 Pa), wall 3 um
RHO = 1.5                                 # pg/um^3 (cell wall substance)


from common import locate_lmp as find_lmp  # noqa: E402


def lattice_for(nodes):
    n = int(round(math.sqrt(nodes / 4.0)))
    lat = bl.honeycomb(n, n, L_WALL, h=H_WALL, theta_deg=THETA, periodic=True)
    return lat


def write_lattice(d, lat):
    # node mass = wall material of 1.5 walls around it; disc radius w
    mass = RHO * W * DEPTH * (H_WALL + 2 * L_WALL) / 2.0
    r = W
    bl.write_data(d / "data.lat", lat["pos"], lat["bonds"], lat["box"], diameter=2 * r,
                  density=mass / (4.0 / 3.0 * math.pi * r ** 3), bond_types=lat["kind"] + 1)
    return mass


def time_step(mass):
    ka = E * W * DEPTH / L_WALL
    wmax = math.sqrt(2 * 3 * ka / mass) * 2       # generous Gershgorin-like estimate
    return 0.1 / wmax


# the periodic honeycomb's walls wrap around the box: references by the minimum image
TIMOSHENKO = f"bond_style timoshenko reference minimum_image\nbond_coeff * {E} {W} {DEPTH}"
STYLE = {
    "timoshenko": dict(newton="on", comm="comm_modify vel yes", special="",
                       bond=TIMOSHENKO,
                       fix="fix integ all nve/bpm/sphere disc"),
    "timoshenko_off": dict(newton="off", comm="comm_modify vel yes", special="",
                           bond=TIMOSHENKO,
                           fix="fix integ all nve/bpm/sphere disc"),
    "bpm": dict(newton="off", comm="comm_modify vel yes", special="special_bonds lj 0 1 1 coul 1 1 1",
                bond=None, fix="fix integ all nve/bpm/sphere disc"),
    "harmonic": dict(newton="on", comm="", special="",
                     bond=None, fix="fix integ all nve"),
    "scene": dict(newton="on", comm="comm_modify vel yes", special="",
                  bond=TIMOSHENKO,
                  fix="fix integ all gear disc damp 10.0 10.0 enforce2d\n"
                      "fix brk all beam/break weibull 6 1.0 4711 p2 2.0 nevery 1"),
}
ISA_RE = re.compile(r"beam loop compiled for (\S+) \(levels of this build: ([^)]*)\)")


def base_style(variant):
    """timoshenko@x86-64-v3 -> timoshenko; timoshenko_base -> timoshenko."""
    v = variant.split("@")[0]
    return "timoshenko" if v == "timoshenko_base" else v


def bond_lines(style):
    if style == "bpm":
        ka = E * W * DEPTH / L_WALL
        kb = E * DEPTH * W ** 3 / 12.0 / L_WALL
        big = 1e30
        return ("bond_style bpm/rotational break no smooth no\n"
                f"bond_coeff * {ka} {0.5 * ka} {kb} {kb} {big} {big} {big} {big} 0 0 0 0")
    if style == "harmonic":
        ka = E * W * DEPTH / L_WALL
        return (f"bond_style harmonic\nbond_coeff 1 {0.5 * ka} {H_WALL}\n"
                f"bond_coeff 2 {0.5 * ka} {L_WALL}")
    return STYLE[style]["bond"]


def script(style, dt, nsteps):
    s = STYLE[style]
    return f"""
units micro
dimension 2
boundary p p p
atom_style bpm/sphere
atom_modify map array
newton on {s['newton']}
{s['comm']}
{s['special']}
read_data data.lat
{bond_lines(style)}
neighbor 0.5 bin
neigh_modify every 10 delay 0 check yes
timestep {dt!r}
thermo_style custom step ebond
thermo {nsteps}
run 0
displace_atoms all random 0.05 0.05 0.0 4242 units box
{s['fix']}
run {nsteps}
"""


def parse(text):
    m = re.search(r"Loop time of ([0-9.eE+-]+) on 1 procs for (\d+) steps",
                  text[text.rfind("Loop time of"):])
    loop, steps = float(m.group(1)), int(m.group(2))
    sect = text[text.rfind("MPI task timing breakdown"):]
    times = {}
    for line in sect.splitlines():
        p = [x.strip() for x in line.split("|")]
        if len(p) >= 6 and p[0] in ("Pair", "Bond", "Neigh", "Comm", "Output", "Modify", "Other"):
            times[p[0]] = float(p[2])
    nbonds = int(re.search(r"(\d+) bonds", text).group(1))
    nlists = re.findall(r"(\d+) neighbor lists, perpetual/occasional/extra", text)
    # no pair style: LAMMPS builds no pair neighbor list (no "Neighbor list info"
    # block, zero neighbors); the Neigh time is the bond topology only
    no_pair_list = ("Neighbor list info" not in text and "Total # of neighbors = 0" in text
                    and all(int(x) == 0 for x in nlists))
    return dict(loop=loop, steps=steps, times=times, nbonds=nbonds, no_pair_list=no_pair_list)


def lmp_env(lmp, isa=None):
    env = dict(os.environ)
    env.pop("WOODBEAM_BEAM_ISA", None)
    if isa:
        env["WOODBEAM_BEAM_ISA"] = isa
    lib = Path(lmp).parent / "liblammps.so.0"
    if lib.exists():    # a snapshot (snapshot()) or a build directory
        env["LD_LIBRARY_PATH"] = str(lib.parent) + os.pathsep + env.get("LD_LIBRARY_PATH", "")
    return env


_KNOWS_REFERENCE = {}


def knows_reference(lmp):
    """Whether lmp's bond_style timoshenko takes the keyword reference (a --base-lmp built
    before it takes the minimum image without it)."""
    if lmp not in _KNOWS_REFERENCE:
        deck = "units micro\ndimension 2\natom_style bpm/sphere\nbond_style timoshenko reference minimum_image\n"
        p = subprocess.run([lmp, "-log", "none", "-screen", "none"], input=deck, capture_output=True, text=True,
                           env=lmp_env(lmp))
        _KNOWS_REFERENCE[lmp] = p.returncode == 0
    return _KNOWS_REFERENCE[lmp]


def run(lmp, d, variant, dt, nsteps, isa=None, check=True):
    style = base_style(variant)
    tag = variant.replace("@", "_")
    text = script(style, dt, nsteps)
    if variant == "timoshenko_base" and not knows_reference(lmp):
        text = text.replace(" reference minimum_image", "")
    (d / f"in.{tag}").write_text(text)
    t0 = time.time()
    p = subprocess.run([lmp, "-in", f"in.{tag}", "-log", f"log.{tag}", "-screen", "none"],
                       cwd=d, capture_output=True, text=True, env=lmp_env(lmp, isa))
    log_text = (d / f"log.{tag}").read_text() if (d / f"log.{tag}").exists() else ""
    if p.returncode != 0:
        if not check:
            return dict(error=(log_text + p.stdout + p.stderr)[-600:])
        raise RuntimeError(log_text[-3000:] + p.stderr)
    text = log_text
    r = parse(text)
    m = ISA_RE.search(text)
    if m:
        r["isa"], r["isa_levels"] = m.group(1), m.group(2)
    r["wall"] = time.time() - t0
    if "WARNING" in text:
        r["warnings"] = sorted(set(l for l in text.splitlines() if l.startswith("WARNING")))
    return r


def profile(lmp, quick):
    """perf record of a 20 000-node timoshenko run: where the time goes."""
    import shutil
    if not shutil.which("perf"):
        return dict(error="perf not found")
    lat = lattice_for(2000 if quick else 20000)
    with tempfile.TemporaryDirectory() as td:
        d = Path(td)
        mass = write_lattice(d, lat)
        (d / "in.prof").write_text(script("timoshenko", time_step(mass), 100 if quick else 600))
        p = subprocess.run(["perf", "record", "-q", "-o", "perf.data", lmp, "-in", "in.prof",
                            "-log", "none", "-screen", "none"], cwd=d, capture_output=True, text=True,
                           env=lmp_env(lmp))
        if p.returncode != 0:
            return dict(error=p.stderr[-1000:])
        rep = subprocess.run(["perf", "report", "-i", "perf.data", "--no-children", "--stdio",
                              "--sort", "symbol", "--percent-limit", "0.5"], cwd=d,
                             capture_output=True, text=True).stdout
    top = []
    for line in rep.splitlines():
        m = re.match(r"\s+([0-9.]+)%\s+\[\.\]\s+(\S+(?: \S+)*)", line)
        if m:
            top.append((m.group(2), float(m.group(1))))
    return dict(top=top[:15])


def cpu_info():
    """The CPU as /proc/cpuinfo names it, and the flags that decide the loop's levels."""
    model, flags = "", set()
    for line in open("/proc/cpuinfo"):
        if line.startswith("model name") and not model:
            model = line.split(":", 1)[1].strip()
        if line.startswith("flags") and not flags:
            flags = set(line.split(":", 1)[1].split())
    return dict(model=model, cores=os.cpu_count(), avx2="avx2" in flags, fma="fma" in flags,
                avx512=sorted(f for f in flags if f.startswith("avx512")))


def snapshot(lmp, dest):
    """lmp and its liblammps.so.0 copied to dest: A/B runs use the same binaries even if
    the build is relinked meanwhile."""
    import shutil
    real = Path(shutil.which(lmp) or lmp).resolve()
    dest.mkdir(parents=True, exist_ok=True)
    shutil.copy2(real, dest / "lmp")
    lib = real.parent / "liblammps.so.0"
    if lib.exists():
        shutil.copy2(lib.resolve(), dest / "liblammps.so.0")
    return str(dest / "lmp")


def levels(lmp, d, dt):
    """The level the default dispatch picks, the build's levels, and which run here
    (a level this CPU cannot run: lmp's ERROR)."""
    r = run(lmp, d, "timoshenko", dt, 10)
    auto, names = r["isa"], r["isa_levels"].split(", ")
    runnable, refused = [], {}
    for lv in names:
        t = run(lmp, d, "timoshenko@" + lv, dt, 10, isa=lv, check=False)
        if "error" in t:
            refused[lv] = next((l for l in t["error"].splitlines() if "ERROR" in l), t["error"])
        else:
            assert t["isa"] == lv, (lv, t["isa"])
            runnable.append(lv)
    return dict(auto=auto, build=names, runnable=runnable, refused=refused)


def measure(lmp, base_lmp, d, dt, nb, variants, repeat, target):
    """Alternating runs of every variant, best of repeat (bond time and loop time apart)."""
    step_scale = {"bpm": 0.25, "harmonic": 4.0}
    base = max(20, int(target / nb))
    best, runs = {}, {}
    names = list(variants)
    for rep in range(repeat):
        # the order rotates from one round to the next: no variant always runs first
        for v in names[rep % len(names):] + names[:rep % len(names)]:
            isa = variants[v]
            nsteps = max(10, int(base * step_scale.get(base_style(v), 1.0)))
            r = run(base_lmp if v == "timoshenko_base" else lmp, d, v, dt, nsteps, isa=isa)
            assert r["nbonds"] == nb
            assert r["times"].get("Pair", 0.0) == 0.0
            assert r["no_pair_list"], "a pair neighbor list was built"
            r["bond_per_bondstep_ns"] = 1e9 * r["times"]["Bond"] / (nb * r["steps"])
            r["loop_per_bondstep_ns"] = 1e9 * r["loop"] / (nb * r["steps"])
            r["breakdown_per_bondstep_ns"] = {k: 1e9 * t / (nb * r["steps"]) for k, t in r["times"].items()}
            runs.setdefault(v, []).append({k: r[k] for k in ("bond_per_bondstep_ns", "loop_per_bondstep_ns",
                                                              "steps", "isa") if k in r})
            b = best.setdefault(v, dict(r, best_bond_ns=r["bond_per_bondstep_ns"]))
            b["best_bond_ns"] = min(b["best_bond_ns"], r["bond_per_bondstep_ns"])
            if r["loop_per_bondstep_ns"] < b["loop_per_bondstep_ns"]:
                best[v] = dict(r, best_bond_ns=b["best_bond_ns"])
            print(f"  {v:24s} rep {rep}: {r['steps']} steps, bond {r['bond_per_bondstep_ns']:.2f} ns, "
                  f"loop {r['loop_per_bondstep_ns']:.2f} ns per bond-step ({r.get('isa', '-')})", flush=True)
    return best, runs


def ratios_of(best):
    """Bond-time ratios of every timoshenko variant (best of N), whole-step ratio of the scene."""
    bond = {v: r["best_bond_ns"] for v, r in best.items()}
    loop = {v: r["loop_per_bondstep_ns"] for v, r in best.items()}
    out = {}
    for v in best:
        if base_style(v) != "timoshenko" or v == "timoshenko_off":
            continue
        out[f"bpm_over_{v}_bond"] = bond["bpm"] / bond[v]
        out[f"{v}_over_harmonic_bond"] = bond[v] / bond["harmonic"]
        out[f"{v}_target_10x_vs_bpm_met"] = out[f"bpm_over_{v}_bond"] >= 10.0
        out[f"{v}_target_2.5x_vs_harmonic_met"] = out[f"{v}_over_harmonic_bond"] <= 2.5
    out["bpm_over_timoshenko_off_bond"] = bond["bpm"] / bond["timoshenko_off"]
    out["timoshenko_over_harmonic_loop"] = loop["timoshenko"] / loop["harmonic"]
    for v in best:
        if base_style(v) == "scene":
            out[f"{v}_over_harmonic_loop"] = loop[v] / loop["harmonic"]
            out[f"{v}_target_3x_vs_harmonic_nve_met"] = out[f"{v}_over_harmonic_loop"] <= 3.0
    if "timoshenko_base" in bond:
        out["timoshenko_base_over_timoshenko_bond"] = bond["timoshenko_base"] / bond["timoshenko"]
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sizes", type=int, nargs="+", default=[20000, 180000])
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--quick", action="store_true", help="2000 nodes, few steps (smoke test)")
    ap.add_argument("--target-bond-steps", type=float, default=4e7,
                    help="bonds x steps per timoshenko run (others scaled)")
    ap.add_argument("--base-lmp", help="a second lmp (e.g. the build before a change): variant timoshenko_base")
    ap.add_argument("--out", default=str(REPO / "bench" / "results" / "bench_bond.json"))
    ap.add_argument("--no-profile", action="store_true",
                    help="skip the perf profile of timoshenko (done when the 2.5x target is missed)")
    args = ap.parse_args()
    if args.quick:
        args.sizes, args.repeat, args.target_bond_steps = [2000], 1, 2e6
    work = Path(tempfile.mkdtemp(prefix="bench_bond_"))
    lmp = snapshot(find_lmp(), work / "bin")
    base_lmp = snapshot(args.base_lmp, work / "bin-base") if args.base_lmp else None
    results = dict(lmp=find_lmp(), base_lmp=args.base_lmp, host=platform.node(), cpu=cpu_info(),
                   command="/usr/bin/python3 bench/bench_bond.py " + " ".join(sys.argv[1:]),
                   git=subprocess.run(["git", "-C", str(REPO), "rev-parse", "--short", "HEAD"], capture_output=True,
                                      text=True).stdout.strip(),
                   date=time.strftime("%Y-%m-%d %H:%M:%S"), loadavg_start=os.getloadavg(), sizes={})
    for nodes in args.sizes:
        lat = lattice_for(nodes)
        with tempfile.TemporaryDirectory() as td:
            d = Path(td)
            dt = time_step(write_lattice(d, lat))
            nb = len(lat["bonds"])
            lv = results.setdefault("levels", levels(lmp, d, dt))
            variants = {"timoshenko": None}
            variants.update({f"timoshenko@{x}": x for x in lv["runnable"] if x != lv["auto"]})
            if base_lmp:
                variants["timoshenko_base"] = None
            variants.update({v: None for v in ("timoshenko_off", "bpm", "harmonic", "scene")})
            # the whole step at the other levels (WOODBEAM_BEAM_ISA sets beam loop and Gear passes)
            variants.update({f"scene@{x}": x for x in lv["runnable"] if x != lv["auto"]})
            best, runs = measure(lmp, base_lmp, d, dt, nb, variants, args.repeat, args.target_bond_steps)
        ratios = ratios_of(best)
        results["sizes"][str(len(lat["pos"]))] = dict(nodes=len(lat["pos"]), bonds=nb, dt=dt, best=best,
                                                     runs=runs, ratios=ratios)
        print(f"{len(lat['pos'])} nodes, {nb} bonds (default dispatch: {lv['auto']}; "
              f"not runnable here: {', '.join(lv['refused']) or 'none'}):")
        for k, v in ratios.items():
            print(f"  {k:44s} {v if isinstance(v, bool) else f'{v:.2f}'}")
    results["loadavg_end"] = os.getloadavg()
    missed = any(not v["ratios"]["timoshenko_target_2.5x_vs_harmonic_met"] for v in results["sizes"].values())
    if missed and not args.no_profile:
        results["profile"] = profile(lmp, args.quick)
        print("perf profile of timoshenko (self time, % of all samples):")
        for sym, pct in results["profile"].get("top", []):
            print(f"  {pct:6.2f}%  {sym}")
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(results, indent=1, default=str))
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
