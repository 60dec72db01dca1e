#!/usr/bin/python3
"""Benchmark fix gear against velocity Verlet (fix nve/bpm/sphere disc) on a honeycomb.

Two cases on a regular Timoshenko honeycomb of ~20 000 nodes (the specimen tool's lattice):
  vibrating - free lattice, from rest, smooth initial displacement + node rotations;
  loaded    - bottom row held (fix setforce 0 0 0), top row pulled by a constant
              force from t = 0 (step load), undamped.
For each case and integrator, dt is swept (as fractions of 1/omega_max, omega_max from
the Gershgorin bound that fix gear prints); the error at a fixed time T is measured
against a tiny-dt Gear reference (max over nodes of |x - x_ref| + |y - y_ref|, and of
|theta - theta_ref|), together with the wall time. The cost of one step of each
integrator is measured side by side (alternating runs, best of several).

Writes bench/results/gear_vs_verlet.json and bench/results/gear_vs_verlet.png.
Default run: a few minutes on 2 cores. --quick: small lattice, for a smoke test.

    /usr/bin/python3 bench/bench_gear.py [--nx 100 --ny 100] [--quick]
"""
import argparse
import json
import math
import os
import re
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]
E_WALL, W_WALL, DEPTH, L_WALL = 1000.0, 1.0, 1.0, 10.0
C_GEAR = 1.1065666703
GEAR = "gear"
VERLET = "nve/bpm/sphere disc"


from common import locate_lmp as find_lmp  # noqa: E402

sys.path.insert(0, str(REPO / "tools"))
from woodspec.lammps_io import read_dump, write_data as write_lammps_data  # noqa: E402
from woodspec.lattice import HexLattice  # noqa: E402


def write_data(path, nx, ny, margin=40.0):
    """Regular honeycomb (walls L_WALL) of about nx x ny cells: nx x ceil(ny/2) periods of
    the specimen tool's lattice. Returns (nodes, beams, ymin, ymax)."""
    lat = HexLattice(h=L_WALL, l=L_WALL, theta=math.radians(30.0))
    pos, b, _ = lat.patch(0, nx, 0, (ny + 1) // 2)
    x, y = pos[:, 0], pos[:, 1]
    box = (x.min() - margin, x.max() + margin, y.min() - margin, y.max() + margin)
    with open(path, "w") as fh:
        write_lammps_data(fh, f"honeycomb {nx}x{ny} for bench_gear", box, pos, 2.0, 1.0, bonds=b)
    return len(x), len(b), float(y.min()), float(y.max())


HEAD = f"""units micro
dimension 2
boundary f f p
atom_style bpm/sphere
read_data hc.data
bond_style timoshenko
bond_coeff 1 {E_WALL} {W_WALL} {DEPTH}
comm_modify vel yes
neighbor 1.0 bin
timestep {{dt!r}}
compute gq all property/atom quatw quatk
run 0 post no
"""
CASES = {
    "vibrating": """variable dx atom 0.5*sin(0.013*y)*cos(0.011*x)
variable dy atom 0.3*cos(0.017*x)
displace_atoms all move v_dx v_dy 0
variable rot atom 3.0*sin(0.05*x+0.03*y)
set group all quat 0 0 1 v_rot
""",
    "loaded": """group bottom variable yb
group top variable yt
fix hold bottom setforce 0.0 0.0 0.0
fix pull top addforce 0.0 {fpull} 0.0
""",
}


def run_lmp(lmp, cwd, script):
    (cwd / "in.bench").write_text(script)
    t0 = time.perf_counter()
    p = subprocess.run([lmp, "-in", "in.bench", "-log", "log.lammps", "-screen", "none"],
                       cwd=cwd, capture_output=True, text=True, stdin=subprocess.DEVNULL)
    wall = time.perf_counter() - t0
    log = (cwd / "log.lammps").read_text() if (cwd / "log.lammps").exists() else ""
    if p.returncode != 0:
        raise RuntimeError(f"lmp failed:\n{(log + p.stdout + p.stderr)[-3000:]}")
    loops = [float(m) for m in re.findall(r"Loop time of ([0-9.eE+-]+) on", log)]
    modify = [float(m) for m in re.findall(r"^Modify\s*\|\s*([0-9.eE+-]+)", log, re.M)]
    return log, wall, loops, modify


def read_state(path):
    a = read_dump(path, last=True).data
    a = a[np.argsort(a[:, 0])]
    th = 2.0 * np.arctan2(a[:, 4], a[:, 3])
    return a[:, 1], a[:, 2], th


def simulate(lmp, work, case, integ, dt, nsteps, yb, yt, fpull):
    pre = CASES[case].format(fpull=fpull)
    var = f"variable yb atom y<{yb + 1.0}\nvariable yt atom y>{yt - 1.0}\n"
    script = HEAD.format(dt=dt) + var + pre + f"""
fix 1 all {integ}
fix 2d all enforce2d
thermo {max(nsteps, 1)}
run {nsteps}
write_dump all custom final.txt id x y c_gq[1] c_gq[2] modify sort id format float %.17g
"""
    log, wall, loops, _ = run_lmp(lmp, work, script)
    return read_state(work / "final.txt"), loops[-1], log


def err(a, b):
    (x, y, t), (xr, yr, tr) = a, b
    ex = float(np.max(np.abs(x - xr) + np.abs(y - yr)))
    et = float(np.max(np.abs(np.remainder(t - tr + np.pi, 2 * np.pi) - np.pi)))
    return ex, et


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--nx", type=int, default=100)
    ap.add_argument("--ny", type=int, default=100)
    ap.add_argument("--periods", type=float, default=20.0,
                    help="run length T in periods of the stiffest mode, 2 pi/omega_max")
    ap.add_argument("--cost-steps", type=int, default=300)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--quick", action="store_true", help="20x20 cells, for a smoke test")
    ap.add_argument("--out", default=str(REPO / "bench" / "results"))
    a = ap.parse_args(argv)
    if a.quick:
        a.nx, a.ny, a.cost_steps, a.repeat = 20, 20, 200, 2
    lmp = find_lmp()
    out = Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    t_start = time.perf_counter()

    with tempfile.TemporaryDirectory(prefix="bench_gear_") as tmp:
        work = Path(tmp)
        natoms, nbonds, ymin, ymax = write_data(work / "hc.data", a.nx, a.ny)
        print(f"honeycomb {a.nx}x{a.ny}: {natoms} nodes, {nbonds} beams", flush=True)
        fpull = 0.2 * E_WALL * W_WALL * DEPTH * 1e-3     # 0.1 % strain of one wall, per node
        # omega_max from fix gear's Gershgorin bound
        log, _, _, _ = run_lmp(lmp, work, HEAD.format(dt=1e-3) + "fix 1 all gear\nrun 0\n")
        wmax = float(re.search(r"omega_max <= ([0-9.eE+-]+)", log).group(1))
        print(f"omega_max <= {wmax:.6g} (Gershgorin), dt_c = {C_GEAR / wmax:.6g}", flush=True)
        T = a.periods * 2 * math.pi / wmax
        h_gear = [0.8, 0.4, 0.2, 0.1, 0.05]
        h_verlet = [1.6, 0.8, 0.4, 0.2, 0.1, 0.05]
        h_ref = 0.0125
        result = {"natoms": natoms, "nbonds": nbonds, "omega_max_bound": wmax,
                  "dt_crit_gear": C_GEAR / wmax, "T": T, "cases": {}}
        for case in CASES:
            n_ref = round(T * wmax / h_ref)
            ref, tref, _ = simulate(lmp, work, case, GEAR, T / n_ref, n_ref, ymin, ymax, fpull)
            print(f"[{case}] reference: Gear, {n_ref} steps, {tref:.1f} s", flush=True)
            rows = []
            for integ, hs in ((GEAR, h_gear), (VERLET, h_verlet)):
                for h in hs:
                    n = max(1, round(T * wmax / h))
                    try:
                        st, loop, _ = simulate(lmp, work, case, integ, T / n, n, ymin, ymax, fpull)
                        ex, et = err(st, ref)
                    except RuntimeError as e:       # blow-up caught by fix gear
                        loop, ex, et = float("nan"), float("inf"), float("inf")
                        print(f"  {integ} w dt = {h}: failed ({str(e).splitlines()[-2][:120]})")
                    if not (np.isfinite(ex) and ex < 1e3):
                        ex, et = float("inf"), float("inf")
                    rows.append({"integrator": integ, "omega_dt": h, "dt": T / n, "steps": n,
                                 "loop_time_s": loop, "err_x": ex, "err_theta": et})
                    print(f"  {integ:20s} w dt = {h:<6} steps {n:6d}  time {loop:8.3f} s  "
                          f"err x {ex:.3e}  theta {et:.3e}", flush=True)
            result["cases"][case] = {"reference_steps": n_ref, "runs": rows}

        # cost of one step, side by side (alternating, best of a.repeat)
        h = 0.1
        dt = h / wmax
        best = {GEAR: [float("inf")] * 2, VERLET: [float("inf")] * 2}
        for r in range(a.repeat):
            for integ in (GEAR, VERLET):
                script = HEAD.format(dt=dt) + CASES["vibrating"] + f"""
fix 1 all {integ}
fix 2d all enforce2d
thermo {a.cost_steps}
run {a.cost_steps}
"""
                _, _, loops, modify = run_lmp(lmp, work, script)
                best[integ][0] = min(best[integ][0], loops[-1] / a.cost_steps)
                best[integ][1] = min(best[integ][1], modify[-1] / a.cost_steps)
        ratio = best[GEAR][0] / best[VERLET][0]
        ratio_mod = best[GEAR][1] / best[VERLET][1]
        result["cost"] = {"steps": a.cost_steps, "repeat": a.repeat,
                          "gear_step_s": best[GEAR][0], "verlet_step_s": best[VERLET][0],
                          "gear_modify_step_s": best[GEAR][1],
                          "verlet_modify_step_s": best[VERLET][1],
                          "ratio_step": ratio, "ratio_integrator_only": ratio_mod}
        print(f"cost per step: gear {best[GEAR][0] * 1e3:.3f} ms, verlet {best[VERLET][0] * 1e3:.3f} ms,"
              f" ratio {ratio:.3f} (integrator alone, 'Modify' time incl. enforce2d: {ratio_mod:.2f})")

    result["bench_wall_s"] = time.perf_counter() - t_start
    (out / "gear_vs_verlet.json").write_text(json.dumps(result, indent=1))
    plot(result, out / "gear_vs_verlet.png")
    print(f"wrote {out / 'gear_vs_verlet.json'} and .png ({result['bench_wall_s']:.0f} s)")
    return 0


def plot(result, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, len(result["cases"]), figsize=(11, 4.5), squeeze=False)
    for ax, (case, d) in zip(axes[0], result["cases"].items()):
        for integ, mk, lab in ((GEAR, "o-", "Gear (5-value)"), (VERLET, "s--", "Verlet (nve/bpm/sphere)")):
            rs = [r for r in d["runs"] if r["integrator"] == integ and math.isfinite(r["err_x"])]
            ax.loglog([r["loop_time_s"] for r in rs], [r["err_x"] for r in rs], mk, label=lab + ", x")
            for r in rs:
                ax.annotate(f"{r['omega_dt']}", (r["loop_time_s"], r["err_x"]), fontsize=7,
                            xytext=(3, 3), textcoords="offset points")
        ax.set_title(f"{case}: {result['natoms']} nodes, T = {result['T']:.3g} us")
        ax.set_xlabel("wall time of the run [s]")
        ax.set_ylabel("max |x - x_ref| + |y - y_ref| [um]")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
    c = result["cost"]
    fig.suptitle(f"fix gear vs velocity Verlet (labels: omega_max*dt); cost per step ratio "
                 f"{c['ratio_step']:.2f}", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)


if __name__ == "__main__":
    sys.exit(main())
