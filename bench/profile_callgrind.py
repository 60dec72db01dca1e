#!/usr/bin/python3
"""Instruction profile (valgrind --tool=callgrind) of the hot loop of the fracture scene.

Periodic block (~2e4 nodes), full scene without dumps (gear, beam/break every step,
viscous damping), `run 50`; collection is switched on only inside Verlet::run, so
read_data and setup are not counted. Instruction counts are repeatable (unlike times on
this shared machine). Writes bench/results/profile_callgrind.txt (callgrind_annotate,
inclusive and exclusive) and bench/results/profile_callgrind.json (share of the
instructions per function, exclusive).

With --sizes N1 N2 ... it instead counts the instructions of the run loop (same scene,
--size-steps steps, no dumps) on blocks of those sizes and fits instructions per step
against N: the exponent of the work done, free of the memory hierarchy that makes the
time per node-step of bench_scaling.py rise once the working set leaves the cache
(bench/results/profile_callgrind_sizes.json).

    /usr/bin/python3 bench/profile_callgrind.py [--nodes 2e4] [--steps 50] [--quick]
    /usr/bin/python3 bench/profile_callgrind.py --sizes 1e3 1e4 1e5 1e6 [--size-steps 10]
"""
import argparse
import re
import shutil
import subprocess
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import common as C  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--nodes", type=float, default=2e4)
    ap.add_argument("--steps", type=int, default=50)
    ap.add_argument("--quick", action="store_true", help="2e3 nodes, 10 steps")
    ap.add_argument("--sizes", type=float, nargs="+", help="instruction counts against size instead")
    ap.add_argument("--size-steps", type=int, default=10)
    a = ap.parse_args()
    if a.quick:
        C.use_quick_results()
        a.nodes, a.steps = 2e3, 10
    if not shutil.which("valgrind"):
        C.log("valgrind not installed (apt-get install valgrind): skipped")
        return
    if a.sizes:
        return sizes(a)
    data, js = C.block(a.nodes)
    outf = run_callgrind(data, js, a.steps, "callgrind.out")
    excl = subprocess.run(["callgrind_annotate", "--threshold=99.5", str(outf)],
                          capture_output=True, text=True).stdout
    incl = subprocess.run(["callgrind_annotate", "--inclusive=yes", "--threshold=99", str(outf)],
                          capture_output=True, text=True).stdout
    C.RESULTS.mkdir(parents=True, exist_ok=True)
    (C.RESULTS / "profile_callgrind.txt").write_text(
        f"# {js['counts']['atoms']} nodes, {js['counts']['bonds']} beams, {a.steps} steps\n"
        "# ===== exclusive =====\n" + "\n".join(excl.splitlines()[:80]) +
        "\n# ===== inclusive =====\n" + "\n".join(incl.splitlines()[:80]) + "\n")
    total = program_total(excl)
    rows = []
    for line in excl.splitlines():
        mm = re.match(r"^\s*([\d,]+)\s+\(\s*([\d.]+)%\)\s+(\S.*?)\s*$", line)
        if mm and "PROGRAM TOTALS" not in line:
            rows.append(dict(ir=int(mm.group(1).replace(",", "")), pct=float(mm.group(2)), fn=mm.group(3)))
    steps_nodes = js["counts"]["atoms"] * a.steps
    res = dict(nodes=js["counts"]["atoms"], beams=js["counts"]["bonds"], steps=a.steps, total_ir=total,
               ir_per_node_step=(total / steps_nodes) if total else None,
               ir_per_beam_step=(total / (js["counts"]["bonds"] * a.steps)) if total else None,
               top=rows[:30])
    C.save("profile_callgrind", res)
    for r in rows[:20]:
        C.log(f"{r['pct']:6.2f}%  {r['fn'][:150]}")
    if total:
        C.log(f"RATIOS profile: {res['ir_per_node_step']:.0f} instructions per node-step, "
              f"{res['ir_per_beam_step']:.0f} per beam-step")


def run_callgrind(data, js, steps, name):
    """callgrind of the scene on `data` (no dumps), collecting inside Verlet::run only."""
    deck = C.scene_deck(data, js, steps, thermo=steps, dump_every=0)
    C.WORK.mkdir(parents=True, exist_ok=True)
    (C.WORK / "cg.lmp").write_text(deck)
    outf = C.WORK / name
    cmd = ["valgrind", "--tool=callgrind", f"--callgrind-out-file={outf}",
           "--toggle-collect=LAMMPS_NS::Verlet::run(int)",
           C.find_lmp(), "-in", "cg.lmp", "-log", "cg.log", "-screen", "none"]
    C.log(" ".join(cmd))
    subprocess.run(cmd, cwd=C.WORK, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=C.mpi_env())
    return outf


def program_total(annotated):
    m = re.search(r"^\s*([\d,]+)\s+\(100\.0%\)\s+PROGRAM TOTALS", annotated, re.M)
    return int(m.group(1).replace(",", "")) if m else None


def sizes(a):
    """Instructions of the run loop per node-step against the block size."""
    import numpy as np
    rows = []
    for n in a.sizes:
        data, js = C.block(n)
        outf = run_callgrind(data, js, a.size_steps, f"callgrind_{int(n)}.out")
        total = program_total(subprocess.run(["callgrind_annotate", "--threshold=1", str(outf)],
                                             capture_output=True, text=True).stdout)
        N = js["counts"]["atoms"]
        rows.append(dict(target=n, nodes=N, beams=js["counts"]["bonds"], steps=a.size_steps, total_ir=total,
                         ir_per_node_step=total / (N * a.size_steps)))
        C.log(f"N={N:8d}: {rows[-1]['ir_per_node_step']:.0f} instructions per node-step")
        outf.unlink()
    Ns = np.array([r["nodes"] for r in rows], float)
    ir = np.array([r["total_ir"] / r["steps"] for r in rows], float)
    expo = float(np.polyfit(np.log(Ns), np.log(ir), 1)[0])
    res = dict(machine=C.machine_info(), args=vars(a), rows=rows, exponent=expo,
               note="instructions of the run loop (Verlet::run) per step against N; the scene of "
                    "bench_scaling.py without dumps (thermo only at the end)")
    C.save("profile_callgrind_sizes", res)
    C.log(f"RATIOS profile sizes: exponent of instructions/step vs N = {expo:.3f}; instructions per "
          f"node-step largest/smallest = {rows[-1]['ir_per_node_step'] / rows[0]['ir_per_node_step']:.3f}")


if __name__ == "__main__":
    main()
