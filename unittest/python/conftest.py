"""Shared fixtures for the WOODBEAM pytest suite.

The suite drives the WOODBEAM-enabled ``lmp`` (path in $WOODBEAM_LMP, written by the
top-level CMake into build/woodbeam-env.sh) either as a subprocess (``run_lmp``,
also under mpirun) or through the LAMMPS Python module (``lammps_py``).
"""
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "tools"))
sys.path.insert(0, str(REPO / "examples" / "common"))
import prepare  # noqa: E402  (runs a deck, making its specimen first if it names one missing)


def _env_from_build():
    env_sh = Path(os.environ.get("WOODBEAM_BUILD", REPO / "build")) / "woodbeam-env.sh"
    if not env_sh.exists():
        return
    for line in env_sh.read_text().splitlines():
        m = re.match(r"export (\w+)=(.*)$", line)
        if m and m.group(1) not in os.environ:
            val = m.group(2).replace("${PYTHONPATH:+:$PYTHONPATH}", "").replace(":$PATH", "")
            os.environ[m.group(1)] = val
    pp = os.environ.get("PYTHONPATH", "")
    for p in pp.split(":"):
        if p and p not in sys.path:
            sys.path.insert(0, p)


_env_from_build()
LMP = os.environ.get("WOODBEAM_LMP", shutil.which("lmp") or "lmp")
MPIRUN = shutil.which("mpirun")


def lmp_help(lmp=LMP):
    """What ``lmp -h`` lists: {"packages": [...], "bond": [...], "fix": [...], "dump": [...], ...}."""
    out = subprocess.run([str(lmp), "-h"], capture_output=True, text=True, check=True,
                         stdin=subprocess.DEVNULL).stdout
    listed = {"packages": out.split("Installed packages:")[1].split("\n\n")[1].split()}
    for m in re.finditer(r"^\* (\w+) styles:?\s*\n(.*?)(?=^\* |\Z)", out, re.M | re.S):
        listed[m.group(1).lower()] = m.group(2).split()
    return listed


def cache_owner(lmp=LMP):
    """The checkout whose WOODBEAM sources the cached LAMMPS build holds (the cache is
    shared by every checkout on the machine; cmake/claim_cache.sh), or None."""
    f = Path(shutil.which(lmp) or lmp).resolve().parent / "woodbeam-checkout.txt"
    return Path(f.read_text()).resolve() if f.is_file() else None


def pytest_sessionstart(session):
    owner = cache_owner()
    if owner is not None and owner != REPO:
        pytest.exit(f"WOODBEAM: {LMP} was last built for the checkout {owner}, not for {REPO}: "
                    f"run 'cmake --build {REPO / 'build'}' (or scripts/build.sh) first", returncode=2)
MPI_ENV = {"OMPI_ALLOW_RUN_AS_ROOT": "1", "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM": "1",
           "OMPI_MCA_rmaps_base_oversubscribe": "1", "OMPI_MCA_btl_vader_single_copy_mechanism": "none"}


def copy_examples(tmp, folders, specimens=False):
    """Scratch copy of examples/common and the input decks of ``folders`` (``specimens``:
    and their shipped specimens) under tmp/examples, with tools/ linked beside it (the
    decks call ../../tools); no out/ folders (prepare.run makes them)."""
    dst = Path(tmp) / "examples"
    dst.mkdir()
    shutil.copytree(REPO / "examples" / "common", dst / "common",
                    ignore=shutil.ignore_patterns("__pycache__", "out"))
    for f in folders:
        (dst / f).mkdir()
        for p in (REPO / "examples" / f).glob("in.*"):
            shutil.copy(p, dst / f / p.name)
        for p in (REPO / "examples" / f).glob("*_default.*") if specimens else ():   # the shipped ones
            if p.suffix in (".data", ".json", ".vars"):
                shutil.copy(p, dst / f / p.name)
    os.symlink(REPO / "tools", Path(tmp) / "tools")
    return dst


class LmpResult:
    def __init__(self, proc, cwd):
        self.returncode = proc.returncode
        self.stdout = proc.stdout
        self.stderr = proc.stderr
        self.cwd = Path(cwd)

    @property
    def text(self):
        return self.stdout + self.stderr

    def errors(self):
        return [l for l in self.text.splitlines() if l.startswith("ERROR")]

    def thermo(self):
        """Last thermo block of the log as {column: [values]}."""
        blocks, cur, cols = [], None, None
        for line in self.stdout.splitlines():
            if line.strip().startswith("Step ") or line.strip().startswith("Step\t"):
                cols = line.split()
                cur = {c: [] for c in cols}
                blocks.append(cur)
                continue
            if cur is not None:
                # under mpirun a WARNING of another rank can land inside the block;
                # LAMMPS 4Jul2026 adds a second line to many warnings (a URL)
                if line.startswith("WARNING") or line.startswith("For more information see"):
                    continue
                parts = line.split()
                if len(parts) == len(cols):
                    try:
                        vals = [float(p) for p in parts]
                    except ValueError:
                        cur = None
                        continue
                    for c, v in zip(cols, vals):
                        cur[c].append(v)
                else:
                    cur = None
        return blocks[-1] if blocks else {}


def run_lmp(script, cwd, np=1, args=(), timeout=600, check=True, var=None):
    """Run ``lmp`` on the input text ``script`` in directory ``cwd`` (a deck that names its
    specimen missing gets it made and runs again: examples/common/prepare.py)."""
    cwd = Path(cwd)
    (cwd / "in.test").write_text(script)
    cmd = [LMP, "-in", "in.test", "-log", "log.lammps"] + list(args)
    for k, v in (var or {}).items():
        cmd += ["-var", str(k), str(v)]
    env = dict(os.environ)
    if np > 1:
        env.update(MPI_ENV)
        cmd = [MPIRUN, "-np", str(np), "--oversubscribe"] + cmd
    proc = prepare.run(cmd, cwd, timeout=timeout, env=env)
    res = LmpResult(proc, cwd)
    if check and proc.returncode != 0:
        raise AssertionError(f"lmp failed (rc={proc.returncode}):\n{res.text[-4000:]}")
    return res


@pytest.fixture
def lmp(tmp_path):
    """``lmp(script, np=1, ...)`` runs LAMMPS in a fresh temporary directory."""
    def _run(script, **kw):
        return run_lmp(script, tmp_path, **kw)
    _run.dir = tmp_path
    return _run


@pytest.fixture
def lammps_py():
    """Factory for in-process LAMMPS instances (Python module), closed at teardown."""
    from lammps import lammps
    made = []

    def _make(cmdargs=("-log", "none", "-screen", "none", "-nocite")):
        L = lammps(cmdargs=list(cmdargs))
        made.append(L)
        return L
    yield _make
    for L in made:
        L.close()
