"""The columns of fix beam/break's local array (one row per broken beam; the crack dumps
`dump local ... f_ID[*]`), defined once for every reader and metric.

EVENT_COLUMNS lists (name, words of doc/fix_beam_break.rst that describe the column);
the index of a column is its position (0-based: dump column 1 is index 0). The names
are those the example decks give the columns (dump_modify colname); the readers do not
rely on them. unittest/python/test_events.py checks this table against the fix's
documentation and the decks.
"""
EVENT_COLUMNS = (
    ("step", "step"),
    ("time", "time"),
    ("atom1", "ID of atom i (lower)"),
    ("atom2", "ID of atom j"),
    ("mechanism", "mechanism (1 = rupture, 2 = peel)"),
    ("x", "x and y"),
    ("y", "y of the beam midpoint"),
    ("strain", "strain"),
    ("phi_i", r":math:`\phi_i`"),
    ("phi_j", r":math:`\phi_j`"),
    ("eps_d", r"threshold :math:`\varepsilon_d`"),
    ("measure", "measure at failure"),
    ("N", "axial force *N*"),
    ("energy", "energy released"),
)
NAMES = tuple(name for name, _ in EVENT_COLUMNS)
COL = {name: k for k, name in enumerate(NAMES)}

STEP, TIME, ATOM1, ATOM2, MECH = (COL[k] for k in ("step", "time", "atom1", "atom2", "mechanism"))
ATOMS = slice(ATOM1, ATOM2 + 1)         # the two atom IDs
XY = slice(COL["x"], COL["y"] + 1)      # the beam midpoint
RUPTURE, PEEL = 1, 2                    # values of the mechanism column
