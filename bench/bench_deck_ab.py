#!/usr/bin/python3
"""The RT deck's own commands, two checkouts side by side (issue 18's time targets).

    bench/bench_deck_ab.py --a OLD_TREE[:LIBDIR] --b NEW_TREE[:LIBDIR] [--rounds 2]
        [--main-rounds 5] [--seeds 4711 777 1234] [-o NAME]

Runs, round-robin (A B A B ...), exactly what README and issue 18 time, in each tree's
examples/rt_tension:
  main job   ``lmp -in in.rt_tension`` (1 rank, OMPI_MCA_pml=ob1 as scripts/run_main.sh), and
             the plots and summary the deck's last line names if it leaves them to a command
  paper size ``mpirun -np 2 lmp -in in.rt_tension -var size large -var seed S``
with LIBDIR/lmp (and LIBDIR's liblammps.so.0) or, without LIBDIR, the tree's build/lmp.
The specimens' data files must be in place (the runs do not time the specimen tool).
Per run: process wall (monotonic clock around the command), LAMMPS' "Total wall time"
(whole seconds), the sum of the runs' Loop times, the steps, the summary line;
per A/B pair: whether the load-displacement CSV and the crack dump are byte-identical.
Writes bench/results/NAME.json (default deck_ab).
"""
import argparse
import filecmp
import os
import re
import subprocess
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import common  # noqa: E402

ENV = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")


def side(arg):
    tree, _, lib = arg.partition(":")
    tree = Path(tree).resolve()
    if lib:
        return dict(tree=str(tree), lmp=str(Path(lib) / "lmp"), libdir=str(Path(lib).resolve()))
    return dict(tree=str(tree), lmp=str(tree / "build" / "lmp"), libdir=None)


def run(s, large_seed=None):
    """One run of the deck in tree s; its figures."""
    rt = Path(s["tree"]) / "examples" / "rt_tension"
    env = dict(ENV)
    if s["libdir"]:
        env["LD_LIBRARY_PATH"] = s["libdir"]
    cmd = [s["lmp"], "-in", "in.rt_tension"]
    if large_seed is None:
        env["OMPI_MCA_pml"] = "ob1"
    else:
        cmd = ["mpirun", "-np", "2"] + cmd + ["-var", "size", "large", "-var", "seed", str(large_seed)]
    common.prepare_deck(cmd, rt, env=env)
    t0 = time.monotonic()
    p = subprocess.run(cmd, cwd=rt, env=env, capture_output=True, text=True)
    if p.returncode != 0:
        raise RuntimeError(f"{cmd} in {rt}: exit {p.returncode}\n{(p.stdout + p.stderr)[-3000:]}")
    out = p.stdout
    # a deck that leaves its plots and summary to the command its last line names (what
    # scripts/run_main.sh runs after it): timed with it
    post = re.search(r"the peak, plots and summary: (/usr/bin/python3 \S+ tension \S+ out --plot)$", out, re.M)
    if post:
        q = subprocess.run(post[1].split(), cwd=rt, env=env, capture_output=True, text=True)
        if q.returncode != 0:
            raise RuntimeError(f"{post[1]} in {rt}: exit {q.returncode}\n{(q.stdout + q.stderr)[-3000:]}")
        out += q.stdout
    wall = time.monotonic() - t0
    tw = re.search(r"Total wall time: (\d+):(\d+):(\d+)", out)
    loops = [(float(t), int(n)) for t, n in re.findall(r"Loop time of (\S+) on \d+ procs for (\d+) steps", out)]
    spec = "rt_large" if large_seed is not None else "rt_default"
    return dict(wall_s=round(wall, 3), lammps_total_s=int(tw[1]) * 3600 + int(tw[2]) * 60 + int(tw[3]),
                loop_s=round(sum(t for t, n in loops if n > 0), 3), steps=sum(n for _, n in loops),
                summary=next(l for l in reversed(out.splitlines()) if l.startswith("WOODBEAM: rt ")).split(";")[0],
                loadavg=os.getloadavg()[0], csv=(rt / "out" / f"{spec}_load_displacement.csv").read_bytes(),
                cracks=(rt / "out" / "cracks.final.dump").read_bytes())


def pair(a, b, seed, key, results):
    ra, rb = run(a, seed), run(b, seed)
    same = dict(csv_identical=ra.pop("csv") == rb.pop("csv"), cracks_identical=ra.pop("cracks") == rb.pop("cracks"))
    results.setdefault(key, []).append(dict(a=ra, b=rb, **same))
    common.log(f"{key}: A {ra['wall_s']} s (lmp {ra['lammps_total_s']}, loop {ra['loop_s']}), "
               f"B {rb['wall_s']} s (lmp {rb['lammps_total_s']}, loop {rb['loop_s']}), {same}")


def ratios(rows):
    """Mean of the per-pair B/A ratios of wall and loop, and the best (lowest) of each."""
    out = {}
    for f in ("wall_s", "loop_s"):
        r = [x["b"][f] / x["a"][f] for x in rows]
        out[f"b_over_a_{f}"] = round(sum(r) / len(r), 4)
        out[f"a_best_{f}"] = min(x["a"][f] for x in rows)
        out[f"b_best_{f}"] = min(x["b"][f] for x in rows)
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--a", required=True, metavar="TREE[:LIBDIR]", help="the before checkout (and binary)")
    ap.add_argument("--b", required=True, metavar="TREE[:LIBDIR]", help="the after checkout (and binary)")
    ap.add_argument("--rounds", type=int, default=2, help="A/B pairs per paper-size seed")
    ap.add_argument("--main-rounds", type=int, default=5, help="A/B pairs of the main job")
    ap.add_argument("--seeds", type=int, nargs="*", default=[4711, 777, 1234])
    ap.add_argument("-o", default="deck_ab")
    a = ap.parse_args()
    A, B = side(a.a), side(a.b)
    results = {}
    for _ in range(a.main_rounds):
        pair(A, B, None, "main", results)
    for _ in range(a.rounds):
        for s in a.seeds:
            pair(A, B, s, f"large_{s}", results)
    summary = {k: ratios(v) for k, v in results.items()}
    common.save(a.o, dict(command=" ".join(sys.argv), a=A, b=B, summary=summary, runs=results,
                          note="wall = the process (mpirun) wall time, data files present; lammps_total_s = "
                               "LAMMPS' 'Total wall time' (whole seconds); loop_s = the chunks' Loop times"))
    for k, v in summary.items():
        print(f"RATIOS {k}: {v}")


if __name__ == "__main__":
    main()
