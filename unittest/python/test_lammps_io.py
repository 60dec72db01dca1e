"""tools/woodspec/lammps_io.py and events.py: the one reader/writer of LAMMPS data and dump
files, and the one table of fix beam/break's event columns.

* the event table against the fix's documentation (doc/fix_beam_break.rst: the column
  count and the table of column names, in order) and against the names the example decks
  give the crack-dump columns (examples/common/crack_columns.lmp, dump_modify colname);
* data files: write -> read round trip (all digits, optional image flags), the specimen tool's
  file read back;
* dump files: multi-snapshot custom and local files, any label word, empty snapshots.
"""
import io
import re

import numpy as np
import pytest

from conftest import REPO
from woodspec import events as E
from woodspec import lammps_io as L


def _doc_table():
    """(number, name) rows of the column table after 'local array of N columns'."""
    text = (REPO / "doc" / "fix_beam_break.rst").read_text()
    m = re.search(r"local array of (\d+) columns(.*?)\n\n(\+[-+]+\+\n.*?)\n\n", text, re.S)
    assert m, "doc/fix_beam_break.rst: no 'local array of N columns' paragraph followed by a table"
    rows = re.findall(r"^\|\s*(\d+)\s*\|\s*(\S+)\s*\|", m.group(3), re.M)
    return int(m.group(1)), [(int(k), name) for k, name in rows]


def test_event_columns_match_the_fix_documentation():
    n, rows = _doc_table()
    assert n == len(E.EVENT_COLUMNS) == len(rows)
    assert [k for k, _ in rows] == list(range(1, n + 1))
    assert [name for _, name in rows] == list(E.NAMES)
    assert (E.STEP, E.ATOM1, E.ATOM2, E.MECH) == (0, 2, 3, 4) and E.XY == slice(5, 7)


def test_event_columns_match_the_decks_colnames():
    header = (REPO / "examples" / "common" / "crack_columns.lmp").read_text().replace("&\n", " ")
    names = dict((int(k), v) for k, v in re.findall(r"colname (\d+) (\S+?)\"?(?=\s|$)", header))
    assert names, "crack_columns.lmp names no crack-dump column"
    assert [names[k + 1] for k in range(len(names))] == list(E.DUMP_NAMES)
    # every file that dumps cracks uses that one header (the decks' dumps are in
    # output_frames.lmp, which both include)
    for deck in ("common/output_frames.lmp", "common/tension.lmp", "nail/in.nail"):
        text = (REPO / "examples" / deck).read_text()
        assert ("crack_columns.lmp" in text or "output_frames.lmp" in text) and "colname" not in text, deck


def test_data_round_trip(tmp_path):
    rng = np.random.default_rng(1)
    pos = rng.uniform(-50, 50, (7, 2))
    bonds = np.array([[0, 1], [1, 2], [5, 6]])
    buf = io.StringIO()
    L.write_data(buf, "# test", (-60.0, 60.0, -70.5, 70.5), pos, rng.uniform(1, 2, 7), 3.0, bonds=bonds,
                 bond_type=[1, 2, 2], atom_type=[1, 1, 2, 1, 1, 3, 1], atom_types=3,
                 coeffs=[[1000.0, 1.5, 1.0, 500.0], [1000.0, 2.5, 1.0, 500.0]], tilt=0.25)
    (tmp_path / "t.data").write_text(buf.getvalue())
    d = L.read_data(tmp_path / "t.data")
    assert (d["natoms"], d["nbonds"], d["atom_types"], d["bond_types"]) == (7, 3, 3, 2)
    assert d["xbox"] == (-60.0, 60.0) and d["ybox"] == (-70.5, 70.5) and d["tilt"] == (0.25, 0.0, 0.0)
    assert d["atoms_header"] == "Atoms # bpm/sphere" and d["bond_coeffs_header"] == "Bond Coeffs # timoshenko"
    assert np.array_equal(d["atoms"][:, 5:7], pos)            # %.17g: every digit
    assert d["atoms"][:, 2].tolist() == [1, 1, 2, 1, 1, 3, 1] and (d["atoms"][:, 4] == 3.0).all()
    assert d["bonds"].tolist() == [[1, 1, 1, 2], [2, 2, 2, 3], [3, 2, 6, 7]]
    assert d["bond_coeffs"][:, 2].tolist() == [1.5, 2.5]
    xy = L.atom_positions(d)
    assert np.array_equal(xy[1:], pos) and np.isnan(xy[0]).all()


def test_data_image_flags(tmp_path):
    """Optional image flags: columns ix iy iz after z (iz = 0); without them none."""
    pos = np.array([[10.0, 20.0], [80.0, 20.0], [5.0, 70.0]])
    img = np.array([[0, 0], [-1, 0], [2, -3]])
    for image, cols in ((img, 11), (None, 8)):
        buf = io.StringIO()
        L.write_data(buf, "# test", (0.0, 100.0, 0.0, 80.0), pos, 1.0, 1.0, bonds=[[0, 1]], image=image)
        (tmp_path / "i.data").write_text(buf.getvalue())
        d = L.read_data(tmp_path / "i.data")
        assert d["atoms"].shape == (3, cols)
        if image is not None:
            assert d["atoms"][:, 8:].astype(int).tolist() == [[0, 0, 0], [-1, 0, 0], [2, -3, 0]]


def test_reads_velocities_of_a_lammps_written_file(tmp_path):
    (tmp_path / "w.data").write_text(
        "LAMMPS data file via write_data\n\n2 atoms\n1 atom types\n1 bonds\n1 bond types\n\n"
        "0 10 xlo xhi\n0 10 ylo yhi\n-0.5 0.5 zlo zhi\n\n"
        "Bond Coeffs # timoshenko\n\n1 1000 1 1 500\n\n"
        "Atoms # bpm/sphere\n\n2 1 1 1 1 5 5 0 0 0 0\n1 1 1 1 1 1 2 0 0 0 0\n\n"
        "Velocities\n\n2 0.5 0 0 0 0 0.25\n1 0 0 0 0 0 0\n\nBonds\n\n1 1 1 2\n")
    d = L.read_data(tmp_path / "w.data")
    assert d["atoms"].shape == (2, 11) and d["velocities"].shape == (2, 7)
    assert d["velocities"][0].tolist() == [2, 0.5, 0, 0, 0, 0, 0.25]
    assert L.atom_positions(d)[2].tolist() == [5.0, 5.0]


def test_specimen_file_reads_back(tmp_path):
    import woodspec as ws
    spec = ws.build(ws.Params(preset="rt", length_mm=0.8, width_mm=0.4, notch_depth_mm=0.1))
    with open(tmp_path / "s.data", "w") as fh:
        ws.write_data(spec, fh)
    d = L.read_data(tmp_path / "s.data")
    assert d["natoms"] == spec.n_atoms == len(d["atoms"]) and d["nbonds"] == len(spec.bonds)
    assert np.abs(d["atoms"][:, 5:7] - spec.pos).max() < 1e-8
    assert np.array_equal(d["bonds"][:, 2:4] - 1, spec.bonds)


def _snapshot(step, label, cols, rows):
    head = f"ITEM: TIMESTEP\n{step}\nITEM: NUMBER OF {label}\n{len(rows)}\nITEM: BOX BOUNDS ss ss pp\n" \
           f"0 10\n0 5\n-0.5 0.5\nITEM: {label} {' '.join(cols)}\n"
    return head + "".join(" ".join(f"{v:g}" for v in r) + "\n" for r in rows)


@pytest.mark.parametrize("label", ["ATOMS", "ENTRIES", "BONDS"])
def test_dump_snapshots(tmp_path, label):
    cols = ["id", "type", "x", "y"]
    a = [[1, 1, 0.5, 1.5], [2, 2, 3.25, 4]]
    b = [[2, 2, 3.5, 4], [1, 1, 0.75, 1.5], [3, 1, 9, 9]]
    (tmp_path / "d.dump").write_text(_snapshot(0, label, cols, a) + _snapshot(100, label, cols, []) +
                                     _snapshot(200, label, cols, b))
    snaps = L.read_dump(tmp_path / "d.dump")
    assert [s.step for s in snaps] == [0, 100, 200] and {s.label for s in snaps} == {label}
    assert snaps[0].columns == cols and snaps[1].data.shape == (0, 4)
    assert snaps[2].data.tolist() == b and snaps[2].box.tolist() == [[0, 10], [0, 5], [-0.5, 0.5]]
    last = L.read_dump(tmp_path / "d.dump", last=True)
    assert last.step == 200 and last.column("x").tolist() == [3.5, 0.75, 9]


def test_events_by_position_whatever_the_header(tmp_path):
    rows = np.arange(2 * len(E.NAMES), dtype=float).reshape(2, -1)
    (tmp_path / "c.dump").write_text(_snapshot(5, "ENTRIES", [f"f_brk[{k + 1}]" for k in range(len(E.NAMES))], [])
                                     + _snapshot(9, "BONDS", E.NAMES, rows))
    assert np.array_equal(L.read_events(tmp_path / "c.dump"), rows)
    (tmp_path / "e.dump").write_text(_snapshot(5, "ENTRIES", E.NAMES, []))
    assert L.read_events(tmp_path / "e.dump").shape == (0, len(E.NAMES))
    (tmp_path / "w.dump").write_text(_snapshot(5, "ENTRIES", ["a", "b"], [[1, 2]]))
    with pytest.raises(ValueError, match="columns"):
        L.read_events(tmp_path / "w.dump")


def test_trajectory_files_in_step_order(tmp_path):
    """Numbered frames in numeric step order (not by name); the final copy and other
    families are not part of the trajectory, as for OVITO's digit-only * pattern."""
    for name in ("nodes.0.dump", "nodes.100.dump", "nodes.20.dump", "nodes.final.dump", "nodes.x1.dump",
                 "beams.50.dump"):
        (tmp_path / name).write_text("")
    assert [p.name for p in L.trajectory_files(tmp_path, "nodes")] == ["nodes.0.dump", "nodes.20.dump",
                                                                         "nodes.100.dump"]
