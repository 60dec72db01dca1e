#!/usr/bin/python3
"""Cost of the full fracture scene against size: ns per node-step, exponent, memory per node.

Scene (common.scene_deck): the examples' deck examples/common/tension.lmp on a periodic
block (tools/woodspec_cli.py block --periodic): bond_style timoshenko, fix gear with the
drag and the 2d constraint in its own loop (`damp ${damp} ${damp} lattice enforce2d`),
fix beam/break checked every step, no pair style;
side by side (unless --no-separate) the former scene with fix viscous + viscous/sphere
+ enforce2d (identical results, three more passes over the atoms); the block *vibrates* from a small random
velocity (velocity create 1 K: no beam breaks, the breaking check still runs on every
beam every step). Output at the examples' rates: thermo 1000, dump custom of the nodes,
dump beam of every beam and dump local of the cracks every 2000 steps.

A run of S steps with 1e6 nodes cannot cover 2000 steps in the time budget, so each run
has thermo and dumps every S/2 steps (2 output events inside the loop) and the cost is

    ns/node-step = (Loop - Output) / (N S) + (Output / 2) / (N 2000)

i.e. the measured output cost per event amortised at the examples' rate (the raw value,
Loop / (N S), is reported too). Sizes are run round-robin (small..large, repeat), the
best of the repeats is kept. Exponent: least-squares slope of log(time per step) against
log(N). Memory: LAMMPS' 'Per MPI rank memory allocation' and the max RSS of
/usr/bin/time -v; per node = slope between the smallest and largest size.

    /usr/bin/python3 bench/bench_scaling.py [--sizes 1e3 1e4 1e5 1e6] [--repeat 3] [--quick]
                                            [--dump-breakdown] [--no-separate]
                                            [--memory-check N]
"""
import argparse
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
import common as C  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sizes", type=float, nargs="+", default=[1e3, 1e4, 1e5, 1e6])
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--node-steps", type=float, default=5e7, help="N x steps per run (default 5e7)")
    ap.add_argument("--min-steps", type=int, default=100)
    ap.add_argument("--max-steps", type=int, default=20000)
    ap.add_argument("--quick", action="store_true", help="1e3..1e5 nodes, 3e6 node-steps, 1 repeat")
    ap.add_argument("--dump-breakdown", action="store_true",
                    help="also measure, at the largest size, the max RSS with only the node dump, only "
                         "the beam dump, and all dumps with buffer yes (LAMMPS' default)")
    ap.add_argument("--no-separate", action="store_true",
                    help="do not run the former scene (fix viscous + viscous/sphere + enforce2d)")
    ap.add_argument("--memory-check", type=float, metavar="N",
                    help="only: max RSS of 10 steps of the scene with all dumps (at steps 0, 5, 10) and "
                         "without, on a block of at least N nodes; added to bench_scaling.json")
    ap.add_argument("--replot", action="store_true", help="only: redraw the PNG from bench_scaling.json")
    a = ap.parse_args()
    if a.replot:
        return plot(C.json.loads((C.RESULTS / "bench_scaling.json").read_text()))
    if a.memory_check:
        return memory_check(a.memory_check)
    if a.quick:
        C.use_quick_results()
        a.sizes, a.repeat, a.node_steps = [1e3, 1e4, 1e5], 1, 3e6
        a.min_steps = 20

    specs = {}
    for n in a.sizes:
        data, js = C.block(n)
        specs[int(n)] = (data, js)
        C.log(f"block ~{int(n)}: {js['counts']['atoms']} nodes, {js['counts']['bonds']} beams")

    def make(n, fused=True):
        data, js = specs[n]
        N = js["counts"]["atoms"]
        S = int(min(a.max_steps, max(a.min_steps, round(a.node_steps / N))))
        S = max(2, S - S % 2)
        half = S // 2
        deck = C.scene_deck(data, js, S, thermo=half, dump_every=half, damp_in_gear=fused)
        return lambda: C.run_lmp(deck, f"scaling_{n}{'' if fused else '_sep'}")

    # the scene (fix gear damp ... enforce2d) and, side by side, the former scene with
    # fix viscous + viscous/sphere + enforce2d (same results, three more passes)
    variants = {}
    for n in specs:
        variants[f"{n}"] = make(n)
        if not a.no_separate:
            variants[f"{n}_sep"] = make(n, fused=False)
    alt = C.alternate(variants, a.repeat, label="N~", quiet=True)

    rows = []
    for n in specs:
        b = alt[f"{n}"]["best"]
        N, S = b["atoms"], b["steps"]
        out = C.sec(b, "Output")
        ns_raw = b["loop_s"] / (N * S) * 1e9
        ns = ((b["loop_s"] - out) / (N * S) + (out / 2.0) / (N * 2000.0)) * 1e9
        row = dict(target=n, nodes=N, beams=specs[n][1]["counts"]["bonds"], steps=S,
                   loop_s=b["loop_s"], median_loop_s=alt[f"{n}"]["median_loop_s"],
                   ns_per_node_step=ns, ns_per_node_step_raw=ns_raw,
                   s_per_step=b["loop_s"] / S,
                   pct={k: v.get("pct") for k, v in b["sections"].items()},
                   mem_mb=b.get("mem_mb"), max_rss_mb=b.get("max_rss_mb"),
                   cpu_pct=b.get("cpu_pct"), omega_max=b.get("omega_max"))
        rows.append(row)
        C.log(f"N={N:8d}  {ns:7.1f} ns/node-step (raw {ns_raw:7.1f})  "
              f"LAMMPS mem {row['mem_mb'][2] if row['mem_mb'] else '?'} MB  maxRSS {row['max_rss_mb']:.0f} MB  "
              f"Bond {row['pct'].get('Bond')}% Modify {row['pct'].get('Modify')}% Output {row['pct'].get('Output')}%")

    sep = {}
    if not a.no_separate:
        for r in rows:
            b = alt[f"{r['target']}_sep"]["best"]
            N, S = b["atoms"], b["steps"]
            out = C.sec(b, "Output")
            ns = ((b["loop_s"] - out) / (N * S) + (out / 2.0) / (N * 2000.0)) * 1e9
            sep[r["target"]] = dict(ns_per_node_step=ns, loop_s=b["loop_s"],
                                    median_loop_s=alt[f"{r['target']}_sep"]["median_loop_s"],
                                    modify_pct=b["sections"].get("Modify", {}).get("pct"),
                                    separate_over_fused=ns / r["ns_per_node_step"])
            C.log(f"N={N:8d}  separate fixes: {ns:7.1f} ns/node-step, {sep[r['target']]['separate_over_fused']:.3f}x "
                  f"the fused scene (Modify {sep[r['target']]['modify_pct']}% vs {r['pct'].get('Modify')}%)")

    Ns = np.array([r["nodes"] for r in rows], float)
    tps = np.array([r["loop_s"] / r["steps"] for r in rows])
    # exponent of the compute part (output amortised as above)
    tps_amort = np.array([r["ns_per_node_step"] * 1e-9 * r["nodes"] for r in rows])
    expo = float(np.polyfit(np.log(Ns), np.log(tps_amort), 1)[0])
    expo_raw = float(np.polyfit(np.log(Ns), np.log(tps), 1)[0])
    expo_sep = None
    if sep:
        tps_sep = np.array([sep[r["target"]]["ns_per_node_step"] * 1e-9 * r["nodes"] for r in rows])
        expo_sep = float(np.polyfit(np.log(Ns), np.log(tps_sep), 1)[0])
    i0, i1 = int(np.argmin(Ns)), int(np.argmax(Ns))
    rss = [r["max_rss_mb"] for r in rows]
    mem = [r["mem_mb"][2] for r in rows]
    rss_per_node = (rss[i1] - rss[i0]) * 1024 * 1024 / (Ns[i1] - Ns[i0])
    mem_per_node = (mem[i1] - mem[i0]) * 1024 * 1024 / (Ns[i1] - Ns[i0])
    # memory without output at the largest size: the dump buffers (dump local of every
    # beam and dump custom of every node are formatted as text in memory) are a large part
    nL = list(specs)[i1]
    dataL, jsL = specs[nL]
    nodump = C.run_lmp(C.scene_deck(dataL, jsL, 10, thermo=10, dump_every=0), f"scaling_{nL}_nodump")
    nodump_rss = nodump.get("max_rss_mb")
    C.log(f"N={int(Ns[i1])} without dumps: max RSS {nodump_rss:.0f} MB, LAMMPS {nodump['mem_mb'][2]} MB")
    # what each dump adds (10 steps, dumps at steps 0, 5, 10), and buffer yes (LAMMPS' default)
    breakdown = {}
    if a.dump_breakdown:
        for k, kw in {"nodes_only": dict(beam_dump=False, crack_dump=False),
                      "beams_only": dict(node_dump=False, crack_dump=False),
                      "all_buffer_yes": dict(dump_buffer_no=False)}.items():
            r = C.run_lmp(C.scene_deck(dataL, jsL, 10, thermo=5, dump_every=5, **kw), f"scaling_{nL}_{k}")
            breakdown[k] = dict(max_rss_mb=r.get("max_rss_mb"), mem_mb=r.get("mem_mb"),
                                over_nodump_mb=r.get("max_rss_mb") - nodump_rss)
            C.log(f"N={int(Ns[i1])} {k}: max RSS {r.get('max_rss_mb'):.0f} MB (+{breakdown[k]['over_nodump_mb']:.0f} "
                  f"over no dumps), LAMMPS {r['mem_mb'][2]} MB")
    res = dict(machine=C.machine_info(), args=vars(a),
               largest_nodump=dict(max_rss_mb=nodump_rss, mem_mb=nodump.get("mem_mb"),
                                   rss_bytes_per_node=nodump_rss * 1024 * 1024 / Ns[i1]),
               largest_dump_breakdown=breakdown,
               scene="periodic block, vibrating from velocity create 1 K (no breaks), gear + beam/break "
                     "every step, damping and 2d constraint by fix gear damp ... enforce2d (former "
                     "scene: fix viscous + viscous/sphere + enforce2d, side by side); output amortised to thermo 1000 "
                     "and dumps (nodes, beams, cracks) every 2000 steps",
               rows=rows, exponent=expo, exponent_raw=expo_raw,
               separate_fixes=dict(rows=sep, exponent=expo_sep,
                                   what="fix viscous + viscous/sphere + enforce2d instead of fix gear "
                                        "damp ... enforce2d (identical results)") if sep else None,
               rss_bytes_per_node=rss_per_node, lammps_mem_bytes_per_node=mem_per_node,
               max_rss_mb_largest=rss[i1], nodes_largest=int(Ns[i1]),
               runs=C.strip_runs(alt))
    C.log(f"RATIOS bench_scaling: exponent of time/step vs N = {expo:.3f} (raw incl. output {expo_raw:.3f}); "
          f"ns/node-step largest/smallest = {rows[i1]['ns_per_node_step'] / rows[i0]['ns_per_node_step']:.2f}; "
          f"memory {rss_per_node:.0f} B/node (max RSS), {mem_per_node:.0f} B/node (LAMMPS); "
          f"max RSS at N={int(Ns[i1])}: {rss[i1]:.0f} MB with dumps, {nodump_rss:.0f} MB without")
    if sep:
        C.log(f"RATIOS bench_scaling separate fixes: exponent {expo_sep:.3f} (fused {expo:.3f}); separate/fused "
              + ", ".join(f"N~{k}: {v['separate_over_fused']:.3f}" for k, v in sep.items()))
    C.save("bench_scaling", res)
    plot(res)


def plot(res):
    """bench_scaling.png from the results (also: --replot from the JSON)."""
    rows = res["rows"]
    Ns = [r["nodes"] for r in rows]
    expo = res["exponent"]
    rss = [r["max_rss_mb"] for r in rows]
    mem = [r["mem_mb"][2] for r in rows]
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(1, 2, figsize=(10, 4))
        ax[0].loglog(Ns, [r["ns_per_node_step"] for r in rows], "o-", label="amortised output")
        ax[0].loglog(Ns, [r["ns_per_node_step_raw"] for r in rows], "s--", label="raw (dumps every S/2)")
        ax[0].set_xlabel("nodes N"); ax[0].set_ylabel("ns per node-step"); ax[0].legend()
        ax[0].set_title(f"time/step ~ N^{expo:.3f}")
        ax[1].loglog(Ns, rss, "o-", label="max RSS")
        ax[1].loglog(Ns, mem, "s--", label="LAMMPS per-rank estimate")
        ax[1].axhline(1e9 / 2**20, color="r", lw=0.8, label="1 GB (1e9 bytes)")
        ax[1].set_xlabel("nodes N"); ax[1].set_ylabel("MiB (2^20 bytes)"); ax[1].legend()
        fig.tight_layout(); fig.savefig(C.RESULTS / "bench_scaling.png", dpi=100)
    except Exception as e:  # plotting is optional
        C.log(f"no plot: {e}")


def memory_check(n):
    """Max RSS at >= n nodes (the 1 GB target is for 10^6 nodes; the default block of
    ~1e6 has 972 784), with all dumps and without."""
    data, js = C.block(n)
    N = js["counts"]["atoms"]
    res = dict(nodes=N, beams=js["counts"]["bonds"], machine=C.machine_info())
    for k, kw in {"all_dumps": dict(dump_every=5), "no_dumps": dict(dump_every=0)}.items():
        r = C.run_lmp(C.scene_deck(data, js, 10, thermo=10, **kw), f"memcheck_{k}")
        res[k] = dict(max_rss_mb=r.get("max_rss_mb"), max_rss_bytes=r.get("max_rss_mb") * 2**20,
                      lammps_mem_mb=r.get("mem_mb"))
    old = C.RESULTS / "bench_scaling.json"
    full = C.json.loads(old.read_text()) if old.exists() else {}
    full["memory_check"] = res
    C.save("bench_scaling", full)
    C.log(f"RATIOS bench_scaling memory check: N={N}: max RSS {res['all_dumps']['max_rss_bytes'] / 1e9:.3f} GB "
          f"with all dumps ({res['all_dumps']['max_rss_mb']:.0f} MiB), {res['no_dumps']['max_rss_bytes'] / 1e9:.3f} GB "
          f"without; target < 1 GB")


if __name__ == "__main__":
    main()
