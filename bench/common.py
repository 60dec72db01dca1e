#!/usr/bin/python3
"""Shared helpers of the WOODBEAM benchmarks (bench_scaling, bench_mpi, bench_skip).

- specimen(): generate (and cache) a specimen with tools/woodspec_cli.py
- scene_deck(): the fracture scene of the examples (examples/common/tension.lmp,
  included, with variables and an include file of the variant: parts left out or
  added, pair_style zero, per-beam dumps, balancing ...)
- run_lmp(): run build/lmp (optionally under mpirun and /usr/bin/time -v) and parse
  'Loop time', the 'MPI task timing breakdown', the memory line, neighbor-list info
  and the max RSS
- alternate(): run several variants A/B/C/A/B/C ... and keep best and median
  (the machine is shared and noisy: only ratios measured side by side are results);
  quiet=True waits before each run until no other process uses more than 1/4 core
"""
import hashlib
import json
import math
import os
import platform
import re
import shutil
import statistics
import subprocess
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
BENCH = REPO / "bench"
RESULTS = BENCH / "results"
WORK = Path(os.environ.get("WOODBEAM_BENCH_WORK", str(BENCH / "work")))
TOOL = REPO / "tools" / "woodspec_cli.py"
TENSION = REPO / "examples" / "common" / "tension.lmp"   # the scene of every benchmark
PY = "/usr/bin/python3"

NODES_PER_MM2 = 2508.0      # default lattice (cell size 30 um, h/l 1.5, theta 12 deg)


_SNAP = {}


def prepare_deck(cmd, deck_dir, **kw):
    """Make the specimen and out/ folder the deck of the lmp command cmd needs in deck_dir
    (examples/common/prepare.py), outside a timed run; a tree of a revision before the
    decks named them (no common/prepare.lmp) makes its own in the run."""
    deck_dir = Path(deck_dir)
    if not (deck_dir.parent / "common" / "prepare.lmp").is_file():
        return
    import sys
    sys.path.insert(0, str(REPO / "examples" / "common"))
    import prepare
    prepare.ensure(cmd, deck_dir, **kw)


def find_lmp():
    """The LAMMPS binary, copied with its liblammps.so.0 into WORK/bin-<sha> (once per
    process): the shared build cache may be relinked by someone else in the middle of a
    benchmark, and A/B runs must use the same binary. WOODBEAM_BENCH_SNAPSHOT=0: no copy."""
    if "lmp" in _SNAP:
        return _SNAP["lmp"]
    lmp = locate_lmp()
    _SNAP["lmp"], _SNAP["orig"] = lmp, lmp
    try:
        real = Path(shutil.which(lmp) or lmp).resolve()
        lib = real.parent / "liblammps.so.0"
        if os.environ.get("WOODBEAM_BENCH_SNAPSHOT", "1") != "0" and lib.exists():
            import hashlib
            h = hashlib.sha256(lib.read_bytes()).hexdigest()[:12]
            d = WORK / f"bin-{h}"
            if not (d / "lmp").exists():
                d.mkdir(parents=True, exist_ok=True)
                shutil.copy2(lib.resolve(), d / "liblammps.so.0.tmp")
                os.replace(d / "liblammps.so.0.tmp", d / "liblammps.so.0")
                shutil.copy2(real, d / "lmp.tmp")
                os.replace(d / "lmp.tmp", d / "lmp")
            _SNAP.update(lmp=str(d / "lmp"), libdir=str(d), liblammps_sha=h)
    except OSError as e:
        log(f"no snapshot of the binary ({e}): using {lmp}")
    return _SNAP["lmp"]


def locate_lmp():
    """The WOODBEAM lmp: $WOODBEAM_LMP, build/lmp, build/woodbeam-env.sh, or PATH."""
    if os.environ.get("WOODBEAM_LMP"):
        return os.environ["WOODBEAM_LMP"]
    local = REPO / "build" / "lmp"
    if local.exists():
        return str(local.resolve())
    env = REPO / "build" / "woodbeam-env.sh"
    if env.exists():
        m = re.search(r"export WOODBEAM_LMP=(\S+)", env.read_text())
        if m:
            return m.group(1)
    return shutil.which("lmp") or "lmp"


def log(*a):
    print(*a, flush=True)


# ----------------------------------------------------------------- specimens
def specimen(preset, name=None, args=(), workdir=None):
    """Generate preset (block, rt, ...) with woodspec args into WORK; cached by name.
    Returns (data_path, json_dict)."""
    workdir = Path(workdir or WORK)
    workdir.mkdir(parents=True, exist_ok=True)
    name = name or preset + "_" + "_".join(str(a).strip("-") for a in args)
    data = workdir / f"{name}.data"
    js = workdir / f"{name}.json"
    if not (data.exists() and js.exists()):
        cmd = [PY, str(TOOL), preset, *map(str, args), "-o", str(data), "--json", str(js)]
        subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    vars_, spec_vars = data.with_suffix(".vars"), REPO / "tools" / "woodspec" / "deck_vars.py"
    if not vars_.exists() or vars_.stat().st_mtime < spec_vars.stat().st_mtime:    # the deck's variables
        subprocess.run([PY, str(spec_vars), str(js), str(vars_)], check=True)
    return data, json.loads(js.read_text())


def block(nodes, periodic=True):
    """Square periodic block with about `nodes` lattice nodes."""
    side = math.sqrt(nodes / NODES_PER_MM2)
    args = ["--length", f"{side:.4f}", "--width", f"{side:.4f}"] + (["--periodic"] if periodic else [])
    return specimen("block", f"block_{int(nodes)}{'_p' if periodic else ''}", args)


def lattice_cut(spec):
    """comm cutoff of the lattice nodes alone: > longest wall."""
    return round(1.2 * max(spec["lattice"]["h_um"], spec["lattice"]["l_um"]) + 10.0, 3)


def ghost_cut(spec):
    """comm cutoff: > longest beam (tie beams of notched specimens included)."""
    lp = spec.get("loading_points") or {}
    ties = lp.get("ties") or {}
    tie_bonds = 0.0 if ties.get("grips") == "fix" else ties.get("length_max_um", 0.0)
    longest = max(tie_bonds, spec["lattice"]["h_um"], spec["lattice"]["l_um"])
    return round(1.2 * longest + 10.0, 3)


# ----------------------------------------------------------------- decks
def _hook(data, kind, lines):
    """Write the include file of a scene variant beside the specimen (the deck runs there),
    named by its text: hook<kind><hash>.lmp; its name without .lmp, or 'none' without lines."""
    if not lines:
        return "none"
    text = "\n".join(lines) + "\n"
    name = f"hook{kind}{hashlib.sha1(text.encode()).hexdigest()[:10]}"
    path = Path(data).resolve().parent / f"{name}.lmp"
    if not path.exists():
        path.write_text(text)
    return name


def _dump_lines(steps, dump_every, node_dump, beam_dump, crack_dump, beam_style, dump_buffer_no, brk):
    """hook_run lines that switch the deck's three dumps off, change their intervals or
    buffering, or replace dump beam by dump local of compute bond/local + property/local."""
    if not brk and dump_every and (node_dump or crack_dump):
        raise ValueError("scene_deck: the node and crack dumps need fix beam/break (brk=True)")
    L = []
    want = {"nodes": node_dump, "beams": beam_dump, "cracks": crack_dump} if dump_every else {}
    for name in ("nodes", "beams", "cracks"):
        if not want.get(name):
            L.append(f"undump {name}")
        elif not dump_buffer_no:
            L.append(f"dump_modify {name} buffer yes")
    if want.get("beams"):
        every = beam_dump if isinstance(beam_dump, int) and beam_dump is not True else dump_every
        if beam_style == "local":
            L += ["undump beams", "compute beam lattice bond/local b1 b2 b3 b4",
                  "compute bat lattice property/local batom1 batom2",
                  f"dump beams all local {every} out/beams.*.dump c_bat[1] c_bat[2] c_beam[1] c_beam[2] "
                  "c_beam[3] c_beam[4]", f"dump_modify beams buffer {'no' if dump_buffer_no else 'yes'}"]
        elif every != dump_every:
            L.append(f"dump_modify beams every {every}")
    return L


def scene_deck(data, spec, steps, *, brk=True, brk_nevery=1, thermo=1000, dump_every=2000,
               node_dump=True, beam_dump=True, crack_dump=True, pair_zero=False, vibrate=None,
               balance=None, processors=None, extra_run="", ghost="multi", newton_bond="on",
               dump_buffer_no=True, damp_in_gear=True, beam_style="beam", var=None):
    """The fracture scene of the examples on a specimen: examples/common/tension.lmp
    (include) with -var style overrides, `steps` steps in one run with the timing
    breakdown (halt_every = nsteps_max = steps: no stop at separation, run_post yes, no final files), and the
    benchmark's variants in an include file run before the first step (hook_run):

    thermo interval; dump_every=0 switches off the deck's three dumps, node_dump/beam_dump/
    crack_dump one by one (beam_dump may be an int: its own interval); dump_buffer_no=False:
    `buffer yes`; beam_style="local": the per-beam dump by dump local of compute bond/local +
    property/local instead of dump beam (the same rows, test_dump_beam.py); brk=False: no
    fix beam/break (no node or crack dump then), brk_nevery its cadence; damp_in_gear=False:
    the drag and the 2d constraint by fix viscous + viscous/sphere + enforce2d instead of fix
    gear's keywords (identical results, test_gear_damp.py); pair_zero: pair_style zero with
    that cutoff (True: 1.0); balance: dict(tiled=True, static=cmd, dynamic=cmd); processors:
    a grid; extra_run: more commands; var: more deck variables (e.g. vel, t_ramp, damp).
    Specimens without loading points (periodic blocks) are not pulled: they vibrate from
    `velocity create 1 K` (vibrate=None: only those), have no grips and periodic boundaries.
    Deck variables ghost and newton_bond as in the examples."""
    lp = spec.get("loading_points")
    periodic = spec["box"].get("periodic", False)
    v = dict(preset="bench", common=TENSION.parent, spec=Path(data).stem, nsteps_max=steps, halt_every=steps, run_post="yes", final="no",
             dump_every=dump_every or steps, ghost=ghost, newton_bond=newton_bond, brk_every=brk_nevery)
    if periodic:
        v["boundary"] = '"p p p"'
    if not lp:
        v["grip"] = 0.0
    else:    # the deck couples the loading points as the data file needs
        v["grips"] = (lp.get("ties") or {}).get("grips", "bonds")
    box = [f"processors {processors}"] if processors else []
    if balance and balance.get("tiled"):
        box.append("comm_style tiled")
    run = [f"thermo {thermo}"]
    if vibrate or (vibrate is None and not lp):
        run.append("velocity lattice create 1.0 4711 dist gaussian")
    run += _dump_lines(steps, dump_every, node_dump, beam_dump, crack_dump, beam_style, dump_buffer_no, brk)
    if pair_zero:
        run += [f"pair_style zero {1.0 if pair_zero is True else float(pair_zero)}", "pair_coeff * *"]
    if balance:
        run += [balance[k] for k in ("static", "dynamic") if balance.get(k)]
    if not brk:
        run += ["unfix brk", "variable nrup equal 0", "variable npeel equal 0",
                "thermo_style custom step time v_disp v_load ebond ke", "thermo_modify norm no flush yes"]
    if not damp_in_gear:
        run += ["fix gear all gear disc", "fix damp lattice viscous ${damp}",
                "fix rdamp lattice viscous/sphere ${damp}", "fix 2d all enforce2d"]
    if extra_run:
        run.append(extra_run)
    v.update(var or {})
    v["hook_box"], v["hook_run"] = _hook(data, "box", box), _hook(data, "run", run)
    L = [f"# bench scene (bench/common.py scene_deck): {TENSION.relative_to(REPO)} on {Path(data).name}"]
    L += [f"variable {k} index {x}" for k, x in v.items()]
    L += ["# hook_run:"] + [f"#   {ln}" for ln in "\n".join(run).splitlines()]
    L.append(f"include {TENSION}")
    return "\n".join(L) + "\n"


# ----------------------------------------------------------------- running
def mpi_cmd(np_):
    if np_ <= 1:
        return []
    return ["mpirun", "-np", str(np_), "--oversubscribe", "--bind-to", "none"]


def mpi_env():
    env = dict(os.environ)
    env.update(OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
               OMPI_MCA_rmaps_base_oversubscribe="1", OMP_NUM_THREADS="1")
    find_lmp()
    if _SNAP.get("libdir"):
        env["LD_LIBRARY_PATH"] = _SNAP["libdir"] + ":" + env.get("LD_LIBRARY_PATH", "")
    return env


SECTIONS = ("Pair", "Bond", "Neigh", "Comm", "Output", "Modify", "Other")


def parse_log(text):
    """Parse the last run of a LAMMPS log."""
    r = {}
    m = list(re.finditer(r"Loop time of (\S+) on (\d+) procs for (\d+) steps with (\d+) atoms", text))
    if not m:
        raise RuntimeError("no 'Loop time' in log")
    m = m[-1]
    r["loop_s"], r["procs"], r["steps"], r["atoms"] = float(m.group(1)), int(m.group(2)), int(m.group(3)), int(m.group(4))
    tail = text[m.end():]
    sec = {}
    for s in SECTIONS:
        mm = re.search(rf"^{s}\s*\|\s*(\S+)\s*\|\s*(\S+)\s*\|\s*(\S+)\s*\|\s*(\S+)\s*\|\s*(\S+)", tail, re.M)
        if mm:
            sec[s] = dict(min=float(mm.group(1)), avg=float(mm.group(2)), max=float(mm.group(3)),
                          pct=float(mm.group(5)))
        elif s == "Other":
            mm = re.search(r"^Other\s*\|\s*\|\s*(\S+)\s*\|", tail, re.M)
            if mm:
                sec[s] = dict(avg=float(mm.group(1)))
    r["sections"] = sec
    mm = re.findall(r"Per MPI rank memory allocation \(min/avg/max\) = (\S+) \| (\S+) \| (\S+) Mbytes", text)
    if mm:
        r["mem_mb"] = [float(x) for x in mm[-1]]
    mm = re.search(r"(\S+)% CPU use with", tail)
    if mm:
        r["cpu_pct"] = float(mm.group(1))
    mm = re.search(r"Neighbor list builds = (\d+)", tail)
    r["neigh_builds"] = int(mm.group(1)) if mm else None
    mm = re.search(r"Total # of neighbors = (\d+)", tail)
    r["neighbors"] = int(mm.group(1)) if mm else None
    r["pair_list"] = bool(re.search(r"Neighbor list info", text)) and bool(re.search(r"\(1\) pair ", text))
    mm = re.search(r"Nghost:\s+(\S+) ave\s+(\S+) max\s+(\S+) min", tail)
    if mm:
        r["nghost"] = [float(mm.group(1)), float(mm.group(2)), float(mm.group(3))]
    mm = re.search(r"Nlocal:\s+(\S+) ave\s+(\S+) max\s+(\S+) min", tail)
    if mm:
        r["nlocal"] = [float(mm.group(1)), float(mm.group(2)), float(mm.group(3))]
    mm = re.search(r"omega_max <= (\S+)", text)
    if mm:
        r["omega_max"] = float(mm.group(1))
    r["nbonds"] = None
    mm = re.search(r"^\s*(\d+) bonds\s*$", text, re.M)
    if mm:
        r["nbonds"] = int(mm.group(1))
    return r


def run_lmp(deck, name, np_=1, rss=True, timeout=None, workdir=None, keep_out=False):
    """Write deck to WORK/name.lmp, run it (np_ ranks), return the parsed log (+ max RSS,
    wall time; with np_ > 1 also rss_rank_mb, the max RSS of every rank, and cpu_rank_s,
    its user + system time). The dump directory out_<name> is removed afterwards unless keep_out.
    timeout (s): default WOODBEAM_BENCH_TIMEOUT or 1800 (a paper-size slow reference needs more)."""
    if timeout is None:
        timeout = float(os.environ.get("WOODBEAM_BENCH_TIMEOUT", "1800"))
    workdir = Path(workdir or WORK)
    workdir.mkdir(parents=True, exist_ok=True)
    inp = workdir / f"{name}.lmp"
    inp.write_text(deck)
    logf = workdir / f"{name}.log"
    (workdir / "out").mkdir(exist_ok=True)
    lmp = [find_lmp(), "-in", inp.name, "-log", logf.name, "-screen", "none"]
    timef = workdir / f"{name}.time"
    per_rank = rss and np_ > 1 and os.path.exists("/usr/bin/time")
    if per_rank:    # every rank under its own /usr/bin/time -v
        lmp = ["sh", "-c", f'exec /usr/bin/time -v -o {timef}.$OMPI_COMM_WORLD_RANK "$0" "$@"'] + lmp
    cmd = mpi_cmd(np_) + lmp
    if rss and os.path.exists("/usr/bin/time"):
        cmd = ["/usr/bin/time", "-v", "-o", str(timef)] + cmd
    t0 = time.time()
    p = subprocess.run(cmd, cwd=workdir, env=mpi_env(), stdout=subprocess.PIPE,
                       stderr=subprocess.STDOUT, text=True, timeout=timeout)
    wall = time.time() - t0
    text = logf.read_text() if logf.exists() else ""
    if p.returncode != 0 or "Loop time" not in text:
        raise RuntimeError(f"lmp failed ({name}, rc {p.returncode}):\n{p.stdout[-3000:]}\n{text[-3000:]}")
    r = parse_log(text)
    r["wall_s"] = wall
    r["np"] = np_
    if rss and timef.exists():
        mm = re.search(r"Maximum resident set size \(kbytes\): (\d+)", timef.read_text())
        if mm:
            # with mpirun this is the largest single process (time -v follows the
            # largest child); per rank RSS for np>1
            r["max_rss_mb"] = int(mm.group(1)) / 1024.0
        t = timef.read_text()
        r["cpu_s"] = sum(float(re.search(rf"{w} time \(seconds\): (\S+)", t).group(1)) for w in ("User", "System"))
    if per_rank:
        rank_rss, rank_cpu = [], []
        for k in range(np_):
            t = Path(f"{timef}.{k}").read_text()
            rank_rss.append(int(re.search(r"Maximum resident set size \(kbytes\): (\d+)", t).group(1)) / 1024.0)
            rank_cpu.append(sum(float(re.search(rf"{w} time \(seconds\): (\S+)", t).group(1)) for w in ("User", "System")))
        r["rss_rank_mb"], r["cpu_rank_s"] = rank_rss, rank_cpu
    if not keep_out:
        shutil.rmtree(workdir / "out", ignore_errors=True)
    return r


def cpu_busy(interval=1.0):
    """Cores busy (0..ncpu) over `interval` seconds, from /proc/stat (None if unknown)."""
    def snap():
        f = open("/proc/stat").readline().split()[1:]
        v = [int(x) for x in f]
        return sum(v), v[3] + (v[4] if len(v) > 4 else 0)
    try:
        t0, i0 = snap()
        time.sleep(interval)
        t1, i1 = snap()
        return (os.cpu_count() or 1) * (1.0 - (i1 - i0) / max(t1 - t0, 1))
    except (OSError, ValueError):
        return None


def wait_quiet(max_busy=0.25, max_wait=None):
    """Wait (at most max_wait s, env WOODBEAM_BENCH_WAIT, default 120) until the other
    processes of this shared machine use less than max_busy cores; return the busy value
    measured last. np 2 runs need both cores: anything else running spoils them."""
    max_wait = float(os.environ.get("WOODBEAM_BENCH_WAIT", 120) if max_wait is None else max_wait)
    t0 = time.time()
    while True:
        b = cpu_busy()
        if b is None or b <= max_busy or time.time() - t0 > max_wait:
            return b
        time.sleep(2.0)


def alternate(variants, repeat, label="", quiet=False):
    """variants: dict name -> callable() returning a parsed run. Runs them round-robin
    (A B C A B C ...) `repeat` times. Returns dict name -> {'runs': [...], 'best': run
    with the smallest loop time, 'median_loop_s': ...}."""
    out = {k: {"runs": []} for k in variants}
    for i in range(repeat):
        for k, f in variants.items():
            busy = wait_quiet() if quiet else None
            r = f()
            r["busy_before"] = busy
            out[k]["runs"].append(r)
            log(f"  {label}{k} #{i + 1}: loop {r['loop_s']:.3f} s, {r['steps']} steps, {r['atoms']} atoms, np {r['np']}"
                + (f" (other load before: {busy:.2f} cores)" if busy is not None else ""))
    for k in out:
        runs = out[k]["runs"]
        out[k]["best"] = min(runs, key=lambda r: r["loop_s"])
        out[k]["median_loop_s"] = statistics.median(r["loop_s"] for r in runs)
    return out


def sec(r, name, field="avg"):
    return r["sections"].get(name, {}).get(field, 0.0)


def command_line():
    """The command that runs this process, the script relative to the repository."""
    import shlex
    import sys
    argv = list(sys.argv) or [""]
    try:
        argv[0] = str(Path(argv[0]).resolve().relative_to(REPO))
    except ValueError:
        pass
    return shlex.join([PY, *argv])


def machine_info():
    info = dict(host=platform.node(), cpus=os.cpu_count(), python=platform.python_version(),
                lmp=find_lmp(), lmp_source=_SNAP.get("orig"), liblammps_sha256_12=_SNAP.get("liblammps_sha"),
                git_head=_git_head(), command=command_line(), date=time.strftime("%Y-%m-%d %H:%M:%S"))
    try:
        info["cpu_model"] = next(l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name"))
    except Exception:
        pass
    try:
        info["loadavg_start"] = os.getloadavg()
    except Exception:
        pass
    return info


def use_quick_results():
    """--quick runs write to bench/results/quick/, never over the full results."""
    global RESULTS
    RESULTS = BENCH / "results" / "quick"
    RESULTS.mkdir(parents=True, exist_ok=True)


def _git_head():
    try:
        head = subprocess.run(["git", "-C", str(REPO), "rev-parse", "--short", "HEAD"], capture_output=True,
                              text=True).stdout.strip()
        dirty = subprocess.run(["git", "-C", str(REPO), "status", "--porcelain", "src"], capture_output=True,
                               text=True).stdout.strip()
        return head + ("+dirty src" if dirty else "")
    except OSError:
        return None


def save(name, obj):
    obj.setdefault("machine", machine_info())
    try:
        obj["machine"]["loadavg_end"] = os.getloadavg()
    except OSError:
        pass
    RESULTS.mkdir(parents=True, exist_ok=True)
    p = RESULTS / f"{name}.json"
    p.write_text(json.dumps(obj, indent=1, default=float) + "\n")
    log(f"wrote {p.relative_to(REPO)}")
    return p


def strip_runs(alt):
    """Compact form of alternate() output for the JSON files."""
    out = {}
    for k, v in alt.items():
        out[k] = dict(best=v["best"], median_loop_s=v["median_loop_s"],
                      loop_s_all=[r["loop_s"] for r in v["runs"]])
    return out
