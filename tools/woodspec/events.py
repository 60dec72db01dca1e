"""The columns of fix beam/break's local array (one row per broken beam; the crack dumps
`dump local ... f_ID[*]`), defined once for every reader and metric.

NAMES are the names of doc/fix_beam_break.rst's column table, in order; the index of a
column is its position (0-based: dump column 1 is index 0). DUMP_NAMES are the column
names the example decks write (examples/common/crack_columns.lmp): the same, except the
two atom IDs, which carry OVITO's names for a bond's atoms. The readers go by position,
not by name. unittest/python/test_lammps_io.py checks both against the doc and the decks.
"""
EVENT_COLUMNS = ("step", "time", "atom1", "atom2", "mechanism", "x", "y", "strain", "phi_i",
                 "phi_j", "eps_d", "measure", "N", "energy")
OVITO_NAMES = {"atom1": "ParticleIdentifiers.A", "atom2": "ParticleIdentifiers.B"}
NAMES = EVENT_COLUMNS
DUMP_NAMES = tuple(OVITO_NAMES.get(n, n) for n in NAMES)
COL = {name: k for k, name in enumerate(NAMES)}

STEP, TIME, ATOM1, ATOM2, MECH = (COL[k] for k in ("step", "time", "atom1", "atom2", "mechanism"))
ATOMS = slice(ATOM1, ATOM2 + 1)         # the two atom IDs
XY = slice(COL["x"], COL["y"] + 1)      # the beam midpoint
RUPTURE, PEEL = 1, 2                    # values of the mechanism column
