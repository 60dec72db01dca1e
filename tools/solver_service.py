"""A command-line tool kept alive between the calls of one LAMMPS run (standard library only).

A deck calls a Python tool several times (the elastic start solves a specimen, then
re-solves it after each break); each call pays for starting Python, importing numpy and
scipy and reading the specimen again. ``serve_in_background`` keeps the first call's
process: it forks a server that answers the next calls, made through
``forward(socket, argv)`` by a process that imports nothing heavy, by running the same
``handler(argv)`` the command line runs (same code, same results) with what it keeps
from call to call (e.g. the parsed data file).

The server lives in the run's folder (a Unix socket file) and exits on ``stop``, when the
process that started the tool (LAMMPS, the first ancestor that is not a shell) has gone,
or after ``IDLE_S`` seconds without a call; its standard streams are detached, so it never
holds the caller's output pipe open. A call that finds no server (never started, or gone)
returns None: the caller then runs the handler in its own process.
"""
import io
import json
import os
import socket
import struct
import sys
import time
import traceback
from contextlib import redirect_stderr, redirect_stdout

IDLE_S = 900.0          # a server without calls for this long exits
POLL_S = 0.5            # how often the server checks that its run is alive
SHELLS = {"sh", "dash", "bash", "zsh", "ksh", "busybox"}


def _send(conn, obj):
    data = json.dumps(obj).encode()
    conn.sendall(struct.pack("!Q", len(data)) + data)


def _recv(conn):
    head = b""
    while len(head) < 8:
        part = conn.recv(8 - len(head))
        if not part:
            raise ConnectionError("closed")
        head += part
    n = struct.unpack("!Q", head)[0]
    buf = bytearray()
    while len(buf) < n:
        part = conn.recv(min(1 << 20, n - len(buf)))
        if not part:
            raise ConnectionError("closed")
        buf += part
    return json.loads(buf.decode())


def _proc_stat(pid):
    """(command name, parent pid) of a process from /proc, or None."""
    try:
        with open(f"/proc/{pid}/stat") as fh:
            s = fh.read()
    except OSError:
        return None
    name = s[s.index("(") + 1:s.rindex(")")]
    return name, int(s[s.rindex(")") + 2:].split()[1])


def run_owner():
    """The pid of the process whose run this tool serves: the first ancestor that is not a
    shell (LAMMPS' shell command runs the tool through /bin/sh), or None without /proc."""
    pid = os.getppid()
    for _ in range(8):
        st = _proc_stat(pid)
        if st is None:
            return None
        if st[0] not in SHELLS or st[1] <= 1:
            return pid
        pid = st[1]
    return pid


def _alive(pid):
    if pid is None:
        return True
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    st = _proc_stat(pid)
    return st is None or not st[0].startswith("<defunct")


def _connect(path):
    s = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
    try:
        s.connect(path)
    except OSError:
        s.close()
        return None
    return s


def forward(path, argv):
    """Run ``argv`` in the server at ``path``; its printed text goes to this process's
    stdout. Returns the handler's exit code, or None if there is no server there."""
    s = _connect(path)
    if s is None:
        return None
    try:
        with s:
            _send(s, {"argv": list(argv)})
            reply = _recv(s)
    except (OSError, ConnectionError, ValueError):
        return None                     # the server went away mid-call: run it here
    sys.stdout.write(reply["out"])
    sys.stdout.flush()
    return int(reply["rc"])


def stop(path):
    """Ask the server at ``path`` to exit; False if there is none."""
    s = _connect(path)
    if s is None:
        return False
    with s:
        try:
            _send(s, {"stop": True})
            _recv(s)
        except (OSError, ConnectionError, ValueError):
            pass
    return True


def _listen(path):
    """A listening socket at ``path`` (a stale file of a dead server is replaced), or None."""
    if os.path.exists(path):
        if _connect(path) is not None:
            return None                 # a live server of another run: leave it alone
        os.unlink(path)
    s = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
    try:
        s.bind(path)
    except OSError:                     # e.g. a path longer than the socket limit
        s.close()
        return None
    s.listen(4)
    return s


def _answer(conn, handler):
    """One call: True to go on serving, False on stop."""
    with conn:
        req = _recv(conn)
        if req.get("stop"):
            _send(conn, {"rc": 0, "out": ""})
            return False
        out = io.StringIO()
        with redirect_stdout(out), redirect_stderr(out):
            try:
                rc = handler(req["argv"])
            except SystemExit as e:         # argparse errors, sys.exit in the handler
                rc = e.code if isinstance(e.code, int) else 1
            except Exception:               # as an uncaught error of the command line would
                traceback.print_exc()
                rc = 1
        _send(conn, {"rc": int(rc or 0), "out": out.getvalue()})
        return True


def _serve(listener, path, handler, owner):
    last = time.monotonic()
    listener.settimeout(POLL_S)
    try:
        while _alive(owner) and time.monotonic() - last < IDLE_S:
            try:
                conn, _ = listener.accept()
            except socket.timeout:
                continue
            conn.settimeout(None)
            try:
                if not _answer(conn, handler):
                    break
            except (OSError, ConnectionError, ValueError):
                pass                        # a caller that went away
            last = time.monotonic()
    finally:
        listener.close()
        try:
            os.unlink(path)
        except OSError:
            pass


def serve_in_background(path, handler):
    """Fork a server at ``path`` that answers ``forward`` calls with ``handler(argv)`` (the
    exit code; what it prints is sent back); this process returns at once (True), or
    False if no server could be started (a caller then finds none and runs the handler
    itself)."""
    owner = run_owner()
    listener = _listen(path)
    if listener is None:
        return False
    sys.stdout.flush()
    sys.stderr.flush()
    pid = os.fork()
    if pid > 0:                             # the tool's own process: on to its exit
        listener.close()
        os.waitpid(pid, 0)                  # the intermediate child, gone at once
        return True
    try:                                    # the server: no terminal, no inherited files
        os.setsid()
        null = os.open(os.devnull, os.O_RDWR)
        for fd in (0, 1, 2):
            os.dup2(null, fd)
        keep = listener.fileno()
        os.closerange(3, keep)              # e.g. LAMMPS' log and MPI's descriptors
        os.closerange(keep + 1, 1 << 16)
        if os.fork() > 0:                   # a grandchild: not a child of the tool
            os._exit(0)
        _serve(listener, path, handler, owner)
    finally:
        os._exit(0)
