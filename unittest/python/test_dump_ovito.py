"""The per-beam dump (dump beam) and the cracks dump (dump local of fix beam/break with
the decks' header, examples/common/crack_columns.lmp) are files OVITO opens without a
column-mapping dialog, by the rules of OVITO's documented LAMMPS dump local reader
(https://www.ovito.org/manual/reference/file_formats/input/lammps_dump_local.html):
the label BONDS ("ITEM: NUMBER OF BONDS") marks a list of bonds, and a column is mapped
to a standard bond property when its name is the property's name without spaces,
case-insensitive, a component appended with a dot ("ParticleIdentifiers.A",
"BondType"); newer versions also take batom1/batom2/btype/dist.

The files are read by the small parser below (independent of LAMMPS' and of the repo's
readers) and checked against that documented list: the two ID columns map to Particle
Identifiers A and B and hold the atom IDs of beams of the data file, no other column is
taken for a standard property by accident, every snapshot has the header."""
import re
import sys

import pytest

from conftest import REPO, run_lmp

sys.path.insert(0, str(REPO / "bench"))
import common as C  # noqa: E402

# OVITO's standard bond properties (Bonds data object page of the manual) and their
# components; the names the reader recognises are these without spaces
OVITO_BOND_PROPERTIES = {"Bond Type": [], "Particle Identifiers": ["A", "B"], "Topology": ["A", "B"],
                         "Periodic Image": ["X", "Y", "Z"], "Color": ["R", "G", "B"], "Transparency": [],
                         "Width": [], "Selection": [], "Bond Order": []}
OVITO_ALIASES = {"batom1": "Particle Identifiers.A", "batom2": "Particle Identifiers.B",
                 "btype": "Bond Type", "dist": "Length"}

# the 14 event columns of fix beam/break in the order of doc/fix_beam_break.rst, named
CRACK_COLUMNS = ["step", "time", "ParticleIdentifiers.A", "ParticleIdentifiers.B", "mechanism", "x", "y",
                 "strain", "phi_i", "phi_j", "eps_d", "measure", "N", "energy"]


def ovito_property(column):
    """The standard bond property OVITO maps a column name to ("Name" or "Name.C"), or None."""
    key = column.lower()
    if key in OVITO_ALIASES:
        return OVITO_ALIASES[key]
    for name, comps in OVITO_BOND_PROPERTIES.items():
        bare = name.replace(" ", "").lower()
        if key == bare and not comps:
            return name
        for c in comps:
            if key == f"{bare}.{c.lower()}":
                return f"{name}.{c}"
    return None


def snapshots(path):
    """[(label, count, columns, rows)] of a dump local file, from its ITEM lines."""
    lines, out, k = path.read_text().splitlines(), [], 0
    while k < len(lines):
        m = re.fullmatch(r"ITEM: NUMBER OF (\S+)", lines[k])
        if not m:
            k += 1
            continue
        label, count = m.group(1), int(lines[k + 1])
        k = next(i for i in range(k, len(lines)) if lines[i].startswith("ITEM: " + label + " "))
        cols = lines[k].split()[2:]
        rows = [l.split() for l in lines[k + 1:k + 1 + count]]
        out.append((label, count, cols, rows))
        k += 1 + count
    return out


def check_ovito_bonds(path, bonds, expect_cols):
    """Every snapshot: label BONDS, the expected columns, IDs of beams of the data file."""
    snaps = snapshots(path)
    assert snaps, path
    for label, count, cols, rows in snaps:
        assert label == "BONDS", (path, label)
        assert cols == expect_cols, (path, cols)
        assert len(set(c.lower() for c in cols)) == len(cols)
        mapped = [ovito_property(c) for c in cols]
        ia, ib = mapped.index("Particle Identifiers.A"), mapped.index("Particle Identifiers.B")
        # no other column is taken for a standard property by accident
        assert all(m in (None, "Bond Type") for k, m in enumerate(mapped) if k not in (ia, ib)), mapped
        assert len(rows) == count and all(len(r) == len(cols) for r in rows)
        for r in rows:
            a, b = int(r[ia]), int(r[ib])
            assert (min(a, b), max(a, b)) in bonds, (path, r)
    return snaps


def data_bonds(path):
    text = path.read_text()
    sec = text.split("\nBonds")[1].split("\n\n", 2)[1]
    return {(min(int(w[2]), int(w[3])), max(int(w[2]), int(w[3]))) for w in (l.split() for l in sec.splitlines())}


def test_parser_knows_the_documented_names():
    """The mapping rule itself, on the documented examples (and names that must not map)."""
    assert ovito_property("BondType") == "Bond Type"
    assert ovito_property("ParticleIdentifiers.A") == "Particle Identifiers.A"
    assert ovito_property("particleidentifiers.b") == "Particle Identifiers.B"
    assert ovito_property("batom1") == "Particle Identifiers.A"
    for name in ("atom1", "atom2", "f_brk[3]", "c_bat[1]", "strain", "mechanism", "x", "N", "energy"):
        assert ovito_property(name) is None, name


def test_decks_use_the_shared_crack_header():
    """The decks' dumps (series: examples/common/output_frames.lmp and output_final.lmp, which both
    decks include) are written with the one header."""
    header = (REPO / "examples" / "common" / "crack_columns.lmp").read_text()
    m = re.search(r'^variable crack_header string "([^"]*)"', header, re.M)
    words = m.group(1).split()
    assert words[:2] == ["label", "BONDS"]
    named = dict(zip(map(int, words[3::3]), words[4::3]))
    assert words[2::3] == ["colname"] * 14 and [named[i] for i in range(1, 15)] == CRACK_COLUMNS
    frames = (REPO / "examples" / "common" / "output_frames.lmp").read_text()
    assert "include ${common}/crack_columns.lmp" in frames
    assert re.search(r"^dump_modify cracks .*\$\{crack_header\}", frames, re.M)
    final = (REPO / "examples" / "common" / "output_final.lmp").read_text()
    assert re.search(r'^  "write_dump all local \S*cracks\.\*\.dump f_brk\[\*\] modify .*\$\{crack_header\}', final, re.M)
    # the beams dump is dump beam with its default (OVITO) header; without the package's
    # dump styles (the plugin) dump local of the same values under the same header
    cols = re.search(r'^variable frame_beam_cols string "([^"]*)"', frames, re.M)[1].split()
    assert cols[:2] == ["atom1", "atom2"]
    assert re.search(r'"dump beams lattice beam \$\{frame_every\} out/beams\.\*\.dump \$\{frame_beam_cols\}"', frames)
    assert not re.search(r"^dump_modify beams .*(colname|label)", frames, re.M)
    assert "include ${common}/beam_columns.lmp" in frames
    beam_header = (REPO / "examples" / "common" / "beam_columns.lmp").read_text()
    local = re.search(r'^variable frame_beam_header string "([^"]*)"', beam_header, re.M)[1].split()
    assert local[:2] == ["label", "BONDS"] and local[2::3] == ["colname"] * len(cols)
    assert local[4::3] == ["ParticleIdentifiers.A", "ParticleIdentifiers.B", *cols[2:]]
    assert '"dump_modify beams ${frame_beam_header}"' in frames
    for deck in (REPO / "examples" / "common" / "tension.lmp", REPO / "examples" / "nail" / "in.nail"):
        text = deck.read_text()
        assert "include ${common}/output_frames.lmp" in text and "include ${common}/output_final.lmp" in text, deck
        assert not re.search(r"^dump ", text, re.M), deck
    assert re.search(r"^write_dump all local \S*cracks\.final\.dump f_brk\[\*\] modify \$\{crack_header\}",
                     final, re.M)


def test_beam_and_crack_dumps_open_in_ovito(tmp_path):
    data, js = C.specimen("rt", "rt_ovito", ["--length", "0.8", "--width", "0.4", "--notch-depth", "0.1"],
                          workdir=tmp_path)
    out = tmp_path / "out"
    out.mkdir()
    # the examples' scene (tension.lmp dumps the cracks with the shared header), pulled
    # fast so that beams break within the run; the final files written here
    deck = C.scene_deck(data, js, 2000, thermo=1000, dump_every=1000, dump_buffer_no=False,
                        var=dict(vel=20.0, t_ramp=0.001))
    deck += f"\nwrite_dump all local {out.name}/cracks.final.dump f_brk[*] modify ${{crack_header}}\n"
    deck += f"write_dump lattice beam {out.name}/beams.final.dump atom1 atom2 type energy N\n"
    assert "crack_header" in deck
    run_lmp(deck, tmp_path)
    bonds = data_bonds(data)
    beams = sorted(out.glob("beams.*.dump"))
    assert len(beams) == 4
    for p in beams:
        cols = ["ParticleIdentifiers.A", "ParticleIdentifiers.B"] + (
            ["BondType", "energy", "N"] if "final" in p.name else ["strain", "phi_i", "phi_j", "N"])
        check_ovito_bonds(p, bonds, cols)
    nbroken = 0
    for p in sorted(out.glob("cracks.*.dump")):
        for _, count, cols, rows in check_ovito_bonds(p, bonds, CRACK_COLUMNS):
            assert all(r[4] in ("1", "2") for r in rows)
            nbroken = max(nbroken, count)
    assert nbroken > 5, "no beam broke: the cracks dump is not exercised"
    # the type column maps to Bond Type and holds the lattice's (positive) bond types
    final = snapshots(out / "beams.final.dump")[-1]
    assert ovito_property(final[2][2]) == "Bond Type" and min(int(r[2]) for r in final[3]) >= 1
