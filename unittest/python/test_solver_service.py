"""tools/solver_service.py with the elastic start's solver (elastic_start_cli.py --serve,
--via, --stop), on a small notched RT specimen.

* A re-solve through the server writes the files the same command writes in its own
  process, byte for byte, and prints the same line; a second call too (the kept files).
* Without a server --via solves in its own process (same files).
* An error in a call is the command line's: exit code 1 and the message, and the server
  goes on serving.
* The server ends on --stop (its socket file removed), and by itself when the process
  that started it (the first ancestor that is not a shell) has gone.
"""
import os
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
from conftest import REPO

from woodspec.lammps_io import read_data

PY = "/usr/bin/python3"
CLI = str(REPO / "tools" / "elastic_start_cli.py")
TOOL = REPO / "tools" / "woodspec_cli.py"
SMALL = ["--length", "0.8", "--width", "0.4", "--notch-depth", "0.1"]
HEAD = "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ENTRIES\n{n}\nITEM: BOX BOUNDS ss ss pp\n0 1\n0 1\n0 1\n"


def crack_dump(path, pairs):
    """A crack dump (fix beam/break's 14 columns) listing the walls ``pairs``."""
    rows = [f"0 0 {a} {b} 1 0 0 0 0 0 0 1 0 0" for a, b in pairs]
    path.write_text(HEAD.format(n=len(rows)) + "ITEM: ENTRIES " + " ".join(f"c{k}" for k in range(14))
                    + "\n" + "\n".join(rows) + "\n")
    return str(path)


def cli(*args, cwd):
    p = subprocess.run([PY, CLI, *map(str, args)], cwd=cwd, capture_output=True, text=True, timeout=300)
    return p.returncode, p.stdout + p.stderr


def files(stem):
    return {k: Path(f"{stem}_{k}.atom").read_bytes() for k in ("ux", "uy", "th", "dx", "dy", "dth")}


def gone(sock, within=20.0):
    t = time.monotonic()
    while Path(sock).exists() and time.monotonic() - t < within:
        time.sleep(0.05)
    return not Path(sock).exists()


@pytest.fixture(scope="module")
def spec(tmp_path_factory):
    d = tmp_path_factory.mktemp("serve")
    subprocess.run([PY, str(TOOL), "rt", *SMALL, "-o", str(d / "s.data")], check=True, capture_output=True)
    b = read_data(d / "s.data")["bonds"]
    mid = len(b) // 2
    crack_dump(d / "one.dump", [b[mid, 2:4]])
    crack_dump(d / "two.dump", [b[mid + 7, 2:4]])
    crack_dump(d / "bad.dump", [(1, 2 + int(b[:, 2:4].max()))])
    return d


def test_served_resolves_are_the_command_lines(spec):
    sock = spec / "a.sock"
    rc, out = cli("s.data", "-o", "u0", "--damp", 10, 10, "--serve", sock, cwd=spec)
    assert rc == 0 and "unit pull solved" in out and sock.exists()
    try:
        for k, dumps in enumerate((["one.dump"], ["one.dump", "two.dump"])):
            rc_s, out_s = cli("--via", sock, "s.data", "-o", f"v{k}", "--damp", 10, 10, "--broken", *dumps,
                              "--walls-off", f"v{k}", cwd=spec)
            rc_p, out_p = cli("s.data", "-o", f"p{k}", "--damp", 10, 10, "--broken", *dumps,
                              "--walls-off", f"p{k}", cwd=spec)
            assert rc_s == rc_p == 0 and f"without {k + 1} broken walls" in out_s
            assert out_s == out_p
            assert files(spec / f"v{k}") == files(spec / f"p{k}")
            assert (spec / f"v{k}_off.lmp").read_text() == (spec / f"p{k}_off.lmp").read_text()
        # the field of the damaged lattice differs from the unit one (a real re-solve)
        assert files(spec / "v0")["ux"] != files(spec / "u0")["ux"]
        # an error is the command line's (exit 1, the message), and the server goes on
        rc_s, out_s = cli("--via", sock, "s.data", "-o", "e", "--broken", "bad.dump", cwd=spec)
        rc_p, out_p = cli("s.data", "-o", "e", "--broken", "bad.dump", cwd=spec)
        assert rc_s == rc_p == 1 and "not bonds of the data file" in out_s and "not bonds of the data file" in out_p
        assert cli("--via", sock, "s.data", "-o", "w", "--damp", 10, 10, cwd=spec)[0] == 0
        assert files(spec / "w") == files(spec / "u0")
    finally:
        cli("--stop", sock, cwd=spec)
    assert gone(sock)


def test_via_without_a_server_solves_here(spec):
    rc, out = cli("--via", spec / "none.sock", "s.data", "-o", "n", "--damp", 10, 10, cwd=spec)
    assert rc == 0 and "unit pull solved" in out
    cli("s.data", "-o", "n_ref", "--damp", 10, 10, cwd=spec)
    assert files(spec / "n") == files(spec / "n_ref")


def test_server_ends_with_the_process_that_started_it(spec):
    """A parent that runs the serving command, then lives 2 s: the server is found while
    it lives and gone within a few poll periods after."""
    sock = spec / "b.sock"
    parent = subprocess.Popen([PY, "-c", (
        "import subprocess, sys, time; "
        f"subprocess.run([{PY!r}, {CLI!r}, 's.data', '-o', 'b', '--serve', {str(sock)!r}], check=True, "
        "stdout=subprocess.DEVNULL); time.sleep(2.0)")], cwd=spec)
    try:
        t = time.monotonic()
        while not sock.exists() and time.monotonic() - t < 60:
            time.sleep(0.05)
        assert sock.exists()
        assert parent.poll() is None
        parent.wait(timeout=60)
        assert gone(sock)
    finally:
        if parent.poll() is None:
            parent.kill()
        cli("--stop", sock, cwd=spec)
