"""Small versions of the example decks (examples/*/in.*), run end to end.

Each deck runs unchanged in a temporary copy of examples/ (tools/ is linked),
through a wrapper that only picks a smaller specimen (tool_args) and file stem.
Checks: the outputs exist; the load rises linearly before the first break; beams
break; the specimen separates; the data file and the node dumps are read with an
independent reader (MDAnalysis), the damage column lies in [0, 1].
"""
import json
import re
import shutil
import subprocess
import sys
import warnings
from datetime import datetime
from pathlib import Path

import numpy as np
import pytest

from conftest import LMP, REPO, copy_examples, prepare

EX = REPO / "examples"
sys.path.insert(0, str(EX / "common"))
import crack_metrics  # noqa: E402
from woodspec import events as E  # noqa: E402
from woodspec.lammps_io import read_data, read_dump  # noqa: E402


def lammps_version_number():
    """yyyymmdd of the LAMMPS under test, from the banner of `lmp -h` (not from the deck)."""
    out = subprocess.run([LMP, "-h"], capture_output=True, text=True, check=True, stdin=subprocess.DEVNULL).stdout
    day, month, year = re.search(r"Simulator - (\d{1,2}) (\w{3})\w* (\d{4})", out).groups()
    return int(datetime.strptime(f"{day} {month} {year}", "%d %b %Y").strftime("%Y%m%d"))

SMALL = "--length 0.8 --width 0.4 --notch-depth 0.1"
TENSION = ["rt", "tr", "rt45"]


def _run(cwd, deck, timeout=240):
    proc = prepare.run([LMP, "-in", deck, "-log", "log.lammps"], cwd=cwd, capture_output=True,
                          text=True, timeout=timeout, stdin=subprocess.DEVNULL)
    text = proc.stdout + proc.stderr
    assert proc.returncode == 0, text[-4000:]
    assert not [l for l in text.splitlines() if l.startswith("ERROR")], text[-4000:]
    return text


def _mda():
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        import MDAnalysis as mda
    return mda


def _read_universe(data, dump=None):
    mda = _mda()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        if dump is None:
            return mda.Universe(str(data), format="DATA",
                                atom_style="id resid type diameter density x y z")
        return mda.Universe(str(data), str(dump), topology_format="DATA", format="LAMMPSDUMP",
                            atom_style="id resid type diameter density x y z")


def _dump_column(path, name):
    """(ids, column, column names) of every snapshot of a dump custom file."""
    return [(snap.column("id").astype(int), snap.column(name), snap.columns) for snap in read_dump(path)]


@pytest.fixture(scope="module")
def tension_runs(tmp_path_factory):
    """Run the three small tension decks once (about 10 s each)."""
    tmp = tmp_path_factory.mktemp("ex")
    root = copy_examples(tmp, [f"{c}_tension" for c in TENSION])
    out = {}
    # RT's default elastic start pre-loads to criticality 0.95 and breaks isolated walls
    # statically (test_elastic_sla.py): the rise these tests check (linear, quasi-static)
    # would be a few rows; here it starts from criticality 0.7 without static breaks
    rise = {"rt": "variable es_target index 0.7\nvariable es_breaks index 0\n"}
    for c in TENSION:
        d = root / f"{c}_tension"
        (d / "in.small").write_text(f'variable spec index {c}_small\nvariable tool_args index "{SMALL}"\n'
                                    + rise.get(c, "") + f"include in.{c}_tension\n")
        out[c] = (d, _run(d, "in.small"))
    return out


@pytest.mark.parametrize("cfg", TENSION)
def test_tension_outputs(cfg, tension_runs):
    d, text = tension_runs[cfg]
    spec = f"{cfg}_small"
    _check_summary(d, text, spec, cfg)       # the post-processing draws the plots
    for f in [f"{spec}.data", f"{spec}.json", f"out/{spec}_load_displacement.csv",
              f"out/{spec}_load_displacement.png", f"out/{spec}_cracks.png", "out/nodes.final.dump",
              "out/cracks.final.dump", f"out/{spec}.restart", "out/nodes.0.dump", "out/beams.0.dump"]:
        assert (d / f).is_file() and (d / f).stat().st_size > 0, f
    # the load curve from the unloaded state: RT's static pre-load (fix beam/load curve)
    # ends where the CSV of the pull begins
    static = d / "out" / f"{spec}_static.csv"
    assert static.is_file() == (cfg == "rt"), static
    if static.is_file():
        c = np.genfromtxt(static, delimiter=",", names=True)
        ld = np.genfromtxt(d / "out" / f"{spec}_load_displacement.csv", delimiter=",", names=True)
        assert tuple(c[0]) == (0, 0, 0, 0, 0) and len(c) >= 2
        assert c["pull"][-1] == pytest.approx(ld["disp_um"][0], abs=1e-6)
        assert c["load"][-1] == pytest.approx(ld["load_nN"][0], rel=1e-6)


def _summarise(d, kind, spec):
    """The post-processing the decks name in their last line: summary.py KIND SPEC out
    --plot in the run's directory (the copy's examples/common); its stdout."""
    last = [l for l in (d / "log.lammps").read_text().splitlines() if l.startswith("WOODBEAM:")][-1]
    cmd = f"/usr/bin/python3 ../common/summary.py {kind} {spec} out --plot"
    assert last.endswith(cmd), last
    p = subprocess.run(cmd.split(), cwd=d, capture_output=True, text=True, timeout=120, stdin=subprocess.DEVNULL)
    assert p.returncode == 0, p.stdout + p.stderr
    return p.stdout


def _check_summary(d, text, spec, name):
    """The last line of the run is the deck's result (printed by LAMMPS: in the log), naming
    the post-processing; summary.py's line (examples/common/summary.py), the JSON beside the
    CSV and the CSV agree: peak = row of the largest load, nominal stress = load /
    (specimen width x depth) of the specimen tool's JSON, counts = last row; the deck's
    figures (fix beam/load's every-step peak, fix beam/break's counts) match them."""
    import json
    import re
    sys.path.insert(0, str(EX / "common"))
    from summary import sig3
    lines = text.strip().splitlines()
    deck = [l for l in lines if l.startswith("WOODBEAM:")][-1]
    assert lines[-2:] == [deck, lines[-1]] and lines[-1].startswith("Total wall time"), lines[-3:]
    assert deck in (d / "log.lammps").read_text().splitlines()
    kind = "nail" if name == "nail" else "tension"
    post = _summarise(d, kind, spec)
    last = [l for l in post.splitlines() if l.startswith("WOODBEAM:")][-1]
    s = json.loads((d / "out" / f"{spec}_summary.json").read_text())
    meta = json.loads((d / f"{spec}.json").read_text())
    assert (s["spec"], s["seed"], s["lammps_version"]) == (spec, 4711, lammps_version_number())
    assert last.startswith(f"WOODBEAM: {name} ") and f"; out/{spec}_summary.json, {s['csv']}, plots " in last
    for f in [s["csv"], *s["plots"], *s["restart"]]:
        assert (d / f).is_file(), f
    assert len(s["plots"]) >= 1
    assert {f"out/{p}.*.dump" for p in ("nodes", "beams", "cracks")} <= set(s["dumps"])
    assert all(list(d.glob(p)) for p in s["dumps"])
    if s["kind"] == "nail":
        rad = np.genfromtxt(d / s["csv"], delimiter=",", names=True)
        assert (s["radius_um"], s["ruptures"], s["peels"]) == (rad["radius_um"][-1], rad["ruptures"][-1], rad["peels"][-1])
        assert f"final radius {sig3(s['radius_um'])} um, {s['ruptures']} ruptures, {s['peels']} peels;" in last
        m = re.search(r"^WOODBEAM: nail (\S+): final radius (\S+) um; (\d+) ruptures, (\d+) peels; ", deck)
        assert m and m[1] == s["size"], deck
        assert float(m[2]) == pytest.approx(s["radius_um"], abs=0.05) and (int(m[3]), int(m[4])) == (s["ruptures"], s["peels"])
        return s
    ld = np.genfromtxt(d / s["csv"], delimiter=",", names=True)
    ip = np.flatnonzero(ld["load_nN"] == ld["load_nN"].max())[0]
    w, depth = 1000.0 * meta["parameters"]["width_mm"], meta["parameters"]["depth_um"]
    assert s["peak_load_nN"] == ld["load_nN"][ip] and s["disp_at_peak_um"] == ld["disp_um"][ip]
    assert s["peak_stress_MPa"] == pytest.approx(ld["load_nN"][ip] / (w * depth) * 1e-3, rel=1e-12)
    assert (s["width_um"], s["depth_um"]) == (w, depth)
    assert (s["ruptures"], s["peels"]) == (ld["ruptures"][-1], ld["peels"][-1])
    m = re.search(r" peak stress (\S+) MPa at (\S+) um displacement, (\d+) ruptures, (\d+) peels; ", last)
    assert m, last
    assert m.groups() == (sig3(s["peak_stress_MPa"]), sig3(s["disp_at_peak_um"]), str(s["ruptures"]), str(s["peels"]))
    assert len(re.sub(r"[-.]|^0\.0*", "", m.group(1))) == 3      # 3 significant digits
    # the deck's line: the end state, the pull of the CSV's last row or later (the CSV has a
    # row every 100 steps), its counts at the run's end
    m = re.search(r": pulled to (\S+) um, (\d+) ruptures, (\d+) peels; the peak, plots and summary: ", deck)
    assert m, deck
    assert float(m[1]) >= ld["disp_um"][-1] - 5e-5 and (int(m[2]), int(m[3])) >= (s["ruptures"], s["peels"])
    return s


@pytest.mark.parametrize("cfg", TENSION)
def test_tension_load_curve(cfg, tension_runs):
    """Linear rise before the first break, beams break, and the specimen separates."""
    d, _ = tension_runs[cfg]
    ld = np.genfromtxt(d / "out" / f"{cfg}_small_load_displacement.csv", delimiter=",", names=True)
    broken = ld["ruptures"] + ld["peels"]
    assert broken[-1] > 0
    pre = (broken == 0) & (ld["disp_um"] > 0)
    x, y = ld["disp_um"][pre], ld["load_nN"][pre]
    assert len(x) >= 10
    A = np.vstack([x, np.ones_like(x)]).T
    coef, *_ = np.linalg.lstsq(A, y, rcond=None)
    r2 = 1.0 - ((y - A @ coef) ** 2).sum() / ((y - y.mean()) ** 2).sum()
    assert r2 > 0.99, r2
    assert coef[0] > 0
    peak = ld["load_nN"].max()
    assert peak > 0
    assert ld["load_nN"][-1] < 0.25 * peak


@pytest.mark.parametrize("cfg", TENSION)
def test_tension_is_quasi_static(cfg, tension_runs):
    """On the rise to the peak (30-90 % of it) the held loading point carries the pulled
    one's load within 3 % on average (8 % in any sample before the first break): the drag
    of the moving nodes and their inertia are small against the load. (Once walls break,
    their ring-down can make the two differ: that is the fracture's dynamics, not the
    protocol's.) With the
    first protocol's drag and speed (50 pg/us, 0.2 um/us, over a 10 us smooth ramp) these small specimens
    give mean 0.89 (TR) and 0.88 (RT45), the default RT45 specimen 0.85."""
    d, _ = tension_runs[cfg]
    ld = np.genfromtxt(d / "out" / f"{cfg}_small_load_displacement.csv", delimiter=",", names=True)
    ratio = crack_metrics.rise_balance(ld)
    assert len(ratio) >= 5
    assert ratio.mean() == pytest.approx(1.0, abs=0.03), ratio
    # every sample before the first break (after it, the ring-down of a break is the
    # fracture's dynamics: RT45's last samples before the peak reach 1.2)
    intact = crack_metrics.rise_balance({k: ld[k][ld["ruptures"] + ld["peels"] == 0] for k in ld.dtype.names})
    assert len(intact) >= 5 and np.all(np.abs(intact - 1.0) < 0.08), intact


@pytest.mark.parametrize("cfg", TENSION)
def test_tension_files_mdanalysis(cfg, tension_runs):
    """The data file and every node dump are readable by MDAnalysis; damage in [0, 1]."""
    import json
    d, _ = tension_runs[cfg]
    spec = f"{cfg}_small"
    meta = json.loads((d / f"{spec}.json").read_text())
    u = _read_universe(d / f"{spec}.data")
    assert u.atoms.n_atoms == meta["counts"]["atoms"]
    assert len(u.bonds) == meta["counts"]["bonds"]
    dumps = sorted((d / "out").glob("nodes.*.dump"))
    assert len(dumps) >= 2
    for dump in dumps:
        u = _read_universe(d / f"{spec}.data", dump)
        assert u.trajectory.n_frames == 1
        assert u.atoms.n_atoms == meta["counts"]["atoms"]
        assert np.isfinite(u.trajectory[0].positions).all()
        ids, dmg, cols = _dump_column(dump, "f_brk")[0]
        assert cols == ["id", "type", "x", "y", "z", "f_brk"]
        assert sorted(ids) == list(range(1, meta["counts"]["atoms"] + 1))
        assert (dmg >= 0).all() and (dmg <= 1).all()
    _, dmg, _ = _dump_column(d / "out" / "nodes.final.dump", "f_brk")[0]
    assert dmg.max() > 0
    # crack dump (dump local; MDAnalysis has no reader): one row per broken beam,
    # consistent with the final counts of the CSV
    cr = crack_metrics.read_cracks(d / "out" / "cracks.final.dump")
    ld = np.genfromtxt(d / "out" / f"{spec}_load_displacement.csv", delimiter=",", names=True)
    assert cr.shape[1] == len(E.EVENT_COLUMNS)
    assert len(cr) >= ld["ruptures"][-1] + ld["peels"][-1]
    assert set(np.unique(cr[:, E.MECH])) <= {E.RUPTURE, E.PEEL}
    # wall families of the broken walls: every broken wall counted once, by mechanism;
    # applied to all walls of the data file the families are the tool's h and l walls
    fam = crack_metrics.wall_families(cr, d / f"{spec}.data", meta["ring_tangent_angle_deg"])
    assert fam["t_rupture"] + fam["r_rupture"] == int((cr[:, E.MECH] == E.RUPTURE).sum())
    assert fam["t_peel"] + fam["r_peel"] == int((cr[:, E.MECH] == E.PEEL).sum())
    allb = read_data(d / f"{spec}.data")["bonds"]
    assert len(allb) == meta["counts"]["bonds"]
    walls = allb[(allb[:, 2] <= meta["counts"]["nodes"]) & (allb[:, 3] <= meta["counts"]["nodes"])]
    fake = np.zeros((len(walls), len(E.EVENT_COLUMNS)))
    fake[:, E.ATOMS], fake[:, E.MECH] = walls[:, 2:4], E.RUPTURE
    allf = crack_metrics.wall_families(fake, d / f"{spec}.data", meta["ring_tangent_angle_deg"])
    assert allf["t_rupture"] == meta["counts"]["walls_h"]
    assert allf["r_rupture"] == meta["counts"]["walls_l"]
    # latewood shares: all walls ruptured -> the share among ruptures is the share among walls;
    # peeling exactly the walls at or above the thickness cut -> 1
    thick = crack_metrics.thick_wall_shares(cr, d / f"{spec}.data", meta)
    assert 0.15 < thick["thick_walls"] < 0.3
    everything = crack_metrics.thick_wall_shares(fake, d / f"{spec}.data", meta)
    assert everything["thick_rupture"] == pytest.approx(thick["thick_walls"], rel=1e-12)
    tw = np.array(meta["bond_types"]["thickness_um"])[walls[:, 1].astype(int) - 1]
    only = fake[tw >= thick["thick_um"]].copy()
    only[:, E.MECH] = E.PEEL
    assert crack_metrics.thick_wall_shares(only, d / f"{spec}.data", meta)["thick_peel"] == 1.0
    _check_beam_dumps(d / "out", meta["counts"]["walls"], meta["counts"]["nodes"])


def _check_beam_dumps(out, walls, nodes):
    """beams.*.dump (dump beam of the intact walls; tie beams are not in the lattice
    group): all walls at step 0, fewer in the last one (walls broke), valid atom IDs."""
    dumps = sorted(out.glob("beams.*.dump"), key=lambda p: int(p.name.split(".")[1]))
    assert len(dumps) >= 2 and dumps[0].name == "beams.0.dump"
    for dump in dumps:
        snaps = read_dump(dump)
        assert len(snaps) == 1
        assert snaps[0].columns == ["ParticleIdentifiers.A", "ParticleIdentifiers.B", "strain", "phi_i", "phi_j", "N"]
        rows = snaps[0].data
        ids = rows[:, :2].astype(int)
        assert ids.min() >= 1 and ids.max() <= nodes
        assert len(rows) <= walls
        if dump == dumps[0]:
            assert len(rows) == walls
    assert len(rows) < walls, "no wall is missing from the last beams dump"


# ---------------------------------------------------------------- moduli
@pytest.fixture(scope="module")
def moduli_run(tmp_path_factory):
    """examples/moduli on 0.25 x 0.25 mm periodic blocks (one ring in the graded one)."""
    tmp = tmp_path_factory.mktemp("mod")
    root = copy_examples(tmp, ["moduli"])
    d = root / "moduli"
    shutil.copy(EX / "moduli" / "moduli.py", d)
    tool = ["/usr/bin/python3", str(REPO / "tools" / "woodspec_cli.py"), "block", "--periodic", "--length", "0.25", "--width", "0.25"]
    subprocess.run(tool + ["-o", str(d / "graded.data")], check=True, capture_output=True)
    subprocess.run(tool + ["--ring-a", "0", "--rho-min", "500", "-o", str(d / "regular.data")],
                   check=True, capture_output=True)
    _run(d, "in.moduli")
    import csv
    return d, {(r["lattice"], r["method"].split()[0] + " " + r["method"].split()[1]): r
               for r in csv.DictReader(open(d / "out" / "moduli.csv"))}


def test_moduli_regular_matches_beamref(moduli_run):
    """Energy and stress routes agree with the exact periodic frame solution."""
    _, t = moduli_run
    ref = _ref(t, "regular", "beamref")
    for route in ("LAMMPS energy", "LAMMPS virial"):
        got = t[("regular", route)]
        for q in ("E_R", "E_T", "nu_RT"):
            assert float(got[q]) == pytest.approx(float(ref[q]), rel=5e-3), (route, q)
        assert float(got["G_RT"]) == pytest.approx(float(ref["G_RT"]), rel=3e-2), route


def _ref(t, lat, method):
    return next(v for k, v in t.items() if k[0] == lat and k[1].startswith(method))


def test_moduli_graded(moduli_run):
    """Graded block: energy = stress route = woodcal's prediction (exact frame of the ring,
    continuous walls) within 1 % and the data file's exact frame within 0.5 %, near the
    laminate of exact cells, and E_R > E_T."""
    d, t = moduli_run
    e, s = t[("graded", "LAMMPS energy")], t[("graded", "LAMMPS virial")]
    lam, wc, fr = (_ref(t, "graded", m) for m in ("laminate", "woodcal", "beamref exact"))
    for q in ("E_R", "E_T", "G_RT", "nu_RT"):
        assert float(e[q]) == pytest.approx(float(s[q]), rel=2e-2), q
        for got in (e, s):
            assert float(got[q]) == pytest.approx(float(wc[q]), rel=1e-2), q
            assert float(got[q]) == pytest.approx(float(fr[q]), rel=5e-3), q
        assert float(s[q]) == pytest.approx(float(lam[q]), rel=0.2), q   # 8 cells per ring: ~14 %
    assert float(s["E_R"]) > float(s["E_T"]) > 10 * float(s["G_RT"])
    assert (d / "out" / "moduli.md").is_file()


def test_moduli_spruce(tmp_path):
    """-var lattice spruce: one ring of the calibrated ring-graded lattice (0.25 mm along T);
    both LAMMPS routes agree with woodcal's prediction within 1 % (issue 19) and with the
    data file's exact frame within 0.5 %, every constant."""
    root = copy_examples(tmp_path, ["moduli"])
    d = root / "moduli"
    shutil.copy(EX / "moduli" / "moduli.py", d)
    subprocess.run(["/usr/bin/python3", str(REPO / "tools" / "woodspec_cli.py"), "block", "--periodic", "--lattice",
                    "spruce", "--width", "0.25", "-o", str(d / "spruce.data")], check=True, capture_output=True)
    (d / "in.spruce").write_text("variable lattice index spruce\ninclude in.moduli\n")
    _run(d, "in.spruce", timeout=600)
    import csv
    rows = list(csv.DictReader(open(d / "out" / "moduli.csv")))
    assert {r["lattice"] for r in rows} == {"spruce", "spruce wood"}     # the block and the measured values
    get = lambda m: next(r for r in rows if r["method"].startswith(m))   # noqa: E731
    wc, fr = get("woodcal"), get("beamref exact")
    for route in ("LAMMPS energy", "LAMMPS virial"):
        for q in ("E_R", "E_T", "G_RT", "nu_RT"):
            assert float(get(route)[q]) == pytest.approx(float(wc[q]), rel=1e-2), (route, q)
            assert float(get(route)[q]) == pytest.approx(float(fr[q]), rel=5e-3), (route, q)


# ---------------------------------------------------------------- nail
def test_nail_small(tmp_path):
    root = copy_examples(tmp_path, ["nail"])
    d = root / "nail"
    shutil.copy(EX / "nail" / "nail_metrics.py", d)
    (d / "in.small").write_text('variable spec index nail_small\n'
                                'variable tool_args index "--length 0.5 --width 0.5"\n'
                                "variable r_max index 90\nvariable rate index 4\ninclude in.nail\n")
    text = _run(d, "in.small")
    _check_summary(d, text, "nail_small", "nail")
    rad = np.genfromtxt(d / "out" / "nail_small_radius.csv", delimiter=",", names=True)
    assert rad["radius_um"][-1] == pytest.approx(90.0, abs=1.0)
    assert np.all(np.diff(rad["radius_um"]) > 0)
    assert rad["ruptures"][-1] + rad["peels"][-1] > 0
    import json
    meta = json.loads((d / "nail_small.json").read_text())
    for dump in sorted((d / "out").glob("nodes.*.dump")):
        u = _read_universe(d / "nail_small.data", dump)
        assert u.atoms.n_atoms == meta["counts"]["atoms"]
        _, dmg, _ = _dump_column(dump, "f_brk")[0]
        assert (dmg >= 0).all() and (dmg <= 1).all()
    cr = crack_metrics.read_cracks(d / "out" / "cracks.final.dump")
    c = np.array(meta["nail"]["center_um"])
    # damage sits around the nail, not at the clamped rim
    r = np.hypot(*(cr[:, E.XY] - c).T)
    assert np.median(r) < 200.0
    assert (d / "out" / "nail_cracks.png").is_file()
    _check_beam_dumps(d / "out", meta["counts"]["walls"], meta["counts"]["nodes"])


def _thickness_along(d, stem, angle_deg, band_um=20.0):
    """(distance from the notch tip, wall thickness) of the walls whose midpoints lie within
    band_um of the ray from the notch tip at angle_deg (data file read with MDAnalysis)."""
    import json
    meta = json.loads((d / f"{stem}.json").read_text())
    u = _read_universe(d / f"{stem}.data")
    w_of_type = np.array(meta["bond_types"]["thickness_um"])
    types = np.array([int(b.type) for b in u.bonds])
    idx = u.bonds.indices
    walls = types <= meta["bond_types"]["walls"][1]
    mid = 0.5 * (u.atoms.positions[idx[walls, 0], :2] + u.atoms.positions[idx[walls, 1], :2])
    tip = np.array([meta["notch"]["center_x_um"], meta["notch"]["depth_um"]])
    e = np.array([np.cos(np.radians(angle_deg)), np.sin(np.radians(angle_deg))])
    rel = mid - tip
    s, off = rel @ e, np.abs(rel @ np.array([-e[1], e[0]]))
    on = off < band_um
    return meta, s[on], w_of_type[types[walls][on] - 1]


def test_rt45_rings_inward(tmp_path):
    """-var rings inward turns the RT45 lattice by 180 degrees (R along 225 degrees) and writes
    its own files. Along the crack path from the notch tip (45 degrees, up the ligament) the
    walls then thin out towards the ring border 0.25 ring widths away and jump to latewood
    beyond it; outward (the default) they thicken gradually (eq. 5: rho 399 -> 458 kg/m3 from
    0.2 to 0.3 mm; inward 301 -> 912). A value other than outward/inward stops with an ERROR
    before any specimen is made."""
    root = copy_examples(tmp_path, ["rt45_tension"])
    d = root / "rt45_tension"
    (d / "in.small").write_text(f'variable tool_args index "{SMALL}"\nvariable nsteps_max index 1000\n'
                                "include in.rt45_tension\n")
    bad = prepare.run([LMP, "-in", "in.small", "-var", "rings", "sideways", "-log", "none"], cwd=d,
                         capture_output=True, text=True, timeout=60, stdin=subprocess.DEVNULL)
    assert bad.returncode != 0
    assert "ERROR: -var rings must be outward or inward, got sideways" in bad.stdout + bad.stderr
    assert not list(d.glob("rt45*.data"))
    ratio = {}
    for rings, stem, growth in (("outward", "rt45_default", 45.0), ("inward", "rt45_inward_default", 225.0)):
        proc = prepare.run([LMP, "-in", "in.small", "-var", "rings", rings, "-log", "none"], cwd=d,
                              capture_output=True, text=True, timeout=120, stdin=subprocess.DEVNULL)
        assert proc.returncode == 0, (proc.stdout + proc.stderr)[-3000:]
        meta, s, w = _thickness_along(d, stem, 45.0)
        assert meta["rings"]["growth_direction_deg"] == pytest.approx(growth)
        assert meta["ring_tangent_angle_deg"] % 180.0 == pytest.approx(135.0)
        before, after = w[(s > 150) & (s < 220)], w[(s > 280) & (s < 350)]
        assert len(before) >= 3 and len(after) >= 3
        ratio[rings] = after.mean() / before.mean()
    assert 0.95 < ratio["outward"] < 1.4, ratio
    assert ratio["inward"] > 2.0, ratio


def test_lattice_var(tmp_path):
    """-var lattice: spruce builds the calibrated ring-graded specimen (woodspec --lattice
    spruce) under its own file names, at the halved timestep; paper keeps today's names; a
    name other than paper/spruce stops every deck with an ERROR before any specimen."""
    from woodspec.lattices import LATTICES
    root = copy_examples(tmp_path, ["rt45_tension", "nail", "moduli"])
    d = root / "rt45_tension"
    (d / "in.small").write_text(f'variable tool_args index "{SMALL}"\nvariable nsteps_max index 200\n'
                                "variable halt_every index 100\ninclude in.rt45_tension\n")
    for deck, where in (("in.small", d), ("in.nail", root / "nail"), ("in.moduli", root / "moduli")):
        bad = prepare.run([LMP, "-in", deck, "-var", "lattice", "pine", "-log", "none"], cwd=where,
                             capture_output=True, text=True, timeout=60, stdin=subprocess.DEVNULL)
        assert "ERROR: -var lattice must be paper or spruce, got pine" in bad.stdout + bad.stderr, deck
        assert not list(where.glob("*.data")), deck
    for rings, stem in (("outward", "rt45_default_spruce"), ("inward", "rt45_inward_default_spruce")):
        proc = prepare.run([LMP, "-in", "in.small", "-var", "lattice", "spruce", "-var", "rings", rings,
                               "-log", "none"], cwd=d, capture_output=True, text=True, timeout=300,
                              stdin=subprocess.DEVNULL)
        text = proc.stdout + proc.stderr
        assert proc.returncode == 0, text[-3000:]
        p = json.load(open(d / f"{stem}.json"))["parameters"]
        sp = LATTICES["spruce"]
        assert (p["cell_shape"], p["theta_deg"], p["Ec"], p["radial_size_um"]) == (
            "graded", sp["theta"], sp["Ec"], sp["radial_size"])
        assert re.search(r"timestep = 0\.0004 ", text)
    assert not list(d.glob("rt45_default.*"))


def test_step_limit_is_simulated_time(tmp_path):
    """The pull's step limit is t_max / dt: the spruce lattice (half the dt) gets twice the
    steps of the paper lattice for the same t_max; a run stopped there before the specimen
    separated says so (WOODBEAM: WARNING), and validate.py does not count it as finished."""
    sys.path.insert(0, str(EX))
    import validate
    root = copy_examples(tmp_path, ["rt45_tension"])
    d = root / "rt45_tension"
    (d / "in.small").write_text(f'variable tool_args index "{SMALL}"\nvariable t_max index 0.08\n'
                                "variable halt_every index 100\ninclude in.rt45_tension\n")
    for lattice, steps, dt in (("paper", 100, "0.0008"), ("spruce", 200, "0.0004")):
        proc = prepare.run([LMP, "-in", "in.small", "-var", "lattice", lattice, "-log", "log.lammps"],
                              cwd=d, capture_output=True, text=True, timeout=300, stdin=subprocess.DEVNULL)
        text = proc.stdout + proc.stderr
        assert proc.returncode == 0, text[-3000:]
        assert (f"WOODBEAM: WARNING: the pull stopped at nsteps_max = {steps} steps "
                f"(t_max 0.08 us at dt {dt} us) before the specimen separated") in text
        assert validate.stopped_early(d)
    (d / "log.lammps").write_text(text.replace(validate.STOPPED_EARLY, "WOODBEAM: separated"))
    assert not validate.stopped_early(d)
    bad = prepare.run([LMP, "-in", "in.small", "-var", "t_max", "0", "-log", "none"], cwd=d,
                         capture_output=True, text=True, timeout=120, stdin=subprocess.DEVNULL)
    assert ("WOODBEAM: ERROR: -var t_max 0 us at dt 0.0008 us gives nsteps_max 0: no step to run"
            in bad.stdout + bad.stderr)


# ---------------------------------------------------------------- the decks' preparation
def test_a_deck_names_what_it_lacks_and_runs_no_shell(tmp_path):
    """Without its specimen and out/ folder a deck stops before read_data with one ERROR per
    missing thing, each naming the command that makes it, and makes nothing itself;
    prepare.py runs those commands (-var prepare_only yes: only the checks), after which
    the checks pass. No deck of the run path calls shell (examples/moduli's relaxation
    loop still does: not a fix beam/load deck)."""
    root = copy_examples(tmp_path, ["rt_tension", "tr_tension", "rt45_tension", "nail"])
    for f in [*(EX / "common").glob("*.lmp"), *EX.glob("*_tension/in.*"), EX / "nail" / "in.nail"]:
        assert not re.search(r"^\s*\"?shell\b|\"shell ", f.read_text(), re.M), f
    d = root / "rt_tension"
    (d / "in.small").write_text(f'variable spec index rt_small\nvariable tool_args index "{SMALL}"\n'
                                "include in.rt_tension\n")
    cmd = [LMP, "-in", "in.small", "-log", "none", "-var", "prepare_only", "yes"]
    p = subprocess.run(cmd, cwd=d, capture_output=True, text=True, timeout=60, stdin=subprocess.DEVNULL)
    text = p.stdout + p.stderr
    assert p.returncode != 0
    assert prepare.commands(text) == [
        f"/usr/bin/python3 ../../tools/woodspec_cli.py rt --size default --lattice paper --grips fix {SMALL}  "
        "-o rt_small.data", "mkdir out"], text[-2000:]
    assert not list(d.glob("rt_small.*")) and not (d / "out").exists()
    p = prepare.run(cmd, d, timeout=120)
    assert p.returncode == 0 and not prepare.commands(p.stdout), (p.stdout + p.stderr)[-2000:]
    assert (d / "rt_small.data").is_file() and (d / "rt_small.vars").is_file() and (d / "out").is_dir()
    # the shipped default specimens are what the decks' commands make (woodspec's output),
    # to round-off: their last digits follow numpy's SIMD paths and the BLAS (the mean wall
    # section peel_area in the .vars file moves by one ulp between AVX2 and AVX-512), so
    # every number to 1e-12 relative, every other token exactly
    for name in ("rt_tension", "tr_tension", "rt45_tension", "nail"):
        deck = f"in.{name}"
        fresh = tmp_path / f"fresh_{name}"
        shutil.copytree(root / name, fresh / "examples" / name, ignore=shutil.ignore_patterns("*_default.*"))
        (fresh / "examples" / "common").symlink_to(root / "common")
        (fresh / "tools").symlink_to(REPO / "tools")
        prepare.ensure([LMP, "-in", deck, "-log", "none"], fresh / "examples" / name, timeout=300)
        shipped = [f for f in (REPO / "examples" / name).glob("*_default.*") if f.suffix in (".data", ".json", ".vars")]
        assert len(shipped) == 3, shipped
        for f in shipped:
            _assert_same_tokens((fresh / "examples" / name / f.name).read_text(), f.read_text(), f.name)


def _assert_same_tokens(a, b, where):
    """The same text up to round-off: equal tokens, or numbers within 1e-12 relative."""
    ta, tb = re.findall(r'[^\s,\[\]{}:"]+', a), re.findall(r'[^\s,\[\]{}:"]+', b)
    assert len(ta) == len(tb), where
    for x, y in zip(ta, tb):
        if x != y:
            assert float(x) == pytest.approx(float(y), rel=1e-12, abs=1e-300), (where, x, y)
