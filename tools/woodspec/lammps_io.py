"""LAMMPS data and dump files of WOODBEAM (atom_style bpm/sphere, 2d): the one reader and
writer used by the specimen tool, the examples' scripts, the benchmarks and the tests.

* write_data(fh, ...): a data file (optional Bond Coeffs, Atoms # bpm/sphere, Bonds);
* read_data(path): header counts, box, and every section as a numpy array;
* read_dump(path): the snapshots of a `dump custom` (per atom) or `dump local` (per
  entry) file, any label word (ATOMS, ENTRIES, BONDS, ...), columns by position;
* read_events(path): the last snapshot of a fix beam/break crack dump (see events.py);
* trajectory_files(folder, family) / read_trajectory(...): the frames of one dump family
  (<family>.<step>.dump) in step order, the files OVITO takes as one trajectory.

Readers convert each section or snapshot with one numpy call (no per-row Python).
"""
import io
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .events import EVENT_COLUMNS

# ----------------------------------------------------------------------------- writing


def _rows(fmt, *cols):
    """Format rows (column-wise Python lists) with ``fmt``; one string per row."""
    return [fmt % row for row in zip(*cols)]


def write_data(fh, title, box, pos, diameter, density, bonds=None, bond_type=None, atom_type=None,
               atom_types=1, bond_types=None, coeffs=None, coeff_style="timoshenko", tilt=None,
               fmt="%.17g", coeff_fmt="%.10g", chunk=500000, molecule=None, image=None):
    """Write an ``atom_style bpm/sphere`` data file (2d: z = 0, box z = [-0.5, 0.5]) to the
    text stream ``fh``.

    ``box`` = (xlo, xhi, ylo, yhi); ``pos`` (n, 2); ``bonds`` (m, 2) 0-based atom indices
    (IDs are written 1-based, in this order); ``diameter``, ``density``, ``atom_type``
    (default 1), ``bond_type`` (default 1) and ``molecule`` (default 1) are scalars or per-row arrays; ``coeffs``
    (k, c) the optional Bond Coeffs rows of type 1..k; ``tilt``: the xy tilt factor of a
    triclinic box; ``image`` (n, 2) the optional image flags ix iy of the atoms (the data file's
    unwrapped coordinates x + image x box length are the beams' intended vectors, see
    bond_style timoshenko reference). Floats of the atoms and the box use ``fmt``, coefficients
    ``coeff_fmt``."""
    pos = np.asarray(pos, float)
    n = len(pos)
    bonds = np.zeros((0, 2), np.int64) if bonds is None else np.asarray(bonds, np.int64)
    m = len(bonds)
    bt = np.broadcast_to(np.asarray(1 if bond_type is None else bond_type, np.int64), (m,))
    nbt = bond_types or (int(bt.max()) if m else 1)
    xlo, xhi, ylo, yhi = box
    fh.write(f"{title}\n\n{n} atoms\n{m} bonds\n{atom_types} atom types\n{nbt} bond types\n\n")
    fh.write(f"{fmt % xlo} {fmt % xhi} xlo xhi\n{fmt % ylo} {fmt % yhi} ylo yhi\n-0.5 0.5 zlo zhi\n")
    if tilt is not None:
        fh.write(f"{fmt % tilt} 0 0 xy xz yz\n")
    if coeffs is not None:
        coeffs = np.atleast_2d(np.asarray(coeffs, float))
        fh.write(f"\nBond Coeffs # {coeff_style}\n\n")
        rows = _rows("%d" + (" " + coeff_fmt) * coeffs.shape[1], range(1, len(coeffs) + 1), *coeffs.T.tolist())
        fh.write("\n".join(rows) + "\n")
    fh.write("\nAtoms # bpm/sphere\n\n")
    at = np.broadcast_to(np.asarray(1 if atom_type is None else atom_type, np.int64), (n,))
    dia = np.broadcast_to(np.asarray(diameter, float), (n,))
    rho = np.broadcast_to(np.asarray(density, float), (n,))
    mol = np.broadcast_to(np.asarray(1 if molecule is None else molecule, np.int64), (n,))
    cols = [range(1, n + 1), mol.tolist(), at.tolist(), dia.tolist(), rho.tolist(), pos[:, 0].tolist(),
            pos[:, 1].tolist()]
    row = f"%d %d %d {fmt} {fmt} {fmt} {fmt} 0"
    if image is not None:
        img = np.broadcast_to(np.asarray(image, np.int64), (n, 2))
        cols += [img[:, 0].tolist(), img[:, 1].tolist()]
        row += " %d %d 0"
    rows = _rows(row, *cols)
    fh.write("\n".join(rows))
    del rows
    fh.write("\n")
    if m:
        fh.write("\nBonds\n\n")
    for s in range(0, m, chunk):        # bounded memory for the text of 1e6+ bonds
        b = bonds[s:s + chunk] + 1
        rows = _rows("%d %d %d %d", range(s + 1, s + len(b) + 1), bt[s:s + chunk].tolist(),
                     b[:, 0].tolist(), b[:, 1].tolist())
        fh.write("\n".join(rows) + "\n")


# ----------------------------------------------------------------------------- data files

_COUNTS = {"atoms": "natoms", "bonds": "nbonds", "atom types": "atom_types", "bond types": "bond_types"}
# section name -> header count that gives its number of rows
_SECTION_ROWS = {"Atoms": "natoms", "Velocities": "natoms", "Bonds": "nbonds", "Masses": "atom_types",
                 "Bond Coeffs": "bond_types"}


def _table(lines, dtype=float):
    """One numpy call for rows of equal length (comments after '#' removed; numpy's C
    parser, the same doubles as float() of each word)."""
    if not lines:
        return np.zeros((0, 0), np.int64 if dtype is int else float)
    try:
        out = np.loadtxt(io.StringIO("\n".join(lines)), dtype=float, comments="#", ndmin=2)
    except ValueError as e:
        raise ValueError(f"rows of different lengths in a data-file section ({e})") from None
    if len(out) != len(lines):
        raise ValueError("blank or comment-only rows in a data-file section")
    return out.astype(np.int64) if dtype is int else out


def read_data(path):
    """A LAMMPS data file as a dict: the header counts natoms, nbonds, atom_types,
    bond_types (when present), xbox/ybox/zbox (lo, hi) and tilt (xy, xz, yz) if triclinic;
    per section: ``atoms`` (n, k) float (bpm/sphere: id mol type diameter density x y z
    [image flags]), ``bonds`` (m, 4) int64 (id type atom1 atom2), ``velocities``,
    ``masses``, ``bond_coeffs`` (float); ``<section>_header`` keeps the section's line
    (e.g. 'Atoms # bpm/sphere'). Sections without a count (e.g. Pair Coeffs) are skipped."""
    with open(path) as fh:
        lines = fh.read().split("\n")
    out = {}
    i = 1                                   # line 1 is the title
    while i < len(lines):
        s = lines[i].split("#", 1)[0].strip()
        if s and s[0].isalpha():
            break
        i += 1
        v = s.split()
        for key, name in _COUNTS.items():
            if len(v) == len(key.split()) + 1 and " ".join(v[1:]) == key:
                out[name] = int(v[0])
        for ax in "xyz":
            if v[2:] == [f"{ax}lo", f"{ax}hi"]:
                out[f"{ax}box"] = (float(v[0]), float(v[1]))
        if v[3:] == ["xy", "xz", "yz"]:
            out["tilt"] = tuple(float(t) for t in v[:3])
    while i < len(lines):
        head = lines[i].split("#", 1)[0].strip()
        i += 1
        if not head:
            continue
        key = _SECTION_ROWS.get(head)
        if key is None or key not in out:
            raise ValueError(f"{path}: section '{head}' not understood")
        j = i
        while j < len(lines) and not lines[j].strip():
            j += 1                          # the blank line after the section name
        rows = lines[j:j + out[key]]
        name = head.lower().replace(" ", "_")
        out[name + "_header"] = lines[i - 1].strip()
        out[name] = _table(rows, int if head == "Bonds" else float)
        i = j + out[key]
    return out


def atom_positions(data):
    """(max ID + 1, 2) array of the x, y of each atom ID (row = ID) of a bpm/sphere data
    file (path or read_data dict)."""
    d = read_data(data) if not isinstance(data, dict) else data
    at = d["atoms"]
    pos = np.full((int(at[:, 0].max()) + 1, 2), np.nan)
    pos[at[:, 0].astype(np.int64)] = at[:, 5:7]
    return pos


# ----------------------------------------------------------------------------- dump files

@dataclass
class Snapshot:
    """One snapshot of a dump file: its step, the label word of the rows (ATOMS for dump
    custom, ENTRIES for dump local unless relabelled), the column names of the header,
    the box bounds (3, 2+) and the rows (n, ncol) as floats."""
    step: int
    label: str
    columns: list
    box: np.ndarray
    data: np.ndarray = field(repr=False)

    def column(self, name):
        return self.data[:, self.columns.index(name)]


def _snapshot(lines, k):
    """Parse the snapshot whose 'ITEM: TIMESTEP' line is lines[k]; (Snapshot, next k)."""
    step, count, box = None, None, None
    while True:
        item = lines[k][6:].strip()         # after 'ITEM: '
        if item.startswith("TIMESTEP"):
            step = int(lines[k + 1])
            k += 2
        elif item.startswith("NUMBER OF"):
            count = int(lines[k + 1])
            k += 2
        elif item.startswith("BOX BOUNDS"):
            box = np.array([ln.split() for ln in lines[k + 1:k + 4]], dtype=float)
            k += 4
        elif item.startswith(("TIME", "UNITS")):
            k += 2
        else:                               # 'ITEM: <LABEL> col1 col2 ...': the rows follow
            words = item.split()
            rows = lines[k + 1:k + 1 + count]
            ncol = len(words) - 1
            flat = np.array(" ".join(rows).split(), dtype=float)
            data = flat.reshape(count, ncol) if count else np.zeros((0, ncol))
            return Snapshot(step, words[0], words[1:], box, data), k + 1 + count


def read_dump(path, last=False):
    """The snapshots of a LAMMPS dump file (custom or local), in file order; ``last``:
    only the last one (None if the file has none)."""
    with open(path) as fh:
        lines = fh.read().split("\n")
    starts = [k for k, ln in enumerate(lines) if ln.startswith("ITEM: TIMESTEP")]
    if last:
        return _snapshot(lines, starts[-1])[0] if starts else None
    return [_snapshot(lines, k)[0] for k in starts]


def trajectory_files(folder, family):
    """The files <family>.<step>.dump of folder (one frame each) in step order: what OVITO's
    file-sequence pattern <family>.*.dump takes as one trajectory (its * matches digits
    only, so <family>.final.dump is not one of them)."""
    files = [p for p in Path(folder).glob(f"{family}.*.dump") if p.name[len(family) + 1:-5].isdigit()]
    return sorted(files, key=lambda p: int(p.name[len(family) + 1:-5]))


def read_trajectory(folder, family):
    """The snapshots of one dump family in step order (see trajectory_files)."""
    return [snap for p in trajectory_files(folder, family) for snap in read_dump(p)]


def read_events(path):
    """(n, 14) array of the last snapshot of a crack dump (dump local of fix beam/break's
    f_ID[*]; columns in events.EVENT_COLUMNS order, whatever the header names them)."""
    snap = read_dump(path, last=True)
    ncol = len(EVENT_COLUMNS)
    if snap is None:
        return np.zeros((0, ncol))
    if snap.data.shape[1] != ncol:
        raise ValueError(f"{path}: {snap.data.shape[1]} columns, a crack dump has {ncol}")
    return snap.data
