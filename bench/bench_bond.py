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

from the same slightly deformed state (reference stored at the first run, then
displace_atoms random). The times are LAMMPS' own: "Bond" (the bond style's compute)
and the whole loop, divided by (number of bonds x steps). Runs alternate between the
styles and the best of ``--repeat`` is kept (the machine is shared). Ratios are
measured in this one run and written to bench/results/bench_bond.json.

    /usr/bin/python3 bench/bench_bond.py [--sizes 20000 180000] [--repeat 2] [--quick]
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


STYLE = {
    "timoshenko": dict(newton="on", comm="comm_modify vel yes", special="",
                       bond=f"bond_style timoshenko\nbond_coeff * {E} {W} {DEPTH}",
                       fix="fix integ all nve/bpm/sphere disc"),
    "timoshenko_off": dict(newton="off", comm="comm_modify vel yes", special="",
                           bond=f"bond_style timoshenko\nbond_coeff * {E} {W} {DEPTH}",
                           fix="fix integ all nve/bpm/sphere disc"),
    "bpm": dict(newton="off", comm="comm_modify vel yes", special="special_bonds lj 0 1 1 coul 1 1 1",
                bond=None, fix="fix integ all nve/bpm/sphere disc"),
    "harmonic": dict(newton="on", comm="", special="",
                     bond=None, fix="fix integ all nve"),
}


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


def run(lmp, d, style, dt, nsteps):
    (d / f"in.{style}").write_text(script(style, dt, nsteps))
    t0 = time.time()
    p = subprocess.run([lmp, "-in", f"in.{style}", "-log", f"log.{style}", "-screen", "none"],
                       cwd=d, capture_output=True, text=True)
    if p.returncode != 0:
        raise RuntimeError((d / f"log.{style}").read_text()[-3000:] + p.stderr)
    text = (d / f"log.{style}").read_text()
    r = parse(text)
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
                            "-log", "none", "-screen", "none"], cwd=d, capture_output=True, text=True)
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


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sizes", type=int, nargs="+", default=[20000, 180000])
    ap.add_argument("--repeat", type=int, default=2)
    ap.add_argument("--quick", action="store_true", help="2000 nodes, few steps (smoke test)")
    ap.add_argument("--target-bond-steps", type=float, default=4e7,
                    help="bonds x steps per timoshenko run (others scaled)")
    ap.add_argument("--out", default=str(REPO / "bench" / "results" / "bench_bond.json"))
    ap.add_argument("--no-profile", action="store_true",
                    help="skip the perf profile of timoshenko (done when the 2.5x target is missed)")
    args = ap.parse_args()
    if args.quick:
        args.sizes, args.repeat, args.target_bond_steps = [2000], 1, 2e6
    lmp = find_lmp()
    results = dict(lmp=lmp, host=platform.node(), cpu=platform.processor() or platform.machine(),
                   date=time.strftime("%Y-%m-%d %H:%M:%S"), sizes={})
    # bpm/rotational is slow: fewer steps so that each run takes comparable time
    step_scale = {"timoshenko": 1.0, "timoshenko_off": 1.0, "bpm": 0.25, "harmonic": 4.0}
    for nodes in args.sizes:
        lat = lattice_for(nodes)
        with tempfile.TemporaryDirectory() as td:
            d = Path(td)
            mass = write_lattice(d, lat)
            dt = time_step(mass)
            nb = len(lat["bonds"])
            base = max(20, int(args.target_bond_steps / nb))
            best = {}
            for rep in range(args.repeat):
                for style in STYLE:
                    nsteps = max(10, int(base * step_scale[style]))
                    r = run(lmp, d, style, dt, nsteps)
                    assert r["nbonds"] == nb
                    assert r["times"].get("Pair", 0.0) == 0.0
                    assert r["no_pair_list"], "a pair neighbor list was built"
                    r["bond_per_bondstep_ns"] = 1e9 * r["times"]["Bond"] / (nb * r["steps"])
                    r["loop_per_bondstep_ns"] = 1e9 * r["loop"] / (nb * r["steps"])
                    r["breakdown_per_bondstep_ns"] = {k: 1e9 * v / (nb * r["steps"])
                                                      for k, v in r["times"].items()}
                    if style not in best or r["loop_per_bondstep_ns"] < best[style]["loop_per_bondstep_ns"]:
                        best[style] = r
                    print(f"  {len(lat['pos'])} nodes {style:15s} rep {rep}: {r['steps']} steps, "
                          f"bond {r['bond_per_bondstep_ns']:.1f} ns, loop {r['loop_per_bondstep_ns']:.1f} ns "
                          f"per bond-step", flush=True)
        t, b, h = best["timoshenko"], best["bpm"], best["harmonic"]
        ratios = {
            "bpm_over_timoshenko_bond": b["bond_per_bondstep_ns"] / t["bond_per_bondstep_ns"],
            "bpm_over_timoshenko_loop": b["loop_per_bondstep_ns"] / t["loop_per_bondstep_ns"],
            "bpm_over_timoshenko_off_bond": b["bond_per_bondstep_ns"] / best["timoshenko_off"]["bond_per_bondstep_ns"],
            "timoshenko_over_harmonic_bond": t["bond_per_bondstep_ns"] / h["bond_per_bondstep_ns"],
            "timoshenko_over_harmonic_loop": t["loop_per_bondstep_ns"] / h["loop_per_bondstep_ns"],
        }
        ratios["target_10x_vs_bpm_met"] = ratios["bpm_over_timoshenko_bond"] >= 10.0
        ratios["target_2.5x_vs_harmonic_met"] = ratios["timoshenko_over_harmonic_bond"] <= 2.5
        results["sizes"][str(len(lat["pos"]))] = dict(nodes=len(lat["pos"]), bonds=len(lat["bonds"]),
                                                     dt=dt, best=best, ratios=ratios)
        print(f"{len(lat['pos'])} nodes, {len(lat['bonds'])} bonds:")
        for k, v in ratios.items():
            print(f"  {k:34s} {v if isinstance(v, bool) else f'{v:.2f}'}")
    missed = any(not v["ratios"]["target_2.5x_vs_harmonic_met"] for v in results["sizes"].values())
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
