#!/usr/bin/python3
"""Run all WOODBEAM benchmarks one after the other and print their RATIOS lines.

    /usr/bin/python3 bench/run_all.py [--quick] [--only scaling mpi skip bond gear profile profile_sizes]

Default: ~15 min on the 2-core machine; --quick: smoke versions (~1-2 min in all).
Each benchmark writes bench/results/<name>.json (+ PNG); --quick writes to
bench/results/quick/ instead (never over the full results). The benchmarks run one at a
time: they time themselves side by side (A/B/A/B, best of several), and running two
at once would make both noisy. bench_bond.py and bench_gear.py belong to their authors;
they are called with --quick when --quick is given.
"""
import argparse
import json
import subprocess
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
PY = "/usr/bin/python3"
ALL = {
    "scaling": "bench_scaling.py",
    "mpi": "bench_mpi.py",
    "skip": "bench_skip.py",
    "bond": "bench_bond.py",
    "gear": "bench_gear.py",
    "profile": "profile_callgrind.py",
    "profile_sizes": "profile_callgrind.py",
}
# extra arguments (full run, --quick run); the 1e6-node count (~20 min under callgrind) is
# run by hand: profile_callgrind.py --sizes 1e3 1e4 1e5 1e6
ARGS = {"profile_sizes": (["--sizes", "1e3", "1e4", "1e5"], ["--sizes", "1e3", "3e3"])}

# summary lines of the benchmarks owned by others (they print no RATIOS line)
EXTRA = {"bond": ("ratio", "x bpm", "over"), "gear": ("cost per step", "ratio")}


def summary(res):
    """Key numbers of every results file present (also those of earlier runs)."""
    print(f"\n==== summary of {res} ====")
    def load(n):
        try:
            return json.loads((res / n).read_text())
        except (OSError, ValueError):
            return None
    d = load("bench_scaling.json")
    if d:
        print(f"scaling: exponent {d['exponent']:.3f}; ns/node-step " +
              ", ".join(f"{r['nodes']}: {r['ns_per_node_step']:.0f}" for r in d["rows"]) +
              f"; {d['lammps_mem_bytes_per_node']:.0f} B/node (LAMMPS), max RSS {d['max_rss_mb_largest']:.0f} MB "
              f"at {d['nodes_largest']} nodes")
    d = load("bench_mpi.json")
    if d:
        sw, b = d["strong_weak"], d["balance"]
        print(f"mpi: strong efficiency {sw['strong_efficiency']:.2f} (median {sw['median_strong_efficiency']:.2f}), "
              f"weak {sw['weak_efficiency']:.2f}; rt balance gain " +
              ", ".join(f"{k} {v:.2f}x" for k, v in b["gain_over_none"].items()))
    d = load("bench_skip.json")
    if d:
        parts = []
        if "a_pair_list" in d:
            parts.append(f"pair zero/lattice {d['a_pair_list']['loop_ratio_pairzero_over_lattice']:.2f}")
        if "b_break_check" in d:
            bb = d["b_break_check"]
            parts.append(f"check n1/none {bb['loop_ratio_n1_over_nofix']:.2f}, n100/none "
                         f"{bb['loop_ratio_n100_over_nofix']:.2f}, check/Bond {bb['check_over_bond_loopdiff']:.2f}")
        if "c_beam_dump" in d:
            parts.append(f"beam dump /100 over none {d['c_beam_dump']['loop_ratio_100_over_none']:.2f}")
        print("skip: " + "; ".join(parts))
    d = load("bench_bond.json")
    if d:
        for n, v in d.get("sizes", {}).items():
            r = v.get("ratios", {})
            lv = d.get("levels", {}).get("auto", "?")
            print(f"bond ({n} nodes, loop {lv}): bpm/timoshenko Bond time {r.get('bpm_over_timoshenko_bond', 0):.2f}, "
                  f"timoshenko/harmonic {r.get('timoshenko_over_harmonic_bond', 0):.2f}, "
                  f"whole step scene/(harmonic + nve) {r.get('scene_over_harmonic_loop', 0):.2f}")
    d = load("gear_vs_verlet.json")
    if d and "cost" in d:
        print(f"gear: cost per step gear/verlet {d['cost'].get('ratio_step', 0):.2f} "
              f"(integrator alone {d['cost'].get('ratio_integrator_only', 0):.2f})")
    d = load("profile_callgrind.json")
    if d:
        print(f"profile: {d['ir_per_node_step']:.0f} instructions per node-step")
    d = load("profile_callgrind_sizes.json")
    if d:
        print(f"profile sizes: exponent of instructions/step vs N {d['exponent']:.3f} (" +
              ", ".join(f"{r['nodes']}: {r['ir_per_node_step']:.0f}" for r in d["rows"]) + " per node-step)")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--only", nargs="+", choices=list(ALL), default=list(ALL))
    a = ap.parse_args()
    ratios, failed, times = [], [], {}
    if a.quick:
        (HERE / "results" / "quick").mkdir(parents=True, exist_ok=True)
    for name in a.only:
        script = HERE / ALL[name]
        if not script.exists():
            print(f"== {name}: {script.name} missing, skipped", flush=True)
            continue
        cmd = [PY, str(script)] + (["--quick"] if a.quick else []) + list(ARGS.get(name, ([], []))[int(a.quick)])
        if a.quick and name == "bond":      # smoke runs never overwrite the full results
            cmd += ["--out", str(HERE / "results" / "quick" / "bench_bond.json")]
        elif a.quick and name == "gear":
            cmd += ["--out", str(HERE / "results" / "quick")]
        print(f"== {name}: {' '.join(cmd)}", flush=True)
        t0 = time.time()
        p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, cwd=HERE.parent)
        for line in p.stdout:
            print("   " + line, end="", flush=True)
            if "RATIOS" in line or (name in EXTRA and any(w in line.lower() for w in EXTRA[name])):
                ratios.append(f"[{name}] {line.strip()}")
        p.wait()
        times[name] = time.time() - t0
        if p.returncode != 0:
            failed.append(name)
        print(f"== {name}: rc {p.returncode}, {times[name]:.0f} s", flush=True)
    print("\n==== RATIOS (measured side by side in each script) ====")
    for r in ratios:
        print(r)
    print("times: " + ", ".join(f"{k} {v:.0f} s" for k, v in times.items()))
    summary(HERE / "results" / ("quick" if a.quick else ""))
    if failed:
        print("FAILED: " + " ".join(failed))
        sys.exit(1)


if __name__ == "__main__":
    main()
