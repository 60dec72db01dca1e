#!/usr/bin/python3
"""Output cost of the RT tension example before and after the event-driven frames.

Runs examples/rt_tension (its deck unchanged, `-var run_post yes` for LAMMPS' timing
breakdown of every chunk) from two revisions of examples/ and tools/ (git archive:
--before, default e68d34c = fixed dumps every 2000 steps; --after, default HEAD =
examples/common/output_frames.lmp) with the same LAMMPS binary, side by side
(before/after alternating, --repeat times; --parallel runs the pair at once, for the
paper size on a 2-core machine). Per run: bytes and number of the dump files in out/,
all of out/, the sum of the "Output" rows (dumps and thermo inside the runs), the sum of
the loop times, the wall time, the summary line; and a check that the load-displacement
CSVs of the two are identical (the frames do not change the physics). Writes
bench/results/output_frames.json (--size large: the paper-size specimen, key "large").

    /usr/bin/python3 bench/bench_output_frames.py [--size default|large] [--steps N] [--repeat 1] [--np 1] [--parallel]
"""
import argparse
import json
import re
import subprocess
import threading
import time
from pathlib import Path

import common as C

SECTION_ROW = re.compile(r"^Output\s*\|\s*\S+\s*\|\s*(\S+)\s*\|", re.M)
LOOP = re.compile(r"^Loop time of (\S+) on \d+ procs for (\d+) steps", re.M)


def checkout(rev, dest):
    """examples/ and tools/ of git revision rev in dest (fresh)."""
    subprocess.run(["rm", "-rf", str(dest)], check=True)
    dest.mkdir(parents=True)
    arch = subprocess.run(["git", "-C", str(C.REPO), "archive", rev, "examples", "tools"], check=True,
                          capture_output=True).stdout
    subprocess.run(["tar", "-x", "-C", str(dest)], input=arch, check=True)
    sha = subprocess.run(["git", "-C", str(C.REPO), "rev-parse", "--short", rev], check=True,
                         capture_output=True, text=True).stdout.strip()
    return sha


def out_volume(out):
    dumps = [p for p in out.glob("*.dump")]
    every = [p for p in out.iterdir() if p.is_file()]
    frames = sorted(int(p.name.split(".")[1]) for p in out.glob("nodes.*.dump") if p.name.split(".")[1].isdigit())
    return dict(dump_bytes=sum(p.stat().st_size for p in dumps), dump_files=len(dumps),
                out_bytes=sum(p.stat().st_size for p in every), out_files=len(every),
                node_frames=len(frames), frame_steps=frames)


def deck_args(size, steps):
    return ["-var", "run_post", "yes", "-var", "size", size] + (["-var", "nsteps_max", str(steps)] if steps else [])


def run_deck(tree, size, np_, steps=None):
    """Run examples/rt_tension of tree; the parsed figures of the run."""
    d = tree / "examples" / "rt_tension"
    subprocess.run(["rm", "-rf", str(d / "out")], check=True)
    cmd = C.mpi_cmd(np_) + [C.find_lmp(), "-in", "in.rt_tension", *deck_args(size, steps),
                            "-log", "log.lammps", "-screen", "none"]
    C.prepare_deck(cmd[len(C.mpi_cmd(np_)):], d)
    t0 = time.time()
    p = subprocess.run(cmd, cwd=d, env=C.mpi_env(), capture_output=True, text=True)
    wall = time.time() - t0
    text = (d / "log.lammps").read_text()
    if p.returncode != 0:
        raise RuntimeError(f"lmp failed in {d}: {p.stdout[-2000:]}{text[-2000:]}")
    loops = LOOP.findall(text)
    r = dict(wall_s=wall, np=np_, output_s=sum(float(x) for x in SECTION_ROW.findall(text)),
             loop_s=sum(float(a) for a, _ in loops), steps=sum(int(b) for _, b in loops),
             summary=[l for l in text.splitlines() if l.startswith("WOODBEAM: rt ")][-1])
    r.update(out_volume(d / "out"))
    r["csv"] = (d / "out" / f"rt_{size}_load_displacement.csv").read_bytes()
    return r


def run_pair(trees, size, np_, parallel, steps):
    if not parallel:
        return {k: run_deck(t, size, np_, steps) for k, t in trees.items()}
    res = {}
    threads = [threading.Thread(target=lambda k=k, t=t: res.__setitem__(k, run_deck(t, size, np_, steps)))
               for k, t in trees.items()]
    for th in threads:
        th.start()
    for th in threads:
        th.join()
    if set(res) != set(trees):
        raise RuntimeError("a run of the pair failed")
    return res


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--before", default="e68d34c")
    ap.add_argument("--after", default="HEAD")
    ap.add_argument("--size", default="default", choices=["default", "large"])
    ap.add_argument("--repeat", type=int, default=1)
    ap.add_argument("--np", type=int, default=1)
    ap.add_argument("--parallel", action="store_true", help="run before and after at once")
    ap.add_argument("--steps", type=int, help="stop after this many steps (-var nsteps_max; key <size>_<steps>)")
    a = ap.parse_args()
    work = C.WORK / "output_frames"
    key = f"{a.size}_{a.steps}steps" if a.steps else a.size
    trees = {k: work / f"{k}_{key}" for k in ("before", "after")}
    revs = {k: checkout(getattr(a, k), t) for k, t in trees.items()}
    runs = {k: [] for k in trees}
    for i in range(a.repeat):
        pair = run_pair(trees, a.size, a.np, a.parallel, a.steps)
        same = pair["before"].pop("csv") == pair["after"].pop("csv")
        for k in trees:
            pair[k]["csv_identical_to_other"] = same
            runs[k].append(pair[k])
            C.log(f"  {key} {k} #{i + 1}: {pair[k]['dump_files']} dump files, {pair[k]['dump_bytes'] / 1e6:.1f} MB, "
                  f"Output {pair[k]['output_s']:.2f} s of loop {pair[k]['loop_s']:.1f} s, wall {pair[k]['wall_s']:.1f} s")
    path = C.RESULTS / "output_frames.json"
    res = json.loads(path.read_text()) if path.exists() else {}
    cmd = " ".join(C.mpi_cmd(a.np) + ["lmp -in in.rt_tension", *deck_args(a.size, a.steps)])
    res[key] = dict(command=cmd, revisions=revs, parallel=a.parallel, runs=runs,
                       ratio_dump_bytes=runs["after"][0]["dump_bytes"] / runs["before"][0]["dump_bytes"],
                       ratio_output_s=(min(r["output_s"] for r in runs["after"])
                                       / min(r["output_s"] for r in runs["before"])))
    res.pop("machine", None)
    C.save("output_frames", res)
    print(f"RATIOS output_frames {key}: dump bytes after/before {res[key]['ratio_dump_bytes']:.3f}, "
          f"Output time {res[key]['ratio_output_s']:.3f}")


if __name__ == "__main__":
    main()
