"""The record of one validation run and the cost of a report's runs.

Every run of examples/validate.py writes ``run_info.json`` into its run directory: the
command, the commit of the checkout it ran from (and whether its decks, tools or sources
differed from that commit), its own wall time and CPU time (user + system of LAMMPS and
of the helper processes it waited for), the start time and the nice level. A report
assembled with --reuse from runs of several sessions adds these records up (``cost``), so
it says what the whole validation cost and at which commits its runs were made.
"""
import json
import os
import subprocess
import time
from collections import Counter
from pathlib import Path

INFO = "run_info.json"
# the parts of the checkout that decide a run's result (git pathspecs; the report scripts
# examples/*.py do not, the decks and their scripts are in examples' subfolders)
RUN_PATHS = ("examples", "tools", "src", "cmake", ":(exclude,glob)examples/*.py")


def git(repo, *args):
    return subprocess.run(["git", "-C", str(repo), *args], capture_output=True, text=True,
                          check=True).stdout.strip()


def checkout_commit(repo):
    """'<short hash>' of repo's HEAD, '+dirty' appended when RUN_PATHS differ from it."""
    try:
        head = git(repo, "rev-parse", "--short", "HEAD")
        dirty = git(repo, "status", "--porcelain", "--untracked-files=no", "--", *RUN_PATHS)
    except (OSError, subprocess.CalledProcessError):
        return "unknown"
    return head + ("+dirty" if dirty else "")


def decks_commit(repo, commit):
    """The last commit up to ``commit`` that changed RUN_PATHS (runs at two commits with the
    same decks commit ran the same decks, tools and sources); ``commit`` itself when repo
    does not know it or it was dirty."""
    if commit.endswith("+dirty") or commit == "unknown":
        return commit
    try:
        return git(repo, "log", "-1", "--format=%h", commit, "--", *RUN_PATHS) or commit
    except (OSError, subprocess.CalledProcessError):
        return commit


def timed_call(cmd, cwd, out):
    """Run cmd (stdin closed, stdout and stderr to the file out): (exit code, wall s, CPU s)."""
    t0 = time.monotonic()
    p = subprocess.Popen(cmd, cwd=cwd, stdout=out, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL)
    _, status, usage = os.wait4(p.pid, 0)
    p.returncode = os.waitstatus_to_exitcode(status)
    return p.returncode, time.monotonic() - t0, usage.ru_utime + usage.ru_stime


def write(run_dir, cmd, commit, rc, wall_s, cpu_s):
    """The run's record (run_dir/INFO)."""
    info = dict(command=[str(c) for c in cmd], commit=commit, exit_code=rc, wall_s=round(wall_s, 2),
                cpu_s=round(cpu_s, 2), finished_utc=time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
                nice=os.nice(0))
    (Path(run_dir) / INFO).write_text(json.dumps(info, indent=1) + "\n")
    return info


def read(run_dir):
    """The record of a run directory, None if it has none."""
    f = Path(run_dir) / INFO
    return json.loads(f.read_text()) if f.is_file() else None


def cost(run_dirs, repo=None):
    """The summed records of run_dirs (each counted once): dict(n, unrecorded, wall_s, cpu_s,
    commits = Counter of the commits, decks = Counter of their decks_commit in repo, or None
    without repo)."""
    infos = [read(d) for d in dict.fromkeys(Path(d) for d in run_dirs)]
    have = [i for i in infos if i]
    commits = Counter(i["commit"] for i in have)
    decks = None
    if repo is not None:
        of = {c: decks_commit(repo, c) for c in commits}
        decks = Counter(of[i["commit"]] for i in have)
    return dict(n=len(infos), unrecorded=len(infos) - len(have), wall_s=sum(i["wall_s"] for i in have),
                cpu_s=sum(i["cpu_s"] for i in have), commits=commits, decks=decks)


def hours(s):
    return f"{s / 3600:.2f} h"


def cost_text(c):
    """The report's sentence on what its runs cost (c = cost(...))."""
    at = ", ".join(f"{n} at {k}" for k, n in c["commits"].most_common())
    txt = (f"The {c['n']} runs behind this report took {hours(c['cpu_s'])} CPU and {hours(c['wall_s'])} wall "
           f"in total (the sum of each run's own times, `{INFO}` in its run directory; runs two at a time at low "
           f"priority on a shared machine, so the wall times are upper bounds)")
    txt += f"; commits: {at}" if at else ""
    if c.get("decks") and at:
        txt += ("; their decks, tools and sources (the last commit that changed them): "
                + ", ".join(f"{n} runs at {k}" for k, n in c["decks"].most_common()))
    if c["unrecorded"]:
        txt += f"; {c['unrecorded']} runs have no record (made before validate.py kept one) and are not in the sums"
    return txt + "."
