#!/usr/bin/python3
"""Time and memory of fix beam/load's static corotational pre-load (PETSc + MUMPS Cholesky
in LAMMPS' decomposition) against problem size, on 1 and 2 MPI ranks.

Specimens: notched RT tension specimens of the paper lattice (woodspec `rt --lattice paper
--grips fix`), length : width = 2 : 1, notch depth 0.1 x width, default notch width, scaled
to about 4e4, 1e5, 2.5e5, 5e5 and 1e6 nodes (1e6 = `--length 28.8 --width 14.4 --notch-depth
1.44`, 1 011 013 nodes). They are generated once into the cache directory (default
/root/wb/bench_static, $WOODBEAM_STATIC_CACHE) and reused.

Per configuration (size, ranks, variant) two runs of one deck (`run 0` after the set-up of
the examples' fracture scene): with the `fix load ... beam/load ... preload 0.9` line and
without it (the baseline). Measured:
  - the wall time of the whole process (both runs),
  - the time of `run 0` alone from `shell date` stamps around it (rank 0),
  - preload_s = run-0 time with the fix - run-0 time without (the primary figure),
    preload_wall_s = whole-process wall with - without (the brief's simple difference),
  - the max RSS of every rank (each rank under its own /usr/bin/time -v),
  - solves, Newton iterations, residual, criticality from the fix's WOODBEAM line.
Fits time ~ n^a and RSS ~ n^b (log-log least squares) per rank count and variant. Writes
bench/results/bench_static_scaling.json and .png.

A watchdog kills a run (its own process tree, by pid) when the summed RSS of its processes
exceeds --max-total-gb (default 20) or it runs longer than --timeout (default 900 s).

Examples:
  bench/bench_static_scaling.py                          # all sizes, ranks 1 2, default variant
  bench/bench_static_scaling.py --sizes 4e4 1e5 --ranks 2 --reuse
  bench/bench_static_scaling.py --sizes 1e6 --ranks 2 --variants metis par gamg --reuse
Variants (--variants): default (cholesky, MUMPS defaults), amd (ICNTL(7)=0), metis
(ICNTL(7)=5), scotch (ICNTL(7)=3), auto (ICNTL(7)=7), par (parallel ordering ICNTL(28)=2,
ICNTL(29)=1 PT-Scotch), parmetis (ICNTL(28)=2, ICNTL(29)=2), relax20 (ICNTL(14)=20: 20 % workspace
relaxation instead of PETSc's 80), blr (block low-rank factors ICNTL(35)=2, CNTL(7)=1e-10), gamg (CG +
GAMG), hypre (CG + BoomerAMG). --mumps-stats adds ICNTL(4)=2 and records MUMPS' analysis,
factorisation and solve times, the ordering used and its memory estimates (INFOG(17), (19), (21)).
On this machine (Debian 12's MUMPS 5.5.1) METIS and SCOTCH orderings are "not available": MUMPS
prints a warning and falls back to PORD; the parallel orderings stop with INFOG(1) = -38.
"""
import argparse
import json
import math
import os
import re
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

CACHE = Path(os.environ.get("WOODBEAM_STATIC_CACHE", "/root/wb/bench_static"))
os.environ.setdefault("WOODBEAM_BENCH_WORK", str(CACHE))     # binary snapshot of common.find_lmp
sys.path.insert(0, str(Path(__file__).resolve().parent))
import common  # noqa: E402

REPO = common.REPO
PY = "/usr/bin/python3"
TOOL = REPO / "tools" / "woodspec_cli.py"
SPEC_VARS = REPO / "tools" / "woodspec" / "deck_vars.py"
OUT_JSON = common.RESULTS / "bench_static_scaling.json"
OUT_PNG = common.RESULTS / "bench_static_scaling.png"

L_1E6, N_1E6 = 28.8, 1011013          # the 1e6-node RT and its node count

VARIANTS = {
    "default": ("cholesky", ""),
    "amd": ("cholesky", "-mat_mumps_icntl_7 0"),
    "scotch": ("cholesky", "-mat_mumps_icntl_7 3"),
    "metis": ("cholesky", "-mat_mumps_icntl_7 5"),
    "auto": ("cholesky", "-mat_mumps_icntl_7 7"),
    "par": ("cholesky", "-mat_mumps_icntl_28 2 -mat_mumps_icntl_29 1"),
    "parmetis": ("cholesky", "-mat_mumps_icntl_28 2 -mat_mumps_icntl_29 2"),
    "relax20": ("cholesky", "-mat_mumps_icntl_14 20"),
    "blr": ("cholesky", "-mat_mumps_icntl_35 2 -mat_mumps_cntl_7 1e-10"),
    "gamg": ("gamg", ""),
    "hypre": ("hypre", ""),
}

DECK = """units micro
dimension 2
boundary s s p
atom_style bpm/sphere
atom_modify map array
newton on on
special_bonds lj/coul 0.0 1.0 1.0
bond_style timoshenko
read_data ${spec}.data
include ${spec}.vars
comm_modify vel yes cutoff ${ghost_cut}
group lattice type 1
group left id ${lp_left}
group right id ${lp_right}
group ties_left molecule 2
group ties_right molecule 3
fix gear all gear disc damp 10 10 lattice enforce2d
fix tie_left ties_left beam/grip ${lp_left} ${tie_lo}
fix tie_right ties_right beam/grip ${lp_right} ${tie_hi}
fix brk lattice beam/break weibull 6 0.0055 4711 p2 2.0 peel 5.0e3 ${peel_area} ${ring_angle}
@LOAD@
timestep 0.0008
@THERMO@
shell date +WBT0=%s.%N
run 0
shell date +WBT1=%s.%N
"""
LOAD_LINE = "fix load all beam/load held left pulled right rate 0.02 preload 0.9 drag 10 10 lattice"
THERMO_LOAD = "thermo_style custom step f_load[1] f_load[2] f_load[4] f_load[8] f_load[9]"


def log(*a):
    print(*a, flush=True)


def size_label(n):
    return f"{n:.3g}"


def geometry(n_target):
    """(length, width, notch depth) in mm for about n_target nodes (2:1, notch 0.1 width)."""
    if abs(n_target - 1e6) / 1e6 < 0.05:
        L = L_1E6
    else:
        L = round(L_1E6 * math.sqrt(n_target / N_1E6), 3)
    W = round(L / 2, 4)
    return L, W, round(W / 10, 5)


def specimen(n_target):
    """Generate (once) the RT specimen of about n_target nodes; returns (stem path, nodes)."""
    L, W, nd = geometry(n_target)
    d = CACHE / "specs"
    d.mkdir(parents=True, exist_ok=True)
    stem = d / ("rt_paper_fix_L" + f"{L:g}".replace(".", "p"))
    data, js, vars_ = (stem.with_suffix(s) for s in (".data", ".json", ".vars"))
    if not (data.exists() and js.exists()):
        cmd = [PY, str(TOOL), "rt", "--size", "default", "--lattice", "paper", "--grips", "fix",
               "--length", f"{L:g}", "--width", f"{W:g}", "--notch-depth", f"{nd:g}",
               "-o", str(data) + ".tmp.data", "--json", str(js) + ".tmp.json"]
        log("generating:", " ".join(cmd))
        t0 = time.time()
        subprocess.run(["nice", "-n", "10", "/usr/bin/time", "-v", "-o", str(stem) + ".gen.time"] + cmd,
                       check=True)
        os.replace(str(data) + ".tmp.data", data)
        os.replace(str(js) + ".tmp.json", js)
        log(f"  generated in {time.time() - t0:.1f} s")
    if not vars_.exists() or vars_.stat().st_mtime < max(js.stat().st_mtime, SPEC_VARS.stat().st_mtime):
        subprocess.run([PY, str(SPEC_VARS), str(js), str(vars_)], check=True)
    spec = json.loads(js.read_text())
    atoms = None
    with open(data) as f:
        for line in f:
            m = re.match(r"\s*(\d+) atoms", line)
            if m:
                atoms = int(m.group(1))
                break
    nodes = spec.get("counts", {}).get("nodes") or atoms
    return stem, dict(length_mm=L, width_mm=W, notch_depth_mm=nd, nodes=nodes, atoms=atoms,
                      bonds=spec.get("counts", {}).get("bonds"))


# ----------------------------------------------------------------- running, with a watchdog
def _children(pid):
    kids = {}
    for p in os.listdir("/proc"):
        if p.isdigit():
            try:
                st = open(f"/proc/{p}/stat").read()
                ppid = int(st[st.rindex(")") + 2:].split()[1])
                kids.setdefault(ppid, []).append(int(p))
            except (OSError, ValueError):
                pass
    out, todo = [], [pid]
    while todo:
        q = todo.pop()
        out.append(q)
        todo += kids.get(q, [])
    return out


def _rss_bytes(pid):
    try:
        return int(open(f"/proc/{pid}/statm").read().split()[1]) * os.sysconf("SC_PAGE_SIZE")
    except (OSError, ValueError, IndexError):
        return 0


def run_watched(cmd, cwd, env, stdout_path, timeout, max_total_bytes):
    """Run cmd; kill its process tree (by pid) if the summed RSS exceeds max_total_bytes or
    it runs longer than timeout. Returns (rc, wall, peak summed RSS bytes, killed reason)."""
    with open(stdout_path, "w") as out:
        t0 = time.time()
        p = subprocess.Popen(cmd, cwd=cwd, env=env, stdout=out, stderr=subprocess.STDOUT,
                             start_new_session=True)
        peak, reason = 0, None
        while p.poll() is None:
            tree = _children(p.pid)
            tot = sum(_rss_bytes(q) for q in tree)
            peak = max(peak, tot)
            if tot > max_total_bytes:
                reason = f"summed RSS {tot / 2**30:.1f} GB > {max_total_bytes / 2**30:.1f} GB"
            elif time.time() - t0 > timeout:
                reason = f"longer than {timeout:.0f} s"
            if reason:
                log("  WATCHDOG:", reason, "- killing", p.pid)
                for q in reversed(tree):
                    try:
                        os.kill(q, signal.SIGKILL)
                    except OSError:
                        pass
                p.wait()
                break
            time.sleep(0.5)
        wall = time.time() - t0
    return p.returncode, wall, peak, reason


def parse_run(text, timefiles):
    r = {}
    m0, m1 = re.search(r"WBT0=([\d.]+)", text), re.search(r"WBT1=([\d.]+)", text)
    if m0 and m1:
        r["run0_s"] = float(m1.group(1)) - float(m0.group(1))
    m = re.search(r"WOODBEAM: fix beam/load (\S+): static pre-load to (\S+) \(criticality (\S+), "
                  r"target (\S+)\), load (\S+); (\d+) solves(?: \((\d+) factori[sz]ations?\))?, (\d+) Newton iterations, "
                  r"residual (\S+);", text)
    if m:
        r.update(pull_um=float(m.group(2)), criticality=float(m.group(3)), load=float(m.group(5)),
                 solves=int(m.group(6)), factorisations=int(m.group(7)) if m.group(7) else None,
                 newton=int(m.group(8)), residual=float(m.group(9)))
    mm = re.findall(r"Per MPI rank memory allocation \(min/avg/max\) = (\S+) \| (\S+) \| (\S+) Mbytes", text)
    if mm:
        r["lammps_mem_mb"] = [float(x) for x in mm[-1]]
    m = re.search(r"^\s*(\d+) atoms\s*$", text, re.M)
    if m:
        r["atoms"] = int(m.group(1))
    # MUMPS' own statistics (petsc "-mat_mumps_icntl_4 2", --mumps-stats); rank 0's stream
    st = {}
    for key, pat in (("analysis_s", r"Elapsed time in analysis driver=\s*(\S+)"),
                     ("factorisation_s", r"Elapsed time in factorization driver=\s*(\S+)"),
                     ("solve_s", r"Elapsed time in solve driver=\s*(\S+)")):
        v = [float(x) for x in re.findall(pat, text)]
        if v:
            st[key] = sum(v)
            st[key.replace("_s", "_calls")] = len(v)
    for key, pat in (("ordering_used", r"\(7\) Ordering option effectively used\s*=\s*(\d+)"),
                     ("infog17_mb", r"IC factorization\s*\(INFOG\(17\)\):\s*(\d+)"),
                     ("infog19_mb", r"Memory allocated, total in Mbytes\s*\(INFOG\(19\)\):\s*(\d+)"),
                     ("infog22_mb", r"Memory effectively used, total in Mbytes\s*\(INFOG\(22\)\):\s*(\d+)"),
                     ("infog21_mb", r"Memory effectively used, max in\s*Mbytes\s*\(INFOG\(21\)\):\s*(\d+)"),
                     ("factorisation_only_s", r"Elapsed time for factorization\s*=\s*(\S+)"),
                     ("factor_entries", r"INFOG\(9\)\s*=?\s*\S*\s*(\d+)"),
                     ("flops_elim", r"RINFOG\(3\)\)?\s*:?\s*(\S+)")):
        m = re.search(pat, text)
        if m:
            try:
                st[key] = float(m.group(1)) if "." in m.group(1) or "E" in m.group(1).upper() else int(m.group(1))
            except ValueError:
                pass
    st["not_available"] = sorted(set(re.findall(r"WARNING: (\w+) not available", text))) or None
    m = re.search(r"Ordering based on (\S+)", text)
    if m:
        st["ordering"] = m.group(1)
    if st:
        r["mumps"] = st
    errs = [l.strip() for l in text.splitlines() if "ERROR" in l or "WARNING" in l]
    if errs:
        r["messages"] = errs[:20]
    rss, cpu, ela = [], [], []
    for tf in timefiles:
        if not tf.exists():
            continue
        t = tf.read_text()
        mm = re.search(r"Maximum resident set size \(kbytes\): (\d+)", t)
        if mm:
            rss.append(int(mm.group(1)) / 1024.0)
        cpu.append(sum(float(re.search(rf"{w} time \(seconds\): (\S+)", t).group(1)) for w in ("User", "System")))
        mm = re.search(r"Elapsed \(wall clock\) time \(h:mm:ss or m:ss\): (\S+)", t)
        if mm:
            parts = [float(x) for x in mm.group(1).split(":")]
            ela.append(sum(v * 60 ** i for i, v in enumerate(reversed(parts))))
    r["rss_rank_mb"], r["cpu_rank_s"], r["elapsed_rank_s"] = rss, cpu, ela
    return r


def variant_name(variant, args):
    """The row's variant: the solver variant, +TAG of another BLAS, +tN of N threads per rank."""
    name = variant
    if args.blas_dir:
        name += "+" + (args.blas_tag or Path(args.blas_dir).name)
    if args.threads != 1:
        name += f"+t{args.threads}"
    if args.mumps_stats:
        name += "+stats"
    return name


def run_env(args):
    env = common.mpi_env()
    env.update(OMP_NUM_THREADS=str(args.threads), OPENBLAS_NUM_THREADS=str(args.threads))
    if args.blas_dir:      # another BLAS/LAPACK (e.g. OpenBLAS unpacked with dpkg -x), ahead of the system's
        env["LD_LIBRARY_PATH"] = args.blas_dir + ":" + env.get("LD_LIBRARY_PATH", "")
    return env


def _cpu_snap():
    v = [int(x) for x in open("/proc/stat").readline().split()[1:]]
    return sum(v), v[3] + (v[4] if len(v) > 4 else 0)      # total, idle + iowait (jiffies)


def run_one(stem, ranks, variant, with_load, args):
    solver, opts = VARIANTS[variant]
    if args.mumps_stats and solver == "cholesky":
        opts = (opts + " -mat_mumps_icntl_4 2").strip()
    load = LOAD_LINE
    if solver != "cholesky":
        load += f" solver {solver}"
    if opts:
        load += f' petsc "{opts}"'
    deck = DECK.replace("@LOAD@", load if with_load else "").replace(
        "@THERMO@", THERMO_LOAD if with_load else "thermo_style custom step pe")
    rundir = CACHE / "runs"
    rundir.mkdir(parents=True, exist_ok=True)
    tag = f"{stem.name}_np{ranks}_{variant_name(variant, args) if with_load else 'base'}"
    inp = rundir / f"{tag}.lmp"
    inp.write_text(deck)
    timef = rundir / f"{tag}.time"
    for old in rundir.glob(f"{tag}.time*"):
        old.unlink()
    lmp = common.find_lmp()
    lmp_cmd = ["sh", "-c", f'exec /usr/bin/time -v -o {timef}.${{OMPI_COMM_WORLD_RANK:-0}} "$0" "$@"',
               lmp, "-in", str(inp), "-var", "spec", str(stem), "-log", "none"]
    cmd = ["nice", "-n", "10", "mpirun", "-np", str(ranks), "--bind-to", "none"]
    for k in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "LD_LIBRARY_PATH"):
        cmd += ["-x", k]
    cmd += lmp_cmd
    env = run_env(args)
    out = rundir / f"{tag}.out"
    busy0 = common.wait_quiet(0.25, args.quiet_wait) if args.quiet_wait > 0 else None
    load0 = os.getloadavg()
    s0 = _cpu_snap()
    rc, wall, peak, killed = run_watched(cmd, rundir, env, out, args.timeout, args.max_total_gb * 2**30)
    s1 = _cpu_snap()
    text = out.read_text()
    r = parse_run(text, [Path(f"{timef}.{k}") for k in range(ranks)])
    # cores used by other processes during the run: all busy time less this run's ranks' CPU time
    hz = os.sysconf("SC_CLK_TCK")
    busy = ((s1[0] - s0[0]) - (s1[1] - s0[1])) / hz
    r["other_cores"] = max(0.0, (busy - sum(r["cpu_rank_s"])) / max(wall, 1e-9))
    r["busy_before"] = busy0
    r.update(rc=rc, wall_s=wall, env={k: env.get(k) for k in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS",
                                                              "LD_LIBRARY_PATH")}, peak_total_rss_mb=peak / 2**20, loadavg_start=load0,
             loadavg_end=os.getloadavg(), command=" ".join(cmd), deck=str(inp), stdout=str(out))
    if killed:
        r["killed"] = killed
    if rc != 0 and not killed:
        r["error_tail"] = text[-3000:]
    return r


# ----------------------------------------------------------------- results
def load_results():
    if OUT_JSON.exists():
        return json.loads(OUT_JSON.read_text())
    return {"rows": []}


def save_results(res):
    res["machine"] = common.machine_info()
    res["machine"]["blas"] = os.path.realpath("/lib/x86_64-linux-gnu/libblas.so.3")
    res["fits"] = fits(res["rows"])
    OUT_JSON.parent.mkdir(parents=True, exist_ok=True)
    tmp = OUT_JSON.with_suffix(".json.tmp")
    tmp.write_text(json.dumps(res, indent=1))
    os.replace(tmp, OUT_JSON)


def lsq_exponent(ns, ys):
    pts = [(math.log(n), math.log(y)) for n, y in zip(ns, ys) if n and y and y > 0]
    if len(pts) < 2:
        return None
    mx = sum(p[0] for p in pts) / len(pts)
    my = sum(p[1] for p in pts) / len(pts)
    sxx = sum((p[0] - mx) ** 2 for p in pts)
    a = sum((p[0] - mx) * (p[1] - my) for p in pts) / sxx
    return dict(exponent=a, prefactor=math.exp(my - a * mx), points=len(pts))


def ok_rows(rows):
    return [r for r in rows if r.get("preload_s") is not None and not r.get("failed")]


def fits(rows):
    out = {}
    for key in sorted({(r["variant"], r["ranks"]) for r in ok_rows(rows)}):
        sel = sorted((r for r in ok_rows(rows) if (r["variant"], r["ranks"]) == key), key=lambda r: r["nodes"])
        ns = [r["nodes"] for r in sel]
        out[f"{key[0]}_np{key[1]}"] = dict(
            variant=key[0], ranks=key[1], nodes=ns,
            preload_time=lsq_exponent(ns, [r["preload_s"] for r in sel]),
            max_rss_per_rank=lsq_exponent(ns, [max(r["rss_rank_mb"]) for r in sel]),
            preload_rss_per_rank=lsq_exponent(ns, [r.get("preload_rss_mb") for r in sel]))
    return out


def plot(res):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    rows = ok_rows(res["rows"])
    if not rows:
        return
    fit = res["fits"]
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(12, 5))
    marks = {1: "o", 2: "s"}
    colors = {}
    for key in sorted({(r["variant"], r["ranks"]) for r in rows}):
        v, np_ = key
        sel = sorted((r for r in rows if (r["variant"], r["ranks"]) == key), key=lambda r: r["nodes"])
        ns = [r["nodes"] for r in sel]
        f = fit.get(f"{v}_np{np_}", {})
        ft, fm = f.get("preload_time"), f.get("max_rss_per_rank")
        lab = f"{v}, {np_} rank{'s' if np_ > 1 else ''}"
        c = colors.setdefault(key, plt.cm.tab20(len(colors) % 20))
        ax1.loglog(ns, [r["preload_s"] for r in sel], marks.get(np_, "^") + "-", color=c,
                   label=lab + (f": t ~ n^{ft['exponent']:.2f}" if ft else ""))
        main = v == "default"
        if main:
            ax1.loglog(ns, [r["total_s"] for r in sel], marks.get(np_, "^") + ":", color=c, alpha=0.5,
                       mfc="none", label=lab + ": whole process")
        ax2.loglog(ns, [max(r["rss_rank_mb"]) / 1024 for r in sel], marks.get(np_, "^") + "-", color=c,
                   label=lab + (f": RSS ~ n^{fm['exponent']:.2f}" if fm else ""))
        if main:
            ax2.loglog(ns, [max(r["base_rss_rank_mb"]) / 1024 for r in sel], marks.get(np_, "^") + ":",
                       color=c, alpha=0.5, mfc="none", label=lab + ": without fix beam/load")
    for ax in (ax1, ax2):
        ax.axvline(1.011e6, color="0.8", lw=0.8)
        ax.grid(True, which="both", alpha=0.3)
        ax.set_xlabel("nodes")
    ax1.axhline(30, color="r", lw=0.8, ls="--", label="goal at 1e6 nodes, 2 ranks: 30 s")
    ax2.axhline(2, color="r", lw=0.8, ls="--", label="goal at 1e6 nodes, 2 ranks: 2 GB/rank")
    ax1.set_ylabel("static pre-load time [s] (run 0 with - without fix beam/load)")
    ax2.set_ylabel("max RSS per rank [GiB]")
    ax1.legend(fontsize=7)
    ax2.legend(fontsize=7)
    m = res.get("machine", {})
    fig.suptitle(f"fix beam/load static pre-load (PETSc + MUMPS Cholesky), RT paper lattice, "
                 f"{m.get('cpu_model', '?')}, git {m.get('git_head', '?')}", fontsize=9)
    fig.tight_layout()
    fig.savefig(OUT_PNG, dpi=110)
    log("wrote", OUT_PNG)


def table(res):
    log(f"{'nodes':>9} {'np':>2} {'variant':>8} {'preload s':>9} {'run0 s':>7} {'total s':>8} "
        f"{'RSS/rank MB':>16} {'base RSS':>9} {'solves':>6} {'fact':>4} {'newton':>6} {'other':>5}")
    for r in sorted(res["rows"], key=lambda r: (r["variant"], r["ranks"], r["nodes"])):
        rss = "/".join(f"{x:.0f}" for x in r.get("rss_rank_mb", []))
        brss = max(r.get("base_rss_rank_mb") or [0])
        pre = r.get("preload_s")
        log(f"{r['nodes']:>9} {r['ranks']:>2} {r['variant']:>8} "
            f"{(f'{pre:.2f}' if pre is not None else 'FAIL'):>9} {r.get('run0_s', float('nan')):>7.2f} "
            f"{r.get('total_s', float('nan')):>8.1f} {rss:>16} {brss:>9.0f} {r.get('solves', '-'):>6} {str(r.get('factorisations', '-')):>4} "
            f"{r.get('newton', '-'):>6} {r.get('other_cores') or 0:>5.2f}" + (f"  {r['failed']}" if r.get("failed") else ""))
    for k, f in res.get("fits", {}).items():
        t, m = f.get("preload_time"), f.get("max_rss_per_rank")
        log(f"fit {k}: preload time ~ n^{t['exponent']:.3f}" if t else f"fit {k}: -",
            f", max RSS/rank ~ n^{m['exponent']:.3f}" if m else "", f"({len(f['nodes'])} sizes)")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--sizes", nargs="+", type=float, default=[4e4, 1e5, 2.5e5, 5e5, 1e6],
                    help="target node counts (default 4e4 1e5 2.5e5 5e5 1e6)")
    ap.add_argument("--ranks", nargs="+", type=int, default=[1, 2])
    ap.add_argument("--variants", nargs="+", default=["default"], choices=sorted(VARIANTS))
    ap.add_argument("--repeat", type=int, default=1, help="runs per configuration, the fastest kept")
    ap.add_argument("--reuse", action="store_true", help="skip configurations already in the JSON")
    ap.add_argument("--redo-noisy", type=float, metavar="CORES",
                    help="with --reuse: rerun rows during which other processes used more than CORES cores "
                         "(the faster of the two runs is kept)")
    ap.add_argument("--mumps-stats", action="store_true",
                    help="add -mat_mumps_icntl_4 2 and record MUMPS' analysis/factorisation/solve times and memory")
    ap.add_argument("--gen-only", action="store_true", help="only generate the specimens")
    ap.add_argument("--plot-only", action="store_true", help="only redo the fits, plot and table")
    ap.add_argument("--blas-dir", help="directory with another libblas.so.3/liblapack.so.3 (LD_LIBRARY_PATH)")
    ap.add_argument("--blas-tag", help="name of that BLAS in the variant (default: the directory's name)")
    ap.add_argument("--threads", type=int, default=1, help="OMP/OpenBLAS threads per rank (default 1)")
    ap.add_argument("--quiet-wait", type=float, default=120.0,
                    help="before each run wait up to this many s until other processes use < 1/4 core (0: no)")
    ap.add_argument("--timeout", type=float, default=900.0, help="s per run (default 900)")
    ap.add_argument("--max-total-gb", type=float, default=20.0,
                    help="kill a run whose processes together exceed this RSS (default 20)")
    args = ap.parse_args()

    res = load_results()
    if args.plot_only:
        for r in res["rows"]:      # MUMPS statistics re-read from the runs' output, where kept
            out = CACHE / "runs" / f"{Path(r['specimen']).stem}_np{r['ranks']}_{r['variant']}.out"
            if r.get("mumps") and out.is_file():
                r["mumps"] = parse_run(out.read_text(), []).get("mumps") or r["mumps"]
        save_results(res)
        table(res)
        plot(res)
        return
    specs = {}
    for n in args.sizes:
        specs[n] = specimen(n)
        log(f"size {size_label(n)}: {specs[n][0].name}, {specs[n][1]['nodes']} nodes")
    if args.gen_only:
        return
    log("lmp:", common.find_lmp(), "(snapshot of", common._SNAP.get("orig"), ")")
    for n in args.sizes:            # small sizes first
        stem, info = specs[n]
        for ranks in args.ranks:
            for variant in args.variants:
                vname = variant_name(variant, args)
                key = (info["nodes"], ranks, vname)
                old = [r for r in res["rows"] if (r["nodes"], r["ranks"], r["variant"]) == key]
                noisy = args.redo_noisy is not None and old and not old[0].get("failed") and \
                    (old[0].get("other_cores") or 0.0) > args.redo_noisy
                if args.reuse and old and not noisy:
                    log(f"reuse {key}")
                    continue
                best = None
                base = run_one(stem, ranks, variant, False, args)     # baseline: no fix beam/load
                for rep in range(args.repeat):
                    log(f"run {info['nodes']} nodes, {ranks} rank(s), {variant}, rep {rep + 1}")
                    r = run_one(stem, ranks, variant, True, args)
                    if r.get("rc") == 0 and (best is None or r["run0_s"] < best["run0_s"]):
                        best = r
                    elif r.get("rc") != 0:
                        best = r
                        break
                row = dict(size_target=n, nodes=info["nodes"], atoms=info["atoms"], bonds=info["bonds"],
                           length_mm=info["length_mm"], width_mm=info["width_mm"],
                           notch_depth_mm=info["notch_depth_mm"], ranks=ranks, variant=vname,
                           solver=VARIANTS[variant][0], petsc=VARIANTS[variant][1],
                           cpu_model=common.machine_info().get("cpu_model"), git=common._git_head(),
                           liblammps_sha256_12=common._SNAP.get("liblammps_sha"),
                           date=time.strftime("%Y-%m-%d %H:%M:%S"), repeat=args.repeat,
                           command=best["command"], base_command=base["command"],
                           specimen=str(stem) + ".data", env=best.get("env"), deck=best.get("deck"),
                           blas=os.path.realpath(Path(args.blas_dir) / "libblas.so.3") if args.blas_dir
                           else os.path.realpath("/lib/x86_64-linux-gnu/libblas.so.3"))
                if best.get("rc") != 0 or "solves" not in best:
                    row["failed"] = best.get("killed") or f"rc {best.get('rc')}"
                    row["messages"] = best.get("messages")
                    row["error_tail"] = best.get("error_tail")
                    row["rss_rank_mb"] = best.get("rss_rank_mb")
                    row["peak_total_rss_mb"] = best.get("peak_total_rss_mb")
                    row["total_s"] = best.get("wall_s")
                    log("  FAILED:", row["failed"], *(best.get("messages") or []))
                else:
                    row.update(total_s=best["wall_s"], base_total_s=base["wall_s"], run0_s=best["run0_s"],
                               base_run0_s=base.get("run0_s"),
                               preload_s=best["run0_s"] - (base.get("run0_s") or 0.0),
                               preload_wall_s=best["wall_s"] - base["wall_s"],
                               rss_rank_mb=best["rss_rank_mb"], base_rss_rank_mb=base["rss_rank_mb"],
                               preload_rss_mb=max(best["rss_rank_mb"]) - max(base["rss_rank_mb"]),
                               peak_total_rss_mb=best["peak_total_rss_mb"],
                               cpu_rank_s=best["cpu_rank_s"], lammps_mem_mb=best.get("lammps_mem_mb"),
                               solves=best["solves"], factorisations=best.get("factorisations"), newton=best["newton"], residual=best["residual"],
                               criticality=best["criticality"], pull_um=best["pull_um"], load=best["load"],
                               loadavg_start=best["loadavg_start"], loadavg_end=best["loadavg_end"],
                               other_cores=best.get("other_cores"), base_other_cores=base.get("other_cores"),
                               busy_before=best.get("busy_before"),
                               messages=best.get("messages"), mumps=best.get("mumps"))
                    log(f"  preload {row['preload_s']:.2f} s (wall diff {row['preload_wall_s']:.2f}), "
                        f"total {row['total_s']:.1f} s, RSS/rank {row['rss_rank_mb']} MB, "
                        f"{row['solves']} solves, {row['newton']} Newton, load avg {row['loadavg_start'][0]:.1f}, "
                        f"other processes {row['other_cores']:.2f} cores")
                if noisy and row.get("preload_s") is not None and old[0]["preload_s"] < row["preload_s"]:
                    log(f"  keeping the earlier, faster run ({old[0]['preload_s']:.2f} s)")
                    continue
                res["rows"] = [x for x in res["rows"] if (x["nodes"], x["ranks"], x["variant"]) != key] + [row]
                save_results(res)
    save_results(res)
    table(res)
    plot(res)


if __name__ == "__main__":
    main()
