"""dump beam (WOODBEAM) writes the intact-beam rows of dump local of compute bond/local +
compute property/local (the former per-beam dump of the decks), with one copy of the
data in memory: the same lines (column header aside; broken beams have left the bond
lists, so neither lists them) on 1 and 2 ranks, newton_bond on and off; exact integer
atom IDs; clear errors. Also on 4 ranks (oversubscribed: atom migration between 4 subdomains)."""
import re
import sys

import pytest

from conftest import MPIRUN, REPO, run_lmp

sys.path.insert(0, str(REPO / "bench"))
import common as C  # noqa: E402
from woodspec.lammps_io import read_dump  # noqa: E402

# the header of dump beam ... atom1 atom2 strain phi_i phi_j N: OVITO's bond property names
# for the atom IDs (test_dump_ovito.py)
COLS = "ParticleIdentifiers.A ParticleIdentifiers.B strain phi_i phi_j N"


def beam_files(out):
    return sorted(p.name for p in out.glob("beams.*.dump"))


@pytest.mark.parametrize("np,newton", [(1, "on"), (2, "on"), (2, "off"), (4, "on")])
def test_same_rows_as_bond_local(tmp_path, np, newton):
    if np > 1 and not MPIRUN:
        pytest.skip("no mpirun")
    outs = {}
    for style in ("beam", "local"):
        d = tmp_path / style
        d.mkdir()
        data, js = C.specimen("rt", "rt_dumpbeam", ["--length", "0.8", "--width", "0.4", "--notch-depth", "0.1"],
                              workdir=d)
        # pulled fast so that beams break within the run; for dump local also the bond
        # types, row by row (negative: broken)
        extra = "compute bt lattice property/local btype\ndump bt all local 1000 out/types.*.dump c_bt" \
            if style == "local" else ""
        deck = C.scene_deck(data, js, 3000, thermo=1000, dump_every=1000, beam_style=style, extra_run=extra,
                            ghost="multi" if newton == "on" else "single", newton_bond=newton,
                            var=dict(vel=20.0, t_ramp=0.001), crack_dump=False, node_dump=False)
        assert ("bond/local" in deck) == (style == "local")
        run_lmp(deck, d, np=np)
        outs[style] = d / "out"
    names = beam_files(outs["beam"])
    assert names == beam_files(outs["local"]) and len(names) == 4
    broken = 0
    for name in names:
        a = (outs["beam"] / name).read_text().splitlines()
        b = (outs["local"] / name).read_text().splitlines()
        types = read_dump(outs["local"] / name.replace("beams", "types"), last=True).data[:, 0].astype(int).tolist()
        assert len(types) == len(b) - 9 > 0
        assert read_dump(outs["beam"] / name, last=True).columns == COLS.split()
        assert read_dump(outs["local"] / name, last=True).columns[0] == "c_bat[1]"
        # broken beams leave the bond lists (fix beam/break removes them): both dumps
        # list the intact beams only, the same rows
        assert all(t > 0 for t in types), "a broken beam is still in the bond list"
        assert a[9:] == b[9:], name
        # step, count and box alike (the label word of the count line differs)
        assert a[:2] == b[:2] and a[4:8] == b[4:8] and int(a[3]) == len(b) - 9
        assert a[2] == "ITEM: NUMBER OF BONDS" and b[2] == "ITEM: NUMBER OF ENTRIES"
        walls = js["counts"]["bonds"] - js["loading_points"]["ties"]["left"] - js["loading_points"]["ties"]["right"]
        assert len(types) == walls if name == "beams.0.dump" else len(types) <= walls
        broken = max(broken, walls - len(types))
    assert broken > 5, "no broken beam in the dumps: the test does not exercise them"


def write_big_ids(tmp_path):
    lines = ["big IDs", "", "3 atoms", "2 bonds", "1 atom types", "1 bond types", "",
             "-40 60 xlo xhi", "-40 40 ylo yhi", "-0.5 0.5 zlo zhi", "", "Atoms # bpm/sphere", ""]
    ids = [1000001, 1000002, 2345678]
    for k, (i, x) in enumerate(zip(ids, (0.0, 10.0, 20.0))):
        lines.append(f"{i} 1 1 2.0 1.0 {x} 0.0 0")
    lines += ["", "Bonds", "", f"1 1 {ids[0]} {ids[1]}", f"2 1 {ids[1]} {ids[2]}", ""]
    (tmp_path / "d.data").write_text("\n".join(lines))


BIG_IDS_DECK = """units micro
dimension 2
boundary f f p
atom_style bpm/sphere
atom_modify map hash
comm_modify vel yes
read_data d.data
bond_style timoshenko
bond_coeff 1 1000.0 2.0 1.0
fix g all gear
run 0
# the reference state is stored at the first run: stretch beam 1-2 by 0.1 afterwards
set atom 1000001 x -0.1
dump d all beam 1 b.dump atom1 atom2 type strain energy
{modify}run 0
"""


def test_integer_ids_are_exact(tmp_path):
    """Atom IDs above 1e6 are written as integers (dump local of property/local prints
    its values with %g: 1000001 -> 1e+06)."""
    write_big_ids(tmp_path)
    run_lmp(BIG_IDS_DECK.format(modify=""), tmp_path)
    rows = (tmp_path / "b.dump").read_text().splitlines()[9:]
    got = sorted((r.split()[0], r.split()[1], r.split()[2]) for r in rows)
    assert got == [("1000001", "1000002", "1"), ("1000002", "2345678", "1")]
    # beam 1-2 is stretched by 0.1 of 10 (strain 0.01): energy 0.5 EA/L (dL)^2 = 0.5*2000/10*0.01
    r12 = [r.split() for r in rows if r.split()[0] == "1000001"][0]
    assert float(r12[3]) == pytest.approx(0.01, rel=1e-9)
    assert float(r12[4]) == pytest.approx(0.5 * 2000.0 / 10.0 * 0.1 ** 2, rel=1e-9)


def test_user_formats(tmp_path):
    """dump_modify format int applies to the atom IDs (widened to TAGINT_FORMAT) and the
    type, format float to the values, format N to one column."""
    write_big_ids(tmp_path)
    run_lmp(BIG_IDS_DECK.format(modify="dump_modify d format int %9d format float %.3f format 5 %.2e\n"),
            tmp_path)
    rows = (tmp_path / "b.dump").read_text().splitlines()[9:]
    r12 = [r for r in rows if r.split()[0] == "1000001"][0]
    assert r12 == "  1000001   1000002         1 0.010 1.00e+00 ", repr(r12)


def test_header_default_and_user(tmp_path):
    """Default header: label BONDS, OVITO's names for atom1 atom2 type, the keyword for
    the other values; dump_modify label and colname (by keyword or number) replace them."""
    write_big_ids(tmp_path)
    run_lmp(BIG_IDS_DECK.format(modify=""), tmp_path)
    head = (tmp_path / "b.dump").read_text().splitlines()
    assert head[2] == "ITEM: NUMBER OF BONDS"
    assert head[8] == "ITEM: BONDS ParticleIdentifiers.A ParticleIdentifiers.B BondType strain energy"
    run_lmp(BIG_IDS_DECK.format(modify="dump_modify d label ENTRIES colname atom1 a1 colname 2 a2\n"), tmp_path)
    head = (tmp_path / "b.dump").read_text().splitlines()
    assert head[2] == "ITEM: NUMBER OF ENTRIES"
    assert head[8] == "ITEM: ENTRIES a1 a2 BondType strain energy"


def beam_output_names():
    """BEAM_OUTPUT_NAMES of src/WOODBEAM/beam_output.h, in order."""
    text = (REPO / "src" / "WOODBEAM" / "beam_output.h").read_text()
    body = re.search(r"BEAM_OUTPUT_NAMES\[NBEAM_OUTPUT\]\s*=\s*\{([^}]*)\}", text).group(1)
    return re.findall(r'"([^"]+)"', body)


def test_keywords_are_the_bond_style_table(tmp_path):
    """dump beam accepts every name of beam_output.h (each as the column of that
    svector entry: strain and N agree with the stretched beam), and its error for an
    unknown value lists exactly its own four values and that table."""
    names = beam_output_names()
    assert names[0] == "strain" and len(names) == 7
    write_big_ids(tmp_path)
    deck = BIG_IDS_DECK.format(modify="").replace("atom1 atom2 type strain energy",
                                                  "atom1 atom2 " + " ".join(names))
    run_lmp(deck, tmp_path)
    rows = (tmp_path / "b.dump").read_text().splitlines()
    assert rows[8].split()[2:] == ["ParticleIdentifiers.A", "ParticleIdentifiers.B"] + names
    r12 = [r.split() for r in rows[9:] if r.split()[0] == "1000001"][0]
    vals = dict(zip(names, map(float, r12[2:])))
    assert vals["strain"] == pytest.approx(0.01, rel=1e-9)
    assert vals["N"] == pytest.approx(2000.0 * 0.01, rel=1e-9)    # EA strain, E A = 1000 * 2
    res = run_lmp(BIG_IDS_DECK.format(modify="").replace("strain energy", "strain bogus"), tmp_path,
                  check=False)
    assert res.returncode == 1
    msg = [e for e in res.errors() if "Dump beam: unknown value bogus" in e]
    assert msg, res.text[-2000:]
    listed = re.search(r"\(use ([^)]*)\)", msg[0]).group(1).split()
    assert listed == ["atom1", "atom2", "type", "energy"] + names


def test_requires_timoshenko(tmp_path):
    (tmp_path / "d.data").write_text("x\n\n2 atoms\n1 bonds\n1 atom types\n1 bond types\n\n"
                                     "-40 60 xlo xhi\n-40 40 ylo yhi\n-0.5 0.5 zlo zhi\n\n"
                                     "Atoms # bpm/sphere\n\n1 1 1 2.0 1.0 0 0 0\n2 1 1 2.0 1.0 10 0 0\n\n"
                                     "Bonds\n\n1 1 1 2\n")
    res = run_lmp("units micro\ndimension 2\nboundary f f p\natom_style bpm/sphere\nread_data d.data\n"
                  "bond_style harmonic\nbond_coeff 1 1.0 10.0\ndump d all beam 1 b.dump atom1 strain\nrun 0\n",
                  tmp_path, check=False)
    assert res.returncode == 1
    assert any("Dump beam requires bond_style timoshenko" in e for e in res.errors()), res.text[-2000:]
