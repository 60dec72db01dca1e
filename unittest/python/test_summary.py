"""examples/common/summary.py: the one summary of a run (line, JSON, plot titles), on
constructed CSVs with a known peak. The small decks' real runs are checked against it in
test_examples.py (line = JSON = CSV)."""
import json
import subprocess
import sys

import numpy as np
import pytest

from conftest import REPO

sys.path.insert(0, str(REPO / "examples" / "common"))
import summary  # noqa: E402

TENSION_HEAD = "disp_um,load_nN,stress_MPa,ruptures,peels,load_left_nN"
# the peak (row 3) is not the last row and not the largest displacement; counts grow after it
TENSION_ROWS = [(0.0, 0.0, 0.0, 0, 0, 0.0),
                (1.0, 120000.0, 0.1, 0, 0, 119000.0),
                (2.0, 300000.0, 0.25, 2, 0, 299000.0),
                (2.5, 540600.0, 0.4505, 7, 1, 540000.0),
                (3.0, 200000.0, 0.166666, 300, 20, 190000.0),
                (3.5, -1000.0, -0.000833, 359, 23, 500.0)]
JSON_KEYS = {"kind", "spec", "peak_load_nN", "peak_stress_MPa", "disp_at_peak_um", "ruptures_at_peak",
             "peels_at_peak", "ruptures", "peels", "stress_definition", "run_dir", "csv", "plots", "dumps",
             "restart"}


def _tension_dir(tmp_path):
    out = tmp_path / "out"
    out.mkdir()
    (out / "x_load_displacement.csv").write_text(
        TENSION_HEAD + "\n" + "\n".join(",".join(map(str, r)) for r in TENSION_ROWS) + "\n")
    for f in ("nodes.0.dump", "nodes.final.dump", "cracks.2000.dump", "x_cracks.png", "x.restart"):
        (out / f).write_text("x")
    return out


@pytest.mark.parametrize("x, s", [(0.4505, "0.451"), (0.45, "0.450"), (3.0919, "3.09"), (12.0, "12.0"),
                                  (9.996, "10.0"), (0.0, "0.00"), (1234.5, "1230"), (-0.0123456, "-0.0123"),
                                  (100.0, "100")])
def test_sig3(x, s):
    assert summary.sig3(x) == s


def _ld(rows):
    return np.array(rows, dtype=[(k, float) for k in TENSION_HEAD.split(",")])


def test_peak_from_first_break():
    """A start transient above the fracture peak (the elastic start's linear pre-load) is
    not the peak: the largest load from the first broken wall on is; nothing broken: the
    largest load of all rows."""
    rows = [(5.0, 1.0e6, 0.33, 0, 0, 9.7e5), (5.1, 9.1e5, 0.30, 0, 0, 9.0e5),
            (5.2, 9.6e5, 0.32, 3, 0, 9.5e5), (5.3, 9.7e5, 0.323, 50, 1, 9.6e5), (5.6, 1.0e4, 0.0, 900, 90, 0.0)]
    pk = summary.peak(_ld(rows))
    assert (pk["peak_load_nN"], pk["disp_at_peak_um"], pk["ruptures_at_peak"]) == (9.7e5, 5.3, 50)
    assert (pk["ruptures"], pk["peels"]) == (900, 90)
    pk = summary.peak(_ld([r[:3] + (0, 0) + r[5:] for r in rows]))
    assert (pk["peak_load_nN"], pk["disp_at_peak_um"]) == (1.0e6, 5.0)
    # walls broken statically in the pre-load (es_breaks): broken from the first row on,
    # the transient rows (summary.START_ROWS) are still not the peak
    static = [r[:3] + (2, 0) + r[5:] if r[3] == 0 else r for r in rows]
    pk = summary.peak(_ld(static))
    assert (pk["peak_load_nN"], pk["disp_at_peak_um"]) == (9.7e5, 5.3)


def test_tension_summary(tmp_path):
    """Peak row = largest load (not the last row); final counts = last row; paths that exist."""
    out = _tension_dir(tmp_path)
    s = summary.tension("x", out, run_dir=tmp_path, preset="rt", seed="4711", width_um="1200.0")
    assert s["peak_load_nN"] == 540600.0
    assert s["peak_stress_MPa"] == 0.4505
    assert s["disp_at_peak_um"] == 2.5
    assert (s["ruptures_at_peak"], s["peels_at_peak"], s["ruptures"], s["peels"]) == (7, 1, 359, 23)
    assert (s["preset"], s["seed"], s["width_um"]) == ("rt", 4711, 1200.0)
    assert s["csv"] == "out/x_load_displacement.csv"
    assert s["plots"] == ["out/x_cracks.png"]            # the load plot does not exist here
    assert s["dumps"] == ["out/cracks.*.dump", "out/nodes.*.dump"]
    assert s["restart"] == ["out/x.restart"]
    assert JSON_KEYS <= set(s)
    assert summary.headline(s) == "peak stress 0.451 MPa at 2.50 um displacement, 359 ruptures, 23 peels"


def test_cli_line_and_json(tmp_path):
    """The CLI writes OUTDIR/SPEC_summary.json and prints one WOODBEAM: line with the JSON's
    numbers at 3 significant digits and its paths."""
    out = _tension_dir(tmp_path)
    p = subprocess.run(["/usr/bin/python3", str(REPO / "examples" / "common" / "summary.py"), "tension", "x", "out",
                        "preset=rt", "size=default", "seed=4711"], cwd=tmp_path, capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    lines = p.stdout.splitlines()
    assert len(lines) == 1
    s = json.loads((out / "x_summary.json").read_text())
    assert JSON_KEYS | {"preset", "size", "seed"} <= set(s)
    assert (s["seed"], s["size"]) == (4711, "default")
    assert lines[0] == ("WOODBEAM: rt peak stress 0.451 MPa at 2.50 um displacement, 359 ruptures, 23 peels; "
                        "out/x_summary.json, out/x_load_displacement.csv, plots out/x_cracks.png, "
                        "dumps out/cracks.*.dump out/nodes.*.dump")


def test_cli_reads_the_run_record(tmp_path):
    """The deck's run record (common/run_record.lmp: out/SPEC_run.txt, KEY=VALUE) is the
    summary's metadata; a KEY=VALUE on the command line overrides it."""
    out = _tension_dir(tmp_path)
    (out / "x_run.txt").write_text("preset=tr size=large seed=1234 p1=3.5 width_um=1200.0 lammps_version=20250204\n")
    p = subprocess.run(["/usr/bin/python3", str(REPO / "examples" / "common" / "summary.py"), "tension", "x", "out",
                        "seed=777"], cwd=tmp_path, capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    s = json.loads((out / "x_summary.json").read_text())
    assert (s["preset"], s["size"], s["seed"], s["p1"], s["lammps_version"]) == ("tr", "large", 777, 3.5, 20250204)
    assert p.stdout.startswith("WOODBEAM: tr peak stress ")


def test_cli_without_a_run(tmp_path):
    p = subprocess.run(["/usr/bin/python3", str(REPO / "examples" / "common" / "summary.py"), "tension", "x", "out"],
                       cwd=tmp_path, capture_output=True, text=True)
    assert p.returncode != 0 and "no out/x_load_displacement.csv: run the deck first" in p.stderr


def test_cli_bad_usage(tmp_path):
    p = subprocess.run(["/usr/bin/python3", str(REPO / "examples" / "common" / "summary.py"), "bend", "x", "out"],
                       cwd=tmp_path, capture_output=True, text=True)
    assert p.returncode != 0 and "usage: summary.py" in p.stderr


def test_nail_summary(tmp_path):
    """Nail: final radius and counts from the last row of the radius CSV."""
    out = tmp_path / "out"
    out.mkdir()
    (out / "n_radius.csv").write_text("radius_um,indent_energy,ruptures,peels\n2,0,0,0\n50.5,12.5,3,1\n"
                                      "89.96,80.25,40,2\n90,79.5,41,2\n")
    (out / "nail_cracks.png").write_text("x")
    s = summary.nail("n", out, run_dir=tmp_path, seed="1")
    assert (s["radius_um"], s["ruptures"], s["peels"], s["indent_energy_max"]) == (90.0, 41, 2, 80.25)
    assert s["plots"] == ["out/nail_cracks.png"] and s["dumps"] == []
    assert summary.line(s, "out/n_summary.json") == ("WOODBEAM: nail final radius 90.0 um, 41 ruptures, 2 peels; "
                                                     "out/n_summary.json, out/n_radius.csv, plots out/nail_cracks.png")

