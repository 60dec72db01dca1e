#!/usr/bin/python3
"""MPI: strong scaling np 1 -> 2, weak scaling, and load balancing of a notched specimen.

1. strong: periodic block ~1e5 nodes, full scene without dumps (gear, beam/break every
   step, viscous damping, thermo at the end), np 1 vs np 2: efficiency T1 / (2 T2).
2. weak: ~1e5 nodes on np 1 vs ~2e5 nodes on np 2: efficiency T1 / T2 (per step).
3. balance: notched RT specimen (`rt --size large`, paper size 6 x 3 mm, pulled through
   its right loading point, left one held) on np 2:
     none    comm_style brick, default 2 x 1 grid
     shift   brick + `balance 1.0 shift x 10 1.05` before the run
     rcb     comm_style tiled + `balance 1.0 rcb` + `fix balance 1000 1.05 rcb`
   plus np 1 as the reference of its strong-scaling efficiency. The comm cutoff must
   exceed the longest tie beam (JSON loading_points.ties.length_max_um, ~1.5 mm here);
   with comm mode multi (scene default) only the loading points (types 2, 3) use it, the
   lattice nodes use 1.2 x longest wall + 10 um; `none_single` (np 1 and 2) is the
   former setup, the long cutoff for every atom. Nghost is reported.

Variants alternate (A B A B ...), best of --repeat. The machine has 2 cores and is
shared: np 2 uses both, so anything else running lowers the np 2 numbers.

    /usr/bin/python3 bench/bench_mpi.py [--nodes 1e5] [--steps 400] [--repeat 3] [--quick]
"""
import argparse
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import common as C  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--nodes", type=float, default=1e5)
    ap.add_argument("--steps", type=int, default=400)
    ap.add_argument("--rt-size", default="large")
    ap.add_argument("--rt-steps", type=int, default=600)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--quick", action="store_true", help="2e4 nodes, rt default size, 1 repeat")
    a = ap.parse_args()
    if a.quick:
        C.use_quick_results()
        a.nodes, a.steps, a.rt_size, a.rt_steps, a.repeat = 2e4, 200, "default", 300, 1
    res = dict(machine=C.machine_info(), args=vars(a))
    nodump = dict(dump_every=0)

    # 1 + 2: strong and weak scaling on periodic blocks
    d1, j1 = C.block(a.nodes)
    d2, j2 = C.block(2 * a.nodes)
    S = a.steps
    C.log(f"blocks: {j1['counts']['atoms']} and {j2['counts']['atoms']} nodes, {S} steps")
    deck1 = C.scene_deck(d1, j1, S, thermo=S, **nodump)
    deck2 = C.scene_deck(d2, j2, S, thermo=S, **nodump)
    alt = C.alternate({"np1_N": lambda: C.run_lmp(deck1, "mpi_np1_N", 1),
                       "np2_N": lambda: C.run_lmp(deck1, "mpi_np2_N", 2),
                       "np2_2N": lambda: C.run_lmp(deck2, "mpi_np2_2N", 2)}, a.repeat, quiet=True)
    t1, t2, t2w = (alt[k]["best"]["loop_s"] for k in ("np1_N", "np2_N", "np2_2N"))
    strong = t1 / (2 * t2)
    weak = t1 / t2w
    res["strong_weak"] = dict(runs=C.strip_runs(alt), nodes=j1["counts"]["atoms"], nodes_2N=j2["counts"]["atoms"],
                              steps=S, strong_efficiency=strong, speedup=t1 / t2, weak_efficiency=weak,
                              comm_pct_np2={k: alt[k]["best"]["sections"]["Comm"]["pct"] for k in ("np2_N", "np2_2N")},
                              median_strong_efficiency=alt["np1_N"]["median_loop_s"] / (2 * alt["np2_N"]["median_loop_s"]))
    C.log(f"RATIOS mpi strong: speedup np2/np1 = {t1 / t2:.3f}, efficiency = {strong:.3f} "
          f"(medians {res['strong_weak']['median_strong_efficiency']:.3f}); weak efficiency "
          f"(N on 1 vs 2N on 2) = {weak:.3f}")

    # 3: notched specimen, balancing
    dr, jr = C.specimen("rt", f"rt_{a.rt_size}", ["--size", a.rt_size])
    R = a.rt_steps
    C.log(f"rt {a.rt_size}: {jr['counts']['atoms']} atoms, comm cutoff {C.ghost_cut(jr)} um "
          f"(longest tie {jr['loading_points']['ties']['length_max_um']:.0f} um), {R} steps")
    bal = {"none": None,
           "shift": dict(static="balance 1.0 shift x 10 1.05"),
           "rcb": dict(tiled=True, static="balance 1.0 rcb", dynamic="fix bal all balance 1000 1.05 rcb")}
    # ghost multi (default of the scene and the decks): the long cutoff only for the
    # loading points; single: the long cutoff for every atom (before)
    decks = {k: C.scene_deck(dr, jr, R, thermo=R, balance=b, **nodump) for k, b in bal.items()}
    decks["none_single"] = C.scene_deck(dr, jr, R, thermo=R, ghost="single", **nodump)
    variants = {"np1": lambda: C.run_lmp(decks["none"], "mpi_rt_np1", 1),
                "np1_single": lambda: C.run_lmp(decks["none_single"], "mpi_rt_np1_single", 1)}
    for k in decks:
        variants[f"np2_{k}"] = (lambda k=k: C.run_lmp(decks[k], f"mpi_rt_np2_{k}", 2))
    alt = C.alternate(variants, a.repeat, quiet=True)
    best = {k: alt[k]["best"] for k in alt}
    t_none = best["np2_none"]["loop_s"]
    ref1 = {k: best["np1_single" if k.endswith("_single") else "np1"]["loop_s"] for k in best}
    res["balance"] = dict(
        runs=C.strip_runs(alt), atoms=jr["counts"]["atoms"], steps=R, ghost_cut_um=C.ghost_cut(jr),
        lattice_cut_um=C.lattice_cut(jr),
        loop_s={k: best[k]["loop_s"] for k in best},
        gain_over_none={k: t_none / best[k]["loop_s"] for k in ("np2_shift", "np2_rcb", "np2_none_single")},
        multi_over_single={"np1": best["np1_single"]["loop_s"] / best["np1"]["loop_s"],
                           "np2": best["np2_none_single"]["loop_s"] / best["np2_none"]["loop_s"]},
        strong_efficiency={k: ref1[k] / (2 * best[k]["loop_s"]) for k in best if not k.startswith("np1")},
        nlocal_minmax={k: best[k].get("nlocal", [0, 0, 0])[1:] for k in best},
        nghost={k: best[k].get("nghost") for k in best},
        comm_pct={k: best[k]["sections"]["Comm"]["pct"] for k in best},
        bond_max_over_min={k: C.sec(best[k], "Bond", "max") / max(C.sec(best[k], "Bond", "min"), 1e-12) for k in best})
    rb = res["balance"]
    C.log("RATIOS mpi ghost multi over single (rt): " + ", ".join(
        f"{k} {v:.3f}x" for k, v in rb["multi_over_single"].items()))
    C.log("RATIOS mpi balance (rt, np 2): " + ", ".join(
        f"{k}: {rb['gain_over_none'][k]:.3f}x vs none" for k in rb["gain_over_none"]) +
        "; strong efficiency " + ", ".join(f"{k} {v:.3f}" for k, v in rb["strong_efficiency"].items()) +
        "; Nlocal max/min " + ", ".join(f"{k} {v[0]:.0f}/{v[1]:.0f}" for k, v in rb["nlocal_minmax"].items()) +
        "; Nghost avg " + ", ".join(f"{k} {v[0]:.0f}" for k, v in rb["nghost"].items() if v))
    C.save("bench_mpi", res)
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(1, 2, figsize=(10, 4))
        ks = ["np1_N", "np2_N", "np2_2N"]
        ax[0].bar(ks, [res["strong_weak"]["runs"][k]["best"]["loop_s"] for k in ks])
        ax[0].set_title(f"block: strong eff {strong:.2f}, weak eff {weak:.2f}")
        ax[0].set_ylabel("Loop time, s")
        ks = list(best)
        ax[1].bar(ks, [best[k]["loop_s"] for k in ks], color="C1")
        ax[1].set_title(f"rt {a.rt_size} ({jr['counts']['atoms']} atoms)")
        fig.tight_layout(); fig.savefig(C.RESULTS / "bench_mpi.png", dpi=100)
    except Exception as e:
        C.log(f"no plot: {e}")


if __name__ == "__main__":
    main()
