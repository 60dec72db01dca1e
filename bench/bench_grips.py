#!/usr/bin/python3
"""Grips: the loading points tied by fix beam/grip against tie bonds (-var grips).

1. memory: a notched RT specimen of --nodes lattice nodes (default 1e6; rt preset with
   length = 2 x width, ~1000 ties per loading point) through read_data and --mem-steps
   steps of the fracture scene (no dumps) on 2 ranks, both grips: the maximum resident
   set size of every rank (/usr/bin/time -v per rank), LAMMPS' memory line, the longest
   special list and the loop time. The fix runs first (the tie bonds need ~8 B x atoms
   x ties per rank in read_data).
2. efficiency: the paper-size RT specimen (rt --size large) in the same scene, np 1 and
   np 2 alternating, best of --repeat, --eff-steps steps from the start of the pull (the
   elastic ramp: the whole run to failure, ~10 min per run on 1 rank, is too long for
   the shared machine), both grips: strong efficiency T1 / (2 T2) of the loop time,
   also of the CPU time (user + system of all ranks: less sensitive to other load).

    /usr/bin/python3 bench/bench_grips.py [--nodes 1e6] [--mem-steps 1000] [--eff-steps 2000]
                                          [--repeat 3] [--grips fix bonds]
                                          [--skip-memory] [--skip-efficiency]
Writes bench/results/grips.json.
"""
import argparse
import json
import math
import re
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import common as C  # noqa: E402



def notched(nodes, grips):
    """rt specimen with about `nodes` lattice nodes, length = 2 x width."""
    width = math.sqrt(nodes / C.NODES_PER_MM2 / 2.0)
    args = ["--length", f"{2 * width:.3f}", "--width", f"{width:.3f}", "--grips", grips]
    return C.specimen("rt", f"rt_{int(nodes)}_{grips}", args)


def special_max(run_name):
    text = (C.WORK / f"{run_name}.log").read_text()
    return int(re.search(r"(\d+) = max # of special neighbors", text).group(1))


def memory(a):
    out = {}
    for g in a.grips:
        data, spec = notched(a.nodes, g)
        deck = C.scene_deck(data, spec, a.mem_steps, thermo=a.mem_steps, dump_every=0)
        name = f"grips_mem_{g}"
        C.log(f"memory {g}: {spec['counts']['atoms']} atoms, {spec['counts']['tie_beams']} tie bonds, "
              f"ties {spec['loading_points']['ties']['left']} + {spec['loading_points']['ties']['right']}")
        try:
            r = C.run_lmp(deck, name, 2, timeout=7200)
        except RuntimeError as e:
            out[g] = dict(failed=str(e)[-2000:])
            continue
        out[g] = dict(atoms=spec["counts"]["atoms"], nodes=spec["counts"]["nodes"],
                      tie_bonds=spec["counts"]["tie_beams"], ties=spec["loading_points"]["ties"],
                      max_rss_rank_mb=r["rss_rank_mb"], lammps_mem_mb_min_avg_max=r.get("mem_mb"),
                      special_max=special_max(name), loop_s=r["loop_s"], steps=r["steps"], wall_s=r["wall_s"],
                      cpu_rank_s=r["cpu_rank_s"], nghost=r.get("nghost"), machine=C.machine_info())
        C.log(f"  max RSS per rank {', '.join(f'{x:.0f}' for x in r['rss_rank_mb'])} MB, special max "
              f"{out[g]['special_max']}, loop {r['loop_s']:.1f} s, wall {r['wall_s']:.1f} s")
    return out


def efficiency(a):
    out = {}
    for g in a.grips:
        data, spec = C.specimen("rt", f"rt_large_{g}", ["--size", "large", "--grips", g])
        deck = C.scene_deck(data, spec, a.eff_steps, thermo=a.eff_steps, dump_every=0)
        alt = C.alternate({"np1": lambda: C.run_lmp(deck, f"grips_eff_{g}_np1", 1),
                           "np2": lambda: C.run_lmp(deck, f"grips_eff_{g}_np2", 2)}, a.repeat,
                          label=f"{g} ", quiet=True)
        b1, b2 = alt["np1"]["best"], alt["np2"]["best"]
        cpu1, cpu2 = min(r["cpu_s"] for r in alt["np1"]["runs"]), min(sum(r["cpu_rank_s"]) for r in alt["np2"]["runs"])
        out[g] = dict(atoms=spec["counts"]["atoms"], steps=a.eff_steps, loop_s_np1=b1["loop_s"], loop_s_np2=b2["loop_s"],
                      efficiency=b1["loop_s"] / (2 * b2["loop_s"]),
                      median_efficiency=alt["np1"]["median_loop_s"] / (2 * alt["np2"]["median_loop_s"]),
                      cpu_s_np1=cpu1, cpu_s_np2_sum=cpu2, cpu_efficiency=cpu1 / cpu2,
                      comm_pct_np2=b2["sections"].get("Comm", {}).get("pct"), nghost_np2=b2.get("nghost"),
                      # min / avg / max over the ranks: the load balance of the best np 2 run
                      sections_np1=b1["sections"], sections_np2=b2["sections"],
                      runs={k: [dict(loop_s=r["loop_s"], busy_before=r.get("busy_before"), cpu_s=r.get("cpu_s"))
                                for r in alt[k]["runs"]] for k in alt}, machine=C.machine_info())
        C.log(f"RATIOS grips {g}: efficiency np2 {out[g]['efficiency']:.3f} (median "
              f"{out[g]['median_efficiency']:.3f}, CPU time {out[g]['cpu_efficiency']:.3f})")
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--nodes", type=float, default=1e6)
    ap.add_argument("--mem-steps", type=int, default=1000)
    ap.add_argument("--eff-steps", type=int, default=2000)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--grips", nargs="+", choices=["fix", "bonds"], default=["fix", "bonds"])
    ap.add_argument("--skip-memory", action="store_true")
    ap.add_argument("--skip-efficiency", action="store_true")
    a = ap.parse_args()
    path = C.RESULTS / "grips.json"
    res = json.loads(path.read_text()) if path.exists() else {}
    res.update(machine=C.machine_info(), args=vars(a))
    if not a.skip_memory:
        res["memory"] = {**res.get("memory", {}), **memory(a)}
        C.save("grips", res)
    if not a.skip_efficiency:
        res["efficiency"] = {**res.get("efficiency", {}), **efficiency(a)}
        C.save("grips", res)


if __name__ == "__main__":
    main()
