#!/usr/bin/python3
"""Run a deck whose specimen has to be made first.

The tension and nail decks (common/prepare.lmp) stop before read_data when their folder
lacks the specimen or the out/ folder, with one line per missing thing:
"WOODBEAM: ERROR: no ... in this folder; make it with: COMMAND". run() runs a deck, and
if it stopped so, runs those commands in the deck's folder and the deck once more. The
deck stays the one place that names its specimen and the woodspec options that make it.

usage: prepare.py SCREEN_FILE   runs the commands a deck's screen output names (exit 1:
                                none named; scripts/run_main.sh)
"""
import re
import subprocess
import sys

MAKE = re.compile(r"^WOODBEAM: ERROR: no .* in this folder; make it with: (.+)$", re.M)


def commands(text):
    """The commands a deck's output asks for, in its order."""
    return [c.strip() for c in MAKE.findall(text)]


def make(text, cwd="."):
    """Run the commands text names in cwd (stop at the first that fails); whether any."""
    cmds = commands(text)
    for c in cmds:
        p = subprocess.run(["bash", "-c", c], cwd=cwd, capture_output=True, text=True, stdin=subprocess.DEVNULL)
        if p.returncode != 0:
            raise RuntimeError(f"preparing the deck in {cwd}: `{c}` failed:\n{p.stdout}{p.stderr}")
    return bool(cmds)


def run(cmd, cwd, **kw):
    """subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, **kw), once more after
    making what the first run named as missing."""
    kw = dict(capture_output=True, text=True, stdin=subprocess.DEVNULL) | kw
    p = subprocess.run(cmd, cwd=cwd, **kw)
    if p.returncode != 0 and make((p.stdout or "") + (p.stderr or ""), cwd):
        p = subprocess.run(cmd, cwd=cwd, **kw)
    return p


def ensure(cmd, cwd, **kw):
    """Make what the deck of the lmp command cmd names as missing, without running it
    (-var prepare_only yes: the deck stops after its checks); the last check run. A deck
    that fails for another reason is left to the caller's run, which reports it."""
    cmd = list(cmd)
    if "-screen" in cmd:                # the checks' lines are read from the screen
        i = cmd.index("-screen")
        del cmd[i:i + 2]
    return run([*cmd, "-var", "prepare_only", "yes"], cwd, **kw)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    with open(sys.argv[1]) as f:
        sys.exit(0 if make(f.read()) else 1)
