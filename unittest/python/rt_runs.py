"""The RT example (examples/rt_tension) run by a given ``lmp`` in a scratch copy, and
what two such runs are compared by: the broken walls and the peak load."""
import subprocess

import numpy as np

from conftest import copy_examples, prepare

SMALL = "--length 0.8 --width 0.4 --notch-depth 0.1"


def start_rt(lmp, tmp, small=False, var=None, head=""):
    """Start the RT deck unchanged (``small``: on the suite's small specimen, after the
    input lines ``head``; ``var``: -var NAME VALUE pairs) in tmp/examples with ``lmp``;
    returns (process, run dir) for ``finish_rt``, so that several runs go side by side."""
    d = copy_examples(tmp, ["rt_tension"], specimens=not small) / "rt_tension"
    deck = "in.rt_tension"
    if small:
        (d / "in.small").write_text(head + f'variable spec index rt_small\nvariable tool_args index "{SMALL}"\n'
                                    "variable dump_every index 4000\ninclude in.rt_tension\n")
        deck = "in.small"
    args = [a for k, v in (var or {}).items() for a in ("-var", str(k), str(v))]
    prepare.ensure([str(lmp), "-in", deck, "-log", "none", *args], d)
    proc = subprocess.Popen([str(lmp), "-in", deck, "-log", "log.lammps", *args], cwd=d, stdout=subprocess.PIPE,
                            stderr=subprocess.STDOUT, text=True, stdin=subprocess.DEVNULL)
    return proc, d


def finish_rt(run, timeout=1500):
    """{"peak": the load maximum (nN, CSV), "broken": {(atom, atom, mechanism)},
    "step": {(atom, atom): step of its break}} of a run started by ``start_rt``."""
    proc, d = run
    out, _ = proc.communicate(timeout=timeout)
    assert proc.returncode == 0, out[-4000:]
    assert not [l for l in out.splitlines() if l.startswith("ERROR")], out[-4000:]
    csv = next((d / "out").glob("*_load_displacement.csv"))
    peak = float(np.genfromtxt(csv, delimiter=",", names=True)["load_nN"].max())
    rows = [l.split() for l in (d / "out" / "cracks.final.dump").read_text().splitlines()]
    rows = [r for r in rows if len(r) == 14 and r[0].isdigit()]
    return {"peak": peak, "broken": {(int(r[2]), int(r[3]), int(r[4])) for r in rows},
            "step": {(int(r[2]), int(r[3])): int(r[0]) for r in rows}, "text": out}


def differences(a, b):
    """What differs between two RT results: walls broken in one only, the relative
    peak difference, the largest difference of a break step."""
    common = set(a["step"]) & set(b["step"])
    return {"only_a": sorted(a["broken"] - b["broken"]), "only_b": sorted(b["broken"] - a["broken"]),
            "peak_rel": abs(a["peak"] - b["peak"]) / abs(a["peak"]),
            "step_max": max((abs(a["step"][k] - b["step"][k]) for k in common), default=0)}
