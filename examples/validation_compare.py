#!/usr/bin/python3
"""Two validation reports of examples/validate.py side by side, old against new.

usage: examples/validation_compare.py OLD.md NEW.md [--old-name NAME] [--new-name NAME] [--out FILE]

Reads the per-seed lines of each report (validate.seed_line: RT, TR, RT45 at the default
and the paper size, with the rings turned), the p1 sweep table, the moduli table and the
nail line, and writes markdown: for each specimen and measure the seed mean and sample
standard deviation of both reports, their difference and whether it lies within the
seeds' spread (|new - old| <= the larger of the two standard deviations), the seeds'
peaks, counts and crack angles old -> new, the RT45
sequence of the crack from the notch per seed (validate.zigzag_verdict), the sweep and the
moduli old against new. One lattice per report (the paper lattice's single report).
"""
import argparse
import re
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
import validate  # noqa: E402

# (heading of the report's section, prefix of its per-seed line) -> specimen
SPECIMENS = {("RT", "Per seed: "): "RT", ("TR", "Per seed: "): "TR", ("RT45", "Per seed: "): "RT45",
             ("RT45 at the paper size", "Per seed: "): "RT45, paper size",
             ("RT45 with the rings turned", "Per seed (default size): "): "RT45, rings turned",
             ("RT45 with the rings turned", "Paper size: "): "RT45, paper size, rings turned"}
SEED = re.compile(
    r"seed (?P<seed>\d+): peak (?P<peak_MPa>\S+) MPa \(held/pulled end on the rise (?P<balance>\S+)\), "
    r"(?P<n_rupture>\d+) ruptures, (?P<n_peel>\d+) peels, angle to load (?P<angle_load_deg>\S+)°, "
    r"to rings (?P<angle_ring_deg>\S+)°, tortuosity (?P<tortuosity>\S+), final/peak load \S+, "
    r"main-crack growth phases radial / along rings [^;]*; crack from the notch (?P<n_notch>\d+) walls, "
    r"phases (?P<phases>[^;]*?); first 10 %")
# measure -> (column label, format)
MEASURES = dict(peak_MPa=("peak stress (MPa)", "{:.3f}"), n_rupture=("ruptures", "{:.0f}"),
                n_peel=("peels", "{:.0f}"), peel_share=("peel share", "{:.2f}"),
                angle_load_deg=("crack angle to load (°)", "{:.0f}"),
                angle_ring_deg=("crack angle to rings (°)", "{:.0f}"), tortuosity=("tortuosity", "{:.2f}"))


def phases(text):
    """'0.38 / 0.21, 0.92 / 0.00, ...' -> [dict(radial, along_rings)] ([] for 'too few walls')."""
    pairs = re.findall(r"(\S+) / (\S+?)(?:,|$)", text.strip())
    return [dict(radial=float(a), along_rings=float(b)) for a, b in pairs]


def seed_results(line):
    """{seed: result} of one per-seed line of a report."""
    out = {}
    for m in SEED.finditer(line):
        r = {k: float("nan" if v == validate.NA else v) for k, v in m.groupdict().items()
             if k not in ("seed", "phases")}
        r["peel_share"] = r["n_peel"] / max(r["n_rupture"] + r["n_peel"], 1)
        r["phases_notch"] = phases(m["phases"])
        out[int(m["seed"])] = r
    return out


def read_report(text):
    """dict(specimens = {specimen: {seed: result}}, sweep = {(p1, p2): [cells]}, pick, moduli
    = {(lattice, method): [cells]}, nail = {seed: (t share %, walls outside)})."""
    rep = dict(specimens={}, sweep={}, pick=None, moduli={}, nail={})
    heading = ""
    for line in text.splitlines():
        if line.startswith("#"):
            heading = line.lstrip("#").strip()
        for (head, prefix), name in SPECIMENS.items():
            if line.startswith(prefix) and re.match(re.escape(head) + r"($| \()", heading):
                rep["specimens"][name] = seed_results(line)
        cells = validate.row_cells(line) if line.startswith("| ") else []
        if len(cells) == 9 and re.fullmatch(r"[\d.]+", cells[0].strip("*")):
            rep["sweep"][tuple(float(c.strip("*")) for c in cells[:2])] = [c.strip("*") for c in cells[2:]]
        if len(cells) == 7 and cells[1].startswith(("LAMMPS", "beamref", "laminate", "woodcal")):
            rep["moduli"][tuple(cells[:2])] = cells[2:6]
        if line.startswith("All seeds, share of the broken walls outside the contact zone"):
            rep["nail"] = {int(s): (int(t), int(n)) for s, t, n in re.findall(r"seed (\d+) (\d+) % of (\d+)", line)}
        pick = re.search(r"the rule picks p1 = (\S+) MPa", line)
        if pick:
            rep["pick"] = float(pick[1])
    return rep


def mean_sd(rs, k):
    v = np.array([r[k] for r in rs.values()], float)
    return v.mean(), (v.std(ddof=1) if len(v) > 1 else np.nan)


def shift_verdict(old, new, sds):
    """Whether new - old lies within the seed spread (the larger standard deviation)."""
    if old == new:
        return "yes (the same)"
    sds = [x for x in sds if not np.isnan(x)]
    if not sds:
        return "one seed: no spread"
    return "yes" if abs(new - old) <= max(sds) else f"no ({abs(new - old) / max(sds):.1f} sd)"


def means_table(old, new, names):
    """Markdown rows: per specimen and measure, old and new seed mean ± sd and the verdict."""
    L = [f"| specimen | measure | {names[0]} | {names[1]} | new - old | within the seed spread? |",
         "|---|---|---|---|---|---|"]
    for spec in (s for s in dict.fromkeys(SPECIMENS.values()) if s in old and s in new):
        seeds = [s for s in old[spec] if s in new[spec]]          # the same seeds on both sides
        o, n = ({s: rep[spec][s] for s in seeds} for rep in (old, new))
        for k, (label, f) in MEASURES.items():
            (mo, so), (mn, sn) = mean_sd(o, k), mean_sd(n, k)
            ok = shift_verdict(mo, mn, [so, sn])
            cell = lambda m, s, n: f"{f.format(m)} ± {f.format(s)} ({n})"
            L.append(f"| {spec} | {label} | {cell(mo, so, len(seeds))} | {cell(mn, sn, len(seeds))} | "
                     f"{f.format(mn - mo)} | {ok} |")
    return L


def per_seed_table(old, new, names):
    """Markdown rows: per specimen and seed, old -> new of the peak, the counts and the angle."""
    keys = ("peak_MPa", "n_rupture", "n_peel", "angle_ring_deg")
    L = ["| specimen | seed | " + " | ".join(f"{MEASURES[k][0]}, {names[0]} → {names[1]}" for k in keys) + " |",
         "|---|---|" + "---|" * len(keys)]
    for spec in (s for s in dict.fromkeys(SPECIMENS.values()) if s in old and s in new):
        for seed in (s for s in old[spec] if s in new[spec]):
            o, n = old[spec][seed], new[spec][seed]
            cells = [(MEASURES[k][1].format(o[k]), MEASURES[k][1].format(n[k])) for k in keys]
            L.append(f"| {spec} | {seed} | " + " | ".join(a if a == b else f"{a} → {b}" for a, b in cells) + " |")
    return L


def sequence_table(old, new, names):
    """Markdown rows: the RT45 sequence of the crack from the notch per specimen and seed."""
    L = [f"| specimen | seed | {names[0]}: early; middle; late (radial / along the rings) | {names[0]}: sequence | "
         f"{names[1]}: early; middle; late | {names[1]}: sequence |", "|---|---|---|---|---|---|"]
    for spec in (s for s in dict.fromkeys(SPECIMENS.values()) if s.startswith("RT45") and s in old and s in new):
        for seed in dict.fromkeys([*old[spec], *new[spec]]):
            cells = []
            for rep in (old, new):
                r = rep[spec].get(seed)
                ph = "; ".join(f"{p['radial']:.2f} / {p['along_rings']:.2f}" for p in r["phases_notch"]) if r else None
                cells += ["not run", ""] if r is None else [ph or "too few walls", validate.zigzag_verdict({seed: r})]
            L.append(f"| {spec} | {seed} | " + " | ".join(cells) + " |")
    return L


def keyed_table(old, new, names, head):
    """Markdown rows of two {key: [cells]} tables, old cell -> new cell, for their common keys."""
    L = [f"| {head[0]} | " + " | ".join(head[1:]) + " |", "|---|" + "---|" * (len(head) - 1)]
    for key in (k for k in old if k in new):
        label = " ".join(f"{x:g}" if isinstance(x, float) else x for x in key)
        L.append(f"| {label} | " + " | ".join(f"{a} → {b}" if a != b else a for a, b in zip(old[key], new[key])) + " |")
    return L


def compare(old, new, names):
    """The markdown lines of the comparison of two read_report results."""
    o, n = old["specimens"], new["specimens"]
    L = [f"Seed means ± sample standard deviations (runs in brackets), {names[0]} against {names[1]}, over the",
         "seeds both reports have; a difference counts as within the seed spread when it is at most the",
         "larger of the two standard deviations (with three seeds the spread itself is uncertain by about ±50 %).", "",
         *means_table(o, n, names), "", "### Per seed (old → new where they differ)", "",
         *per_seed_table(o, n, names), "", "### The RT45 sequence of the crack from the notch, per seed", "",
         *sequence_table(o, n, names), ""]
    if old["sweep"] and new["sweep"]:
        L += ["### The p1 sweep (old → new)", "",
              *keyed_table(old["sweep"], new["sweep"], names,
                           ["p1 (MPa), p2", "seeds", "RT peel share", "RT angle to rings (°)", "TR peel share",
                            "TR main-crack peel share", "TR angle to load (°)", "TR tortuosity"]), "",
              f"The calibration rule picks p1 = {old['pick']:g} MPa ({names[0]}) and {new['pick']:g} MPa ({names[1]})."
              if old["pick"] and new["pick"] else "The calibration rule's pick: see the reports.", ""]
    if old["moduli"] and new["moduli"]:
        L += ["### Moduli (old → new)", "",
              *keyed_table(old["moduli"], new["moduli"], names, ["lattice, method", "E_R", "E_T", "G_RT", "nu_RT"]), ""]
    if old["nail"] and new["nail"]:
        L += ["### Nail: share of the walls outside the contact zone within 45° of T (walls outside)", "",
              "| seed | " + " | ".join(names) + " |", "|---|---|---|",
              *(f"| {s} | {old['nail'][s][0]} % ({old['nail'][s][1]}) | {new['nail'][s][0]} % ({new['nail'][s][1]}) |"
                for s in old["nail"] if s in new["nail"]), ""]
    return L


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("old", type=Path)
    ap.add_argument("new", type=Path)
    ap.add_argument("--old-name", default="old")
    ap.add_argument("--new-name", default="new")
    ap.add_argument("--out", type=Path)
    a = ap.parse_args(argv)
    lines = compare(read_report(a.old.read_text()), read_report(a.new.read_text()), (a.old_name, a.new_name))
    text = "\n".join(lines) + "\n"
    if a.out:
        a.out.write_text(text)
    else:
        sys.stdout.write(text)


if __name__ == "__main__":
    sys.exit(main())
