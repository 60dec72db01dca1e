#!/usr/bin/python3
"""'Skip what a scene does not need': side-by-side costs of optional parts of the scene.

All on the same periodic block (default ~2e4 nodes, 1 rank, vibrating from a small
random velocity, fix gear + viscous damping, no thermo/dumps unless stated), variants
run round-robin, best of --repeat:

(a) pair list: the lattice-only scene (no pair style: LAMMPS builds no pair neighbor
    list, 'Neigh' ~ 0, no 'Neighbor list info' in the log) against the same scene with
    `pair_style zero 1.0` + `pair_coeff * *` (a pair list is built and kept).
(b) breaking check: fix beam/break nevery 1 / nevery 100 / no fix. Reports Modify and
    total time ratios and the breaking-check cost per beam-step relative to the Bond
    time: (Loop(nevery 1) - Loop(no fix)) / Bond(no fix) (the bond style also stores
    the kinematics for the fix on due steps only, so the difference of the whole loop
    is the honest cost).
(c) per-beam output: dump beam (the scene's) every 100 / every 10000 / no dump, and
    dump local of compute bond/local + property/local (same rows plus the broken beams)
    every 100 side by side.
(d) passes over the atoms: the drag and the 2d constraint inside fix gear (`damp ${damp}
    ${damp} lattice enforce2d`, the scene: examples/common/tension.lmp) against fix viscous + viscous/sphere + enforce2d
    (identical results), on a block of --d-nodes (default 1e6: where every pass streams
    from memory) for --d-steps, waiting for free cores before each run; Loop and
    Modify ratios and the saving per node-step.

    /usr/bin/python3 bench/bench_skip.py [--nodes 2e4] [--steps 2000] [--repeat 3] [--quick]
                                         [--parts a b c d] [--d-nodes 1e6] [--d-steps 150]
"""
import argparse
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import common as C  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--nodes", type=float, default=2e4)
    ap.add_argument("--steps", type=int, default=2000)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--quick", action="store_true", help="5e3 nodes, 500 steps, 1 repeat")
    ap.add_argument("--d-nodes", type=float, default=1e6)
    ap.add_argument("--d-steps", type=int, default=150)
    ap.add_argument("--d-repeat", type=int, default=4)
    ap.add_argument("--parts", nargs="+", choices=["a", "b", "c", "d"], default=["a", "b", "c", "d"],
                    help="run only these parts (the others are kept from the previous JSON)")
    a = ap.parse_args()
    if a.quick:
        C.use_quick_results()
        a.nodes, a.steps, a.repeat = 5e3, 500, 1
        a.d_nodes, a.d_steps, a.d_repeat = 1e4, 200, 1
    data, js = C.block(a.nodes)
    N, NB = js["counts"]["atoms"], js["counts"]["bonds"]
    S = a.steps
    C.log(f"block: {N} nodes, {NB} beams, {S} steps")
    base = dict(thermo=S, dump_every=0)

    def v(name, **kw):
        opts = dict(base)
        opts.update(kw)
        deck = C.scene_deck(data, js, S, **opts)
        return lambda: C.run_lmp(deck, f"skip_{name}", rss=False)

    res = dict(machine=C.machine_info(), args=vars(a), nodes=N, beams=NB, steps=S)

    if "a" in a.parts:
        part_a(a, v, res)
    if "b" in a.parts:
        part_b(a, v, res, NB, S)
    if "c" in a.parts:
        part_c(a, v, res, NB, S)
    if "d" in a.parts:
        part_d(a, res)
    old = C.RESULTS / "bench_skip.json"
    if set(a.parts) != {"a", "b", "c", "d"} and old.exists():    # keep the parts not run now
        prev = C.json.loads(old.read_text())
        if "d_passes" not in res and "d_passes" in prev:
            res["d_passes"] = prev["d_passes"]
        for k in ("a_pair_list", "b_break_check", "c_beam_dump"):
            if k not in res and k in prev and prev.get("nodes") == N and prev.get("steps") == S:
                res[k] = prev[k]
    C.save("bench_skip", res)
    plot(res, N, S)


def part_a(a, v, res):
    # pair_style zero 1.0 as asked (the cutoff is shorter than any non-bonded distance:
    # the list is built once and stays empty) and a contact-like cutoff of one cell
    # (30 um) rebuilt every 10 steps, the cost a pair style would add
    C.log("(a) pair neighbor list")
    alt = C.alternate({"lattice_only": v("nopair"), "pair_zero": v("pairzero", pair_zero=True),
                       "pair_zero_30um_every10": v("pairzero30", pair_zero=30.0,
                                                   extra_run="neigh_modify every 10 delay 0 check no")},
                      a.repeat)
    lo, pz, pc = (alt[k]["best"] for k in ("lattice_only", "pair_zero", "pair_zero_30um_every10"))
    res["a_pair_list"] = dict(
        runs=C.strip_runs(alt),
        lattice_only=dict(neigh_s=C.sec(lo, "Neigh"), pair_s=C.sec(lo, "Pair"), loop_s=lo["loop_s"],
                          pair_list_in_log=lo["pair_list"], neighbors=lo["neighbors"], builds=lo["neigh_builds"]),
        pair_zero=dict(neigh_s=C.sec(pz, "Neigh"), pair_s=C.sec(pz, "Pair"), loop_s=pz["loop_s"],
                       pair_list_in_log=pz["pair_list"], neighbors=pz["neighbors"], builds=pz["neigh_builds"]),
        pair_zero_30um_every10=dict(neigh_s=C.sec(pc, "Neigh"), pair_s=C.sec(pc, "Pair"), loop_s=pc["loop_s"],
                                    pair_list_in_log=pc["pair_list"], neighbors=pc["neighbors"],
                                    builds=pc["neigh_builds"]),
        loop_ratio_pairzero_over_lattice=pz["loop_s"] / lo["loop_s"],
        loop_ratio_pairzero30_over_lattice=pc["loop_s"] / lo["loop_s"])
    C.log(f"RATIOS skip(a): Loop(pair zero)/Loop(lattice only) = {pz['loop_s'] / lo['loop_s']:.3f}; "
          f"Neigh {C.sec(lo, 'Neigh'):.4f} s vs {C.sec(pz, 'Neigh'):.4f} s; pair list in log: "
          f"{lo['pair_list']} vs {pz['pair_list']}; neighbors {lo['neighbors']} vs {pz['neighbors']}; "
          f"with a 30 um cutoff rebuilt every 10 steps: Loop ratio {pc['loop_s'] / lo['loop_s']:.3f}, "
          f"Neigh {C.sec(pc, 'Neigh'):.3f} s, {pc['neighbors']} neighbors, {pc['neigh_builds']} builds")


def part_b(a, v, res, NB, S):
    # (b) breaking check
    C.log("(b) fix beam/break cadence")
    alt = C.alternate({"nevery1": v("brk1"), "nevery100": v("brk100", brk_nevery=100),
                       "nofix": v("brk0", brk=False)}, a.repeat)
    b1, b100, b0 = (alt[k]["best"] for k in ("nevery1", "nevery100", "nofix"))
    bond0 = C.sec(b0, "Bond")
    res["b_break_check"] = dict(
        runs=C.strip_runs(alt),
        loop_s={k: alt[k]["best"]["loop_s"] for k in alt},
        modify_s={k: C.sec(alt[k]["best"], "Modify") for k in alt},
        bond_s={k: C.sec(alt[k]["best"], "Bond") for k in alt},
        loop_ratio_n1_over_nofix=b1["loop_s"] / b0["loop_s"],
        loop_ratio_n100_over_nofix=b100["loop_s"] / b0["loop_s"],
        modify_ratio_n1_over_nofix=C.sec(b1, "Modify") / C.sec(b0, "Modify"),
        modify_ratio_n100_over_nofix=C.sec(b100, "Modify") / C.sec(b0, "Modify"),
        check_over_bond_loopdiff=(b1["loop_s"] - b0["loop_s"]) / bond0,
        check_over_bond_modify_plus_bond=((C.sec(b1, "Modify") - C.sec(b0, "Modify"))
                                          + (C.sec(b1, "Bond") - bond0)) / bond0,
        not_due_over_bond=(b100["loop_s"] - b0["loop_s"]) / bond0,
        check_ns_per_beam_step=(b1["loop_s"] - b0["loop_s"]) / (NB * S) * 1e9,
        bond_ns_per_beam_step=bond0 / (NB * S) * 1e9)
    rb = res["b_break_check"]
    C.log(f"RATIOS skip(b): Loop nevery1/nofix = {rb['loop_ratio_n1_over_nofix']:.3f}, nevery100/nofix = "
          f"{rb['loop_ratio_n100_over_nofix']:.3f}; Modify n1/nofix = {rb['modify_ratio_n1_over_nofix']:.2f}, "
          f"n100/nofix = {rb['modify_ratio_n100_over_nofix']:.2f}; check/Bond = {rb['check_over_bond_loopdiff']:.3f} "
          f"(from Loop), {rb['check_over_bond_modify_plus_bond']:.3f} (dModify+dBond); "
          f"check {rb['check_ns_per_beam_step']:.1f} ns vs Bond {rb['bond_ns_per_beam_step']:.1f} ns per beam-step")


def part_c(a, v, res, NB, S):
    # (c) per-beam output
    C.log("(c) per-beam dump")
    only = dict(node_dump=False, crack_dump=False)
    alt = C.alternate({"every100": v("bd100", dump_every=100, beam_dump=100, **only),
                       "every100_local": v("bd100l", dump_every=100, beam_dump=100, beam_style="local", **only),
                       "every10000": v("bd10000", dump_every=10000, beam_dump=10000, **only),
                       "none": v("bd0")}, a.repeat)
    c100, c1e4, c0 = (alt[k]["best"] for k in ("every100", "every10000", "none"))
    res["c_beam_dump"] = dict(
        runs=C.strip_runs(alt),
        loop_s={k: alt[k]["best"]["loop_s"] for k in alt},
        output_s={k: C.sec(alt[k]["best"], "Output") for k in alt},
        loop_ratio_100_over_none=c100["loop_s"] / c0["loop_s"],
        loop_ratio_10000_over_none=c1e4["loop_s"] / c0["loop_s"],
        output_ratio_local_over_beam=C.sec(alt["every100_local"]["best"], "Output") / C.sec(c100, "Output"),
        ns_per_beam_per_dump=C.sec(c100, "Output") / (NB * (S // 100)) * 1e9)
    rc = res["c_beam_dump"]
    C.log(f"RATIOS skip(c): Loop beam-dump every 100 / none = {rc['loop_ratio_100_over_none']:.3f}, "
          f"every 10000 / none = {rc['loop_ratio_10000_over_none']:.3f}; "
          f"{rc['ns_per_beam_per_dump']:.0f} ns per beam per dump; Output dump local (bond/local + "
          f"property/local) / dump beam = {rc['output_ratio_local_over_beam']:.3f}")


def part_d(a, res):
    # (d) one pass (fix gear damp ... enforce2d) against three more fixes
    data, js = C.block(a.d_nodes)
    N, S = js["counts"]["atoms"], a.d_steps
    C.log(f"(d) damping inside fix gear vs fix viscous + viscous/sphere + enforce2d: {N} nodes, {S} steps")
    decks = {k: C.scene_deck(data, js, S, thermo=S, dump_every=0, damp_in_gear=(k == "fused"))
             for k in ("fused", "separate")}
    alt = C.alternate({k: (lambda k=k: C.run_lmp(decks[k], f"skip_d_{k}", rss=False)) for k in decks},
                      a.d_repeat, quiet=True)
    f, s = alt["fused"]["best"], alt["separate"]["best"]
    mod = {k: C.sec(alt[k]["best"], "Modify") for k in alt}
    res["d_passes"] = dict(
        runs=C.strip_runs(alt), nodes=N, steps=S,
        loop_ratio_separate_over_fused=s["loop_s"] / f["loop_s"],
        median_loop_ratio=alt["separate"]["median_loop_s"] / alt["fused"]["median_loop_s"],
        modify_s=mod, modify_ratio_separate_over_fused=mod["separate"] / mod["fused"],
        saving_ns_per_node_step=(s["loop_s"] - f["loop_s"]) / (N * S) * 1e9,
        modify_saving_ns_per_node_step=(mod["separate"] - mod["fused"]) / (N * S) * 1e9)
    rd = res["d_passes"]
    C.log(f"RATIOS skip(d): Loop separate/fused = {rd['loop_ratio_separate_over_fused']:.3f} (medians "
          f"{rd['median_loop_ratio']:.3f}), Modify separate/fused = {rd['modify_ratio_separate_over_fused']:.3f}; "
          f"saving {rd['saving_ns_per_node_step']:.1f} ns/node-step (Modify {rd['modify_saving_ns_per_node_step']:.1f})")


def plot(res, N, S):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(8, 4))
        labels = ["lattice only", "+pair zero", "brk nevery 1", "brk nevery 100", "no brk",
                  "beam dump /100", "beam dump /10000", "no beam dump"]
        ra, rb, rc = (res.get(k, {}) for k in ("a_pair_list", "b_break_check", "c_beam_dump"))
        g = lambda d, k: d.get("loop_s", {}).get(k, 0.0) if d else 0.0  # noqa: E731
        vals = [ra.get("lattice_only", {}).get("loop_s", 0.0), ra.get("pair_zero", {}).get("loop_s", 0.0),
                g(rb, "nevery1"), g(rb, "nevery100"), g(rb, "nofix"),
                g(rc, "every100"), g(rc, "every10000"), g(rc, "none")]
        ax.bar(range(len(vals)), vals, color=["C0", "C0", "C1", "C1", "C1", "C2", "C2", "C2"])
        ax.set_xticks(range(len(vals)), labels, rotation=30, ha="right")
        ax.set_ylabel(f"Loop time, s ({N} nodes, {S} steps)")
        fig.tight_layout(); fig.savefig(C.RESULTS / "bench_skip.png", dpi=100)
    except Exception as e:
        C.log(f"no plot: {e}")


if __name__ == "__main__":
    main()
