"""LAMMPS data file (atom_style bpm/sphere, units micro, dimension 2) and JSON
sidecar writers and atomic file output (the file formats: lammps_io)."""
import contextlib
import json
import os
import tempfile

import numpy as np

from . import lammps_io
from .deck_vars import deck_vars
from .lammps_io import read_data  # noqa: F401  (woodspec.read_data)
from .plot import plot_specimen

FMT = "%.10g"       # bond coefficients
FMT_X = "%.12g"     # atoms (diameter, density, x, y) and box: 1e-8 um at 10 mm


def write_data(spec, fh):
    """Write the specimen as a LAMMPS data file to the text stream ``fh``."""
    p = spec.params
    (xlo, xhi), (ylo, yhi) = spec.box
    nt = len(spec.type_w)
    coeffs = np.column_stack([np.full(nt, p.Ec), spec.type_w, np.full(nt, p.depth_um), np.full(nt, p.Gc)])
    title = (f"LAMMPS data file: WOODBEAM specimen ({spec.meta['tool']}) preset {p.preset} "
             f"beta {FMT % p.beta_deg} periodic {int(p.periodic)}")
    lammps_io.write_data(fh, title, (xlo, xhi, ylo, yhi), spec.pos, 2.0 * spec.radius, spec.lammps_density,
                         bonds=spec.bonds, bond_type=spec.btype, atom_type=spec.atype, atom_types=3,
                         bond_types=nt, coeffs=coeffs, fmt=FMT_X, coeff_fmt=FMT, molecule=spec.molecule)


def json_text(spec):
    return json.dumps(spec.meta, indent=1, allow_nan=False) + "\n"


@contextlib.contextmanager
def atomic_outputs(paths):
    """Yield temporary paths next to each target; rename them into place only if the
    block finishes without an exception (otherwise remove them)."""
    tmps = []
    try:
        for path in paths:
            d = os.path.dirname(os.path.abspath(path))
            fd, tmp = tempfile.mkstemp(prefix="." + os.path.basename(path) + ".", suffix=".tmp", dir=d)
            os.close(fd)
            tmps.append(tmp)
        yield tmps
        for tmp, path in zip(tmps, paths):
            os.chmod(tmp, 0o644)
            os.replace(tmp, path)
        tmps = []
    finally:
        for tmp in tmps:
            with contextlib.suppress(OSError):
                os.unlink(tmp)


def write_outputs(spec, data_path, json_path=None, png_path=None, vars_path=None):
    """Write the data file, JSON sidecar, the decks' include file of its variables
    (deck_vars.py; needs the sidecar) and optional PNG atomically."""
    if vars_path and not json_path:
        raise ValueError("write_outputs: the deck variables need the JSON sidecar")
    paths = [data_path] + [q for q in (json_path, vars_path, png_path) if q]
    with atomic_outputs(paths) as tmps:
        with open(tmps[0], "w") as fh:
            write_data(spec, fh)
        i = 1
        if json_path:
            text = json_text(spec)
            with open(tmps[i], "w") as fh:
                fh.write(text)
            i += 1
        if vars_path:
            with open(tmps[i], "w") as fh:
                fh.write(deck_vars(json.loads(text), os.path.basename(json_path)))
            i += 1
        if png_path:
            plot_specimen(spec, tmps[i], fmt="png")
