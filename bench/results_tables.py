#!/usr/bin/python3
"""The results tables of bench/README.md, made from bench/results/*.json.

Every table sits in the README between ``<!-- tables:begin NAME -->`` and
``<!-- tables:end NAME -->``; TABLES says which JSON files feed it. Each row names the CPU,
the commit and the command of its run as the JSON records them ("not recorded" where it
does not). No numpy: json and the standard library only.

    /usr/bin/python3 bench/results_tables.py            # write the tables into bench/README.md
    /usr/bin/python3 bench/results_tables.py --check    # exit 1 if the README's tables differ
"""
import argparse
import ast
import difflib
import json
import re
import sys
from pathlib import Path

BENCH = Path(__file__).resolve().parent
RESULTS = BENCH / "results"
README = BENCH / "README.md"
NR = "not recorded"
MARK = re.compile(r"(<!-- tables:begin (\S+) -->\n)(.*?)(<!-- tables:end \2 -->)", re.S)


# ----------------------------------------------------------------- formatting
def num(x, nd=1):
    """x with nd decimals; integers >= 10 000 with thin groups (12 500)."""
    if x is None:
        return "-"
    if nd == 0:
        return f"{round(x):,}".replace(",", " ")
    return f"{x:.{nd}f}"


def pct(x, nd=1, sign=False):
    return "-" if x is None else (f"{100 * x:+.{nd}f} %" if sign else f"{100 * x:.{nd}f} %")


def cell(s):
    return str(s).replace("|", "\\|").replace("\n", " ")


def table(header, rows):
    """Markdown table; header items ending in ':' are right-aligned (the colon dropped)."""
    names = [h.rstrip(":") for h in header]
    align = ["---:" if h.endswith(":") else "---" for h in header]
    out = ["| " + " | ".join(names) + " |", "| " + " | ".join(align) + " |"]
    out += ["| " + " | ".join(cell(c) for c in r) + " |" for r in rows]
    return out


class Commands:
    """Commands of a table's rows as footnotes: a row's cell is [n], the list follows the table."""

    def __init__(self):
        self.items = []

    def ref(self, cmd):
        cmd = (cmd or "").strip()
        if not cmd or cmd == NR:
            return NR
        if cmd not in self.items:
            self.items.append(cmd)
        return f"[{self.items.index(cmd) + 1}]"

    def lines(self):
        return [f"[{i}] `{c}`  " for i, c in enumerate(self.items, 1)] if self.items else []


# ----------------------------------------------------------------- provenance
def load(name):
    return json.loads((RESULTS / name).read_text())


def cpu_of(m):
    """The CPU as a machine record names it: common.machine_info() (cpu_model, cpus), the
    bench_bond record (cpu: model, cores, flags) or a free-text string."""
    if not m:
        return NR
    if isinstance(m, str):
        return re.sub(r"^[A-Z]: ", "", m)
    if isinstance(m.get("cpu"), dict):
        c = m["cpu"]
        flags = ["AVX2" if c.get("avx2") else "no AVX2", "AVX-512" if c.get("avx512") else "no AVX-512"]
        return ", ".join([c.get("model") or NR, f"{c.get('cores')} cores", *flags])
    if m.get("cpu_model"):
        return m["cpu_model"] + (f", {m['cpus']} CPUs" if m.get("cpus") else "")
    return NR


def commit_of(m):
    if not isinstance(m, dict):
        return NR
    return m.get("git_head") or m.get("git") or NR


def args_command(script, args):
    """The invocation as the JSON records it: the script and its argparse values."""
    if not args:
        return NR
    vals = ", ".join(f"{k} {' '.join(map(str, v)) if isinstance(v, list) else v}" for k, v in args.items())
    return f"bench/{script} (recorded args: {vals})"


def command_of(doc, script, machine=None):
    """The command a results file (or one of its parts, with its own machine record) names:
    its 'command', its machine record's, or the script with the argparse values it recorded."""
    m = machine if machine is not None else doc.get("machine")
    if doc.get("command"):
        return doc["command"]
    if isinstance(m, dict) and m.get("command"):
        return m["command"]
    return args_command(script, doc.get("args"))


def deck_defaults():
    """{(preset, size): variant}: the decks' defaults as bench_fracture.py names them
    (DECK_DEFAULT for RT, DECK_DEFAULT_CONSTANT for the others), read without importing it."""
    found = {}
    for node in ast.parse((BENCH / "bench_fracture.py").read_text()).body:
        if isinstance(node, ast.Assign) and isinstance(node.targets[0], ast.Name):
            if node.targets[0].id in ("DECK_DEFAULT", "DECK_DEFAULT_CONSTANT"):
                found[node.targets[0].id] = ast.literal_eval(node.value)
    return {(p, size): found["DECK_DEFAULT" if p == "rt" else "DECK_DEFAULT_CONSTANT"][size]
            for p in ("rt", "tr", "rt45") for size in ("default", "large")}


def same_run(m1, m2):
    keys = ("git_head", "liblammps_sha256_12")
    return isinstance(m1, dict) and isinstance(m2, dict) and all(m1.get(k) == m2.get(k) for k in keys)


# ----------------------------------------------------------------- tables
def t_bond(files):
    cmds, rows = Commands(), []
    for f in files:
        d = load(f)
        lv = d["levels"]
        prov = [cpu_of(d), commit_of(d), cmds.ref(d.get("command"))]
        for size in sorted(d["sizes"], key=int):
            s = d["sizes"][size]
            for level in [lv["auto"]] + [x for x in lv["runnable"] if x != lv["auto"]]:
                v, sc = ("timoshenko", "scene") if level == lv["auto"] else (f"timoshenko@{level}", f"scene@{level}")
                r = s["ratios"]
                rows.append([f, f"{num(s['nodes'], 0)} ({num(s['bonds'], 0)})", level,
                             num(s["best"][v]["best_bond_ns"]), num(r[f"bpm_over_{v}_bond"]),
                             num(r[f"{v}_over_harmonic_bond"], 2), num(r[f"{sc}_over_harmonic_loop"], 2), *prov])
    return table(["file", "nodes (beams)", "level", "Bond ns per beam-step:", "bpm / it (≥ 10):",
                  "it / harmonic (≤ 2.5):", "step / (harmonic + nve) (≤ 3):", "CPU", "commit", "command"],
                 rows) + cmds.lines()


def t_gear(files):
    d = load(files[0])
    err = {}
    for case, c in d["cases"].items():
        for r in c["runs"]:
            err[(case, r["omega_dt"], r["integrator"])] = r["err_x"]
    hs = sorted({k[1] for k in err}, reverse=True)
    prov = [cpu_of(d.get("machine")), commit_of(d.get("machine")), (d.get("machine") or {}).get("command") or NR]
    rows = []
    for h in hs:
        row = [files[0], h]
        for case in ("vibrating", "loaded"):
            g, v = err.get((case, h, "gear")), err.get((case, h, "nve/bpm/sphere disc"))
            row += [f"{g:.1e}" if g else "-", f"{v:.1e}" if v else "-", num(v / g, 0) if g and v else "-"]
        rows.append(row + prov)
    c = d["cost"]
    out = table(["file", "ω_max dt:", "vibrating: Gear error:", "Verlet error:", "Verlet / Gear:",
                 "loaded: Gear error:", "Verlet error:", "Verlet / Gear:", "CPU", "commit", "command"], rows)
    return out + [f"Cost per step ({num(d['natoms'], 0)} nodes, {c['steps']} steps, best of {c['repeat']}): "
                  f"fix gear {1e3 * c['gear_step_s']:.2f} ms, Verlet {1e3 * c['verlet_step_s']:.2f} ms, "
                  f"ratio {c['ratio_step']:.2f} ({c['ratio_integrator_only']:.2f} for the integrator alone); "
                  f"CPU, commit and command {NR}."]


def t_scaling(files):
    d = load(files[0])
    cmds = Commands()
    prov = [cpu_of(d["machine"]), commit_of(d["machine"]), cmds.ref(command_of(d, "bench_scaling.py"))]
    sep = d.get("separate_fixes", {}).get("rows", {})
    rows = []
    for r in d["rows"]:
        rss = num(r["max_rss_mb"], 0)
        if r["nodes"] == d.get("nodes_largest") and d.get("largest_nodump"):
            rss += f" ({num(d['largest_nodump']['max_rss_mb'], 0)} without output)"
        rows.append([f"{num(r['nodes'], 0)}", num(r["ns_per_node_step"]),
                     num(sep.get(str(r["target"]), {}).get("ns_per_node_step")),
                     num(r["mem_mb"][-1]), rss, *prov])
    mc = d.get("memory_check")
    if mc:
        m = mc.get("machine")
        rows.append([f"{num(mc['nodes'], 0)} (memory check, 10 steps)", "-", "-",
                     num(mc["all_dumps"]["lammps_mem_mb"][-1]),
                     f"{num(mc['all_dumps']['max_rss_mb'], 0)} ({num(mc['no_dumps']['max_rss_mb'], 0)} without output)",
                     cpu_of(m), commit_of(m), cmds.ref(m.get("command") if isinstance(m, dict) else None)])
    out = table(["nodes", "ns/node-step:", "separate fixes, ns/node-step:", "LAMMPS mem MB:", "max RSS MiB, all dumps:",
                 "CPU", "commit", "command"], rows)
    return out + [f"Exponent of the time per step against N: {d['exponent']:.2f} "
                  f"({d['exponent_raw']:.2f} with the raw output cost); max RSS {num(d['rss_bytes_per_node'], 0)} "
                  f"B per node. File: {files[0]}.  "] + cmds.lines()


def symbol(fn):
    """'path/file.cpp:NS::Class::name(args) [object]' -> 'Class::name'."""
    s = re.sub(r"^[^:]*:", "", fn).split("(")[0].split(" [")[0]
    return re.sub(r"^(LAMMPS_NS|WoodBeam)::", "", s)


def t_callgrind(files):
    cmds = Commands()
    s = load(files[0])
    prov = [cpu_of(s["machine"]), commit_of(s["machine"]), cmds.ref(command_of(s, "profile_callgrind.py"))]
    rows = [[files[0], num(r["nodes"], 0), num(r["ir_per_node_step"], 0), *prov] for r in s["rows"]]
    out = table(["file", "nodes", "instructions per node-step:", "CPU", "commit", "command"], rows)
    out.append(f"Exponent of instructions per step against N: {s['exponent']:.3f}.  ")
    p = load(files[1])
    top = ", ".join(f"{symbol(t['fn'])} {t['pct']:.1f} %" for t in p["top"][:5])
    out.append(f"{files[1]}: {num(p['nodes'], 0)} nodes, {p['steps']} steps, {p['ir_per_node_step']:.0f} "
               f"instructions per node-step ({p['ir_per_beam_step']:.0f} per beam-step); exclusive shares {top}; "
               f"CPU {cpu_of(p['machine'])}, commit {commit_of(p['machine'])}, command "
               f"{cmds.ref(command_of(p, 'profile_callgrind.py'))}.  ")
    return out + cmds.lines()


def t_mpi(files):
    d = load(files[0])
    cmds = Commands()
    prov = [cpu_of(d["machine"]), commit_of(d["machine"]), cmds.ref(command_of(d, "bench_mpi.py"))]
    sw, b = d["strong_weak"], d["balance"]
    L = {k: v["best"]["loop_s"] for k, v in sw["runs"].items()}
    rows = [[f"strong: block {num(sw['nodes'], 0)} nodes, {sw['steps']} steps", num(L["np1_N"], 2), num(L["np2_N"], 2),
             f"speedup {sw['speedup']:.2f}, efficiency {sw['strong_efficiency']:.2f} (median "
             f"{sw['median_strong_efficiency']:.2f})", num(sw["comm_pct_np2"]["np2_N"]), "-", *prov],
            [f"weak: {num(sw['nodes'], 0)} nodes on np 1, {num(sw['nodes_2N'], 0)} on np 2", num(L["np1_N"], 2),
             num(L["np2_2N"], 2), f"weak efficiency {sw['weak_efficiency']:.2f}", num(sw["comm_pct_np2"]["np2_2N"]),
             "-", *prov]]
    names = {"np2_none": "ghost multi, no balancing", "np2_none_single": "ghost single (long cutoff for all)",
             "np2_shift": "ghost multi + balance shift", "np2_rcb": "ghost multi + tiled rcb"}
    for k, label in names.items():
        np1 = "np1_single" if k.endswith("single") else "np1"
        res = f"efficiency {b['strong_efficiency'][k]:.2f}"
        if k in b["gain_over_none"] and k != "np2_none_single":
            res += f", {b['gain_over_none'][k]:.2f}x over none"
        if k == "np2_none":
            res += f"; multi over single {b['multi_over_single']['np2']:.2f}x"
        rows.append([f"notched rt, {num(b['atoms'], 0)} atoms, {b['steps']} steps: {label}", num(b["loop_s"][np1], 2),
                     num(b["loop_s"][k], 2), res, num(b["comm_pct"][k]), num(b["nghost"][k][0], 0), *prov])
    return table(["case", "np 1 loop s:", "np 2 loop s:", "result (best of runs)", "Comm % (np 2):",
                  "ghosts per rank:", "CPU", "commit", "command"], rows) + cmds.lines()


def t_skip(files):
    d = load(files[0])
    cmds = Commands()
    done = set(d.get("args", {}).get("parts", "abcd"))

    def prov(part):
        if part in done:
            return [cpu_of(d["machine"]), commit_of(d["machine"]), cmds.ref(command_of(d, "bench_skip.py"))]
        return [NR, NR, f"{NR} (part kept from an earlier run)"]

    a, b, c, dd = (d.get(k) for k in ("a_pair_list", "b_break_check", "c_beam_dump", "d_passes"))
    rows = []
    if a:
        rows += [["(a) pair list", "pair_style zero 1.0 / lattice only", num(a["loop_ratio_pairzero_over_lattice"], 3),
                  f"Neigh {a['pair_zero']['neigh_s']:.2f} s, {a['pair_zero']['builds']} builds", *prov("a")],
                 ["(a) pair list", "zero 30 µm rebuilt every 10 steps / lattice only",
                  num(a["loop_ratio_pairzero30_over_lattice"], 3),
                  f"Neigh {a['pair_zero_30um_every10']['neigh_s']:.2f} s, "
                  f"{a['pair_zero_30um_every10']['builds']} builds", *prov("a")]]
    if b:
        rows.append(["(b) breaking check", "fix beam/break nevery 1 / nevery 100 / no fix",
                     f"{b['loop_ratio_n1_over_nofix']:.3f} / {b['loop_ratio_n100_over_nofix']:.3f} / 1",
                     f"check {b['check_ns_per_beam_step']:.2f} ns per beam-step against Bond "
                     f"{b['bond_ns_per_beam_step']:.1f} ns", *prov("b")])
    if c:
        rows.append(["(c) per-beam output", "dump beam every 100 / every 10 000 / none",
                     f"{c['loop_ratio_100_over_none']:.2f} / {c['loop_ratio_10000_over_none']:.2f} / 1",
                     f"{c['ns_per_beam_per_dump']:.0f} ns per beam per dump; Output of dump local (bond/local + "
                     f"property/local) / dump beam {c['output_ratio_local_over_beam']:.2f}", *prov("c")])
    if dd:
        rows.append(["(d) passes over the atoms", f"fix viscous + viscous/sphere + enforce2d / fix gear damp "
                     f"enforce2d, {num(dd['nodes'], 0)} nodes", f"{dd['loop_ratio_separate_over_fused']:.2f}",
                     f"median {dd['median_loop_ratio']:.2f}; Modify {dd['modify_ratio_separate_over_fused']:.2f}; "
                     f"{dd['saving_ns_per_node_step']:.0f} ns per node-step saved", *prov("d")])
    out = table(["part", "variants", "Loop ratio:", "detail", "CPU", "commit", "command"], rows)
    return out + [f"Block of {num(d['nodes'], 0)} nodes, {num(d['beams'], 0)} beams, {d['steps']} steps "
                  f"(parts a-c); {files[0]}.  "] + cmds.lines()


def t_grips(files):
    d = load(files[0])
    cmds = Commands()

    def prov(m):
        if same_run(m, d.get("machine")):
            cmd = command_of(d, "bench_grips.py")
        else:
            cmd = m.get("command") if isinstance(m, dict) else None
        return [cpu_of(m), commit_of(m), cmds.ref(cmd)]

    rows = []
    for g, r in d.get("memory", {}).items():
        rows.append([g, num(r["atoms"], 0), num(r["tie_bonds"], 0), num(r["special_max"], 0),
                     num(r["lammps_mem_mb_min_avg_max"][-1], 0), " / ".join(num(x, 0) for x in r["max_rss_rank_mb"]),
                     *prov(r.get("machine"))])
    out = table(["grips", "atoms (2 ranks)", "tie bonds:", "longest special list:", "LAMMPS memory MB:",
                 "max RSS per rank MiB:", "CPU", "commit", "command"], rows)
    rows = []
    for g, r in d.get("efficiency", {}).items():
        busy = max(x.get("busy_before") or 0.0 for k in r["runs"] for x in r["runs"][k])
        rows.append([g, f"{num(r['atoms'], 0)} atoms, {r['steps']} steps", num(r["loop_s_np1"], 2),
                     num(r["loop_s_np2"], 2), num(r["efficiency"], 3), num(r["median_efficiency"], 3),
                     num(r["cpu_efficiency"], 3), num(r["comm_pct_np2"]), num(busy, 2), *prov(r.get("machine"))])
    out += [""] + table(["grips", "run", "np 1 loop s:", "np 2 loop s:", "T1 / (2 T2), best:", "median:",
                         "CPU time:", "Comm % (np 2):", "other load before a run (cores, max):",
                         "CPU", "commit", "command"], rows)
    return out + cmds.lines()


def t_static_scaling(files):
    d = load(files[0])
    cmds = Commands()
    by = {}
    for r in d["rows"]:
        if r.get("variant") == "default" and r.get("preload_s") is not None:
            by.setdefault(r["nodes"], {})[r["ranks"]] = r
    rows = []
    for n in sorted(by):
        rs = [by[n][k] for k in sorted(by[n])]
        rows.append([num(n, 0), " / ".join(str(r["ranks"]) for r in rs),
                     " / ".join(num(r["preload_s"], 1) for r in rs),
                     " / ".join(num(max(r["rss_rank_mb"]), 0) for r in rs),
                     " / ".join(num(max(r["base_rss_rank_mb"]), 0) for r in rs),
                     " / ".join(sorted({r.get("cpu_model") or NR for r in rs})),
                     " / ".join(r.get("git") or NR for r in rs),
                     " / ".join(cmds.ref(r.get("command")) for r in rs)])
    out = table(["nodes", "ranks:", "pre-load s:", "max RSS per rank MB:", "without the fix MB:",
                 "CPU", "commit", "command"], rows)
    fits = []
    for np_ in (1, 2):
        f = d.get("fits", {}).get(f"default_np{np_}") or {}
        if f.get("preload_time") and f.get("max_rss_per_rank"):
            fits.append(f"{np_} rank{'s' if np_ > 1 else ''}: time ~ n^{f['preload_time']['exponent']:.2f}, "
                        f"memory per rank ~ n^{f['max_rss_per_rank']['exponent']:.2f}")
    return out + [f"Fits ({files[0]}, variant default): " + "; ".join(fits) + ".  "] + cmds.lines()


def t_elastic_solve(files):
    d = load(files[0])
    cmds = Commands()
    prov = [cpu_of(d.get("machine")), commit_of(d.get("machine")), cmds.ref(d.get("command"))]
    rows = [[r["data"], num(r["dof"], 0), num(r["read_s"], 2), num(r["assemble_s"], 2), num(r["order_s"], 2),
             num(r["factor_solve2_s"], 2), num(r["colamd_slice_factor_solve2_s"], 2), f"{r['max_rel_diff']:.1e}",
             *prov] for r in d["runs"]]
    return table(["data", "DOF:", "read s:", "assemble s:", "order s:", "factor + 2 solves s:",
                  "COLAMD, pivoting s:", "max rel. difference:", "CPU", "commit", "command"], rows) + cmds.lines()


def separated(s):
    """False when the deck prints fix beam/load's separation line and the variant's first run
    (the one whose lines the JSON keeps) has none: it stopped at t_max or nsteps_max."""
    return any("separated at step" in ln for ln in s.get("printed", []))


def _fracture_rows(f, d, cmds, only=None):
    m = d["machine"]
    prov = [cpu_of(m), commit_of(m), cmds.ref(command_of(d, "bench_fracture.py"))]
    rows = []
    for test, t in d["tests"].items():
        dflt = deck_defaults().get((test, d["size"]))
        says = any("fix beam/load" in ln for s in t["variants"].values() for ln in s.get("printed", []))
        ref = ", ".join(d["reference"])
        if says and not separated(t["variants"]["reference"]):
            ref += " (did not separate: errors not meaningful)"
        for name, s in t["variants"].items():
            if name == "reference" or (only and name not in only):
                continue
            rows.append([f, test.upper(), f"**{name}**" if name == dflt else name, ref, num(s["steps"], 0),
                         num(s["wall_s"]), pct(s["peak_err_max"], 2), pct(s["disp_at_peak_err_max"], 2),
                         f"{pct(s['ruptures_err_max'], 0)} / {pct(s['peels_err_max'], 0)}",
                         num(s["jaccard_min"], 2), *prov])
        sp, r = t["seed_spread"], t["variants"]["reference"]
        rows.append([f, test.upper(), "seed spread of the references", ref, num(r["steps"], 0), num(r["wall_s"]),
                     pct(sp["peak"], 1), pct(sp["disp_at_peak"], 1),
                     f"{pct(sp['ruptures'], 0)} / {pct(sp['peels'], 0)}", f"{sp['jaccard']:.2f} (between seeds)",
                     *prov])
    return rows


# variants tabled of a file (default: all)
ONLY = {"bench_fracture_large_trlarge.json": ["const_v0.04_dt0.0008_ramp75"]}


def _runs_line(files):
    runs = []
    for f in files:
        d = load(f)
        runs.append(f"{f}: seeds {', '.join(map(str, d['seeds']))}, {d['np']} rank{'s' if d['np'] > 1 else ''} "
                    f"per run, {d['jobs']} run{'s' if d['jobs'] > 1 else ''} at once")
    return "; ".join(runs) + "."


def t_fracture(files):
    """One row per file, test and variant."""
    cmds, rows = Commands(), []
    for f in files:
        rows += _fracture_rows(f, load(f), cmds, ONLY.get(f))
    out = table(["file", "test", "variant (**the deck's default**)", "reference", "steps (mean):", "wall s (mean):",
                 "peak error, max:", "disp. at peak, max:", "ruptures / peels, max:", "Jaccard, min:",
                 "CPU", "commit", "command"], rows)
    return out + [_runs_line(files) + "  "] + cmds.lines()


def t_fracture_refs(files):
    """One row per test and variant, a column per file (its reference): the same runs
    against several references."""
    docs = {f: load(f) for f in files}
    cmds, keys = Commands(), []
    for d in docs.values():
        for test, t in d["tests"].items():
            keys += [(test, n) for n in [*t["variants"], "spread"] if n != "reference" and (test, n) not in keys]
    tests = list(dict.fromkeys(k[0] for k in keys))
    keys.sort(key=lambda k: (tests.index(k[0]), k[1] == "spread"))

    def errs(d, test, name):
        t = d["tests"].get(test)
        if not t or (name != "spread" and name not in t["variants"]):
            return "-"
        ref = t["variants"]["reference"]
        if name == "spread":
            sp = t["seed_spread"]
            cellv = (f"{100 * sp['peak']:.1f} / {100 * sp['disp_at_peak']:.1f} / {100 * sp['ruptures']:.0f} / "
                     f"{100 * sp['peels']:.0f} %, J {sp['jaccard']:.2f}; {num(ref['steps'], 0)} steps, "
                     f"{num(ref['wall_s'])} s")
        else:
            v = t["variants"][name]
            cellv = (f"{100 * v['peak_err_max']:.1f} / {100 * v['disp_at_peak_err_max']:.1f} / "
                     f"{100 * v['ruptures_err_max']:.0f} / {100 * v['peels_err_max']:.0f} %, J {v['jaccard_min']:.2f}")
        return cellv if separated(ref) else cellv + " (the reference did not separate)"

    rows = []
    for test, name in keys:
        d = next(d for d in docs.values() if test in d["tests"] and (name == "spread" or name in d["tests"][test]["variants"]))
        v = d["tests"][test]["variants"]["reference" if name == "spread" else name]
        dflt = deck_defaults().get((test, d["size"]))
        label = "seed spread of the references" if name == "spread" else f"**{name}**" if name == dflt else name
        prov = [" / ".join(dict.fromkeys(cpu_of(x["machine"]) for x in docs.values())),
                " / ".join(dict.fromkeys(commit_of(x["machine"]) for x in docs.values())),
                " / ".join(dict.fromkeys(cmds.ref(command_of(x, "bench_fracture.py")) for x in docs.values()))]
        rows.append([test.upper(), label, "-" if name == "spread" else num(v["steps"], 0),
                     "-" if name == "spread" else num(v["wall_s"]),
                     *(errs(x, test, name) for x in docs.values()), *prov])
    heads = [f"{f}: vs {', '.join(d['reference'])}" for f, d in docs.items()]
    out = table(["test", "variant (**the deck's default**)", "steps (mean):", "wall s (mean):", *heads,
                 "CPU", "commit", "command"], rows)
    return out + ["Cells: largest error over the seeds of the peak / the displacement at the peak / ruptures / "
                  "peels, J the smallest Jaccard; spread rows: the references' std/mean, the mean Jaccard "
                  "between seeds, their mean steps and wall time. " + _runs_line(files) + "  "] + cmds.lines()


# name -> (function, the JSON files it reads, in bench/results/)
TABLES = {
    "bond": (t_bond, ["bench_bond_levels_idle.json", "bench_bond_levels.json"]),
    "gear": (t_gear, ["gear_vs_verlet.json"]),
    "scaling": (t_scaling, ["bench_scaling.json"]),
    "callgrind": (t_callgrind, ["profile_callgrind_sizes.json", "profile_callgrind.json"]),
    "mpi": (t_mpi, ["bench_mpi.json"]),
    "skip": (t_skip, ["bench_skip.json"]),
    "grips": (t_grips, ["grips.json"]),
    "static_scaling": (t_static_scaling, ["bench_static_scaling.json"]),
    "elastic_solve": (t_elastic_solve, ["elastic_solve.json"]),
    "fracture_default": (t_fracture_refs, ["bench_fracture_defaultdeckfix.json",
                                           "bench_fracture_defaultdeckfix_static.json"]),
    "fracture_large": (t_fracture, ["bench_fracture_largedeckfix.json", "bench_fracture_large_trlarge.json"]),
}


def t_files():
    """Which JSON file feeds which table, and the files no table reads."""
    used = {f for _, fs in TABLES.values() for f in fs}
    rest = sorted(p.name for p in RESULTS.glob("*.json") if p.name not in used)
    return ["Tabled: " + "; ".join(f"{n}: {', '.join(fs)}" for n, (_, fs) in TABLES.items()) + ".  ",
            "Not tabled: " + (", ".join(rest) or "none") + "."]


def render(name):
    """The text between the markers of table NAME."""
    if name == "files":
        lines = t_files()
    elif name in TABLES:
        fn, files = TABLES[name]
        lines = fn(files)
    else:
        raise KeyError(f"no table {name!r} (known: files, {', '.join(TABLES)})")
    out = []
    for i, ln in enumerate(lines):    # a table ends at a blank line: text after it is no row
        out.append(ln)
        if ln.startswith("|") and i + 1 < len(lines) and lines[i + 1] and not lines[i + 1].startswith("|"):
            out.append("")
    return "\n".join(out) + "\n"


# ----------------------------------------------------------------- README
def fill(text):
    """text with every marked table replaced by what the JSON files make."""
    return MARK.sub(lambda m: m.group(1) + render(m.group(2)) + m.group(4), text)


def check(readme=README):
    """Differences between the README's tables and what the JSON files make: a list of
    messages (empty: the same). Every table of TABLES (and 'files') must be in the README."""
    text = Path(readme).read_text()
    found = {m.group(2): m.group(3) for m in MARK.finditer(text)}
    problems = [f"table {n!r} has no markers in {readme}" for n in ["files", *TABLES] if n not in found]
    for name, old in found.items():
        new = render(name)
        if old != new:
            diff = "".join(difflib.unified_diff(old.splitlines(True), new.splitlines(True), "README", "JSON", n=0))
            problems.append(f"table {name!r} differs from the JSON files:\n{diff}")
    return problems


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--check", action="store_true", help="only compare; exit 1 if a table differs")
    ap.add_argument("--readme", default=str(README))
    a = ap.parse_args(argv)
    if a.check:
        problems = check(a.readme)
        for p in problems:
            print(p, file=sys.stderr)
        return 1 if problems else 0
    path = Path(a.readme)
    old = path.read_text()
    new = fill(old)
    if new != old:
        path.write_text(new)
    print(f"{path}: {len(MARK.findall(new))} tables, {'rewritten' if new != old else 'unchanged'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
