"""Per-step LAMMPS timing breakdown of whole runs, side by side.

Sums the "Section | min | avg | max" tables of every run in a LAMMPS log (a deck that
runs in chunks, `run_post yes`, prints one per chunk) and the steps of their "Loop time"
lines, and prints the average time per step of each section for every log, with the
ratio of each log to the first one. Logs with the same label are pooled (their steps
and times summed: repeated runs of one variant, e.g. interleaved A/B runs).

    /usr/bin/python3 bench/timing_breakdown.py before/log.lammps after/log.lammps
    /usr/bin/python3 bench/timing_breakdown.py a1.log b1.log a2.log b2.log --labels A B A B
"""
import argparse
import re
from pathlib import Path

import numpy as np

SECTIONS = ("Pair", "Bond", "Neigh", "Comm", "Output", "Modify", "Other")
LOOP = re.compile(r"^Loop time of ([0-9.eE+-]+) on \d+ procs for (\d+) steps")
ROW = re.compile(r"^(\w+)\s*\|\s*([0-9.eE+-]*)\s*\|\s*([0-9.eE+-]+)\s*\|")


def breakdown(log):
    """(steps, loop seconds, {section: avg seconds summed over the runs}) of one log."""
    steps, loop = 0, 0.0
    total = dict.fromkeys(SECTIONS, 0.0)
    for line in Path(log).read_text().splitlines():
        m = LOOP.match(line)
        if m:
            loop += float(m.group(1))
            steps += int(m.group(2))
            continue
        m = ROW.match(line)
        if m and m.group(1) in total:
            total[m.group(1)] += float(m.group(3))
    return steps, loop, total


def pooled(logs, labels):
    """{label: (steps, loop, sections)} summed over the logs of each label, in label order."""
    out = {}
    for log, label in zip(logs, labels):
        steps, loop, sec = breakdown(log)
        if label in out:
            s0, l0, sec0 = out[label]
            out[label] = (s0 + steps, l0 + loop, {k: sec0[k] + sec[k] for k in SECTIONS})
        else:
            out[label] = (steps, loop, sec)
    return out


def table(logs, labels):
    """The side-by-side text table: us/step per section and loop, ratio to the first label."""
    pool = pooled(logs, labels)
    labels, data = list(pool), list(pool.values())
    head = "| item | " + " | ".join(f"{l} (us/step, %)" for l in labels)
    head += "".join(f" | {l}/{labels[0]}" for l in labels[1:]) + " |"
    lines = [head, "|" + " --- |" * (1 + 2 * len(labels) - 1)]
    rows = [(s, [d[2][s] / max(d[0], 1) for d in data]) for s in SECTIONS]
    rows.append(("Loop", [d[1] / max(d[0], 1) for d in data]))
    for name, per in rows:
        if not any(per):
            continue
        per = np.array(per) * 1e6
        loops = np.array([d[1] / max(d[0], 1) for d in data]) * 1e6
        cells = [f"{v:.1f} ({100 * v / t:.1f} %)" for v, t in zip(per, loops)]
        ratios = [f"{v / per[0]:.3f}" if per[0] else "-" for v in per[1:]]
        lines.append(f"| {name} | " + " | ".join(cells) + "".join(f" | {r}" for r in ratios) + " |")
    lines.append("| steps | " + " | ".join(str(d[0]) for d in data) + " |" * len(labels[1:]) + " |")
    return "\n".join(lines)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("logs", nargs="+", help="LAMMPS log files; the first is the reference")
    ap.add_argument("--labels", nargs="+", help="column labels (default: log paths)")
    a = ap.parse_args(argv)
    if a.labels and len(a.labels) != len(a.logs):
        ap.error("give one label per log")
    print(table(a.logs, a.labels or a.logs))


if __name__ == "__main__":
    main()
