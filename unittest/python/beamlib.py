"""Small helpers for the bond_style timoshenko tests.

* honeycomb lattices (finite patch or periodic box) from the specimen tool's
  generator, Gibson--Ashby convention: x1 = x perpendicular to the ``h`` walls, x2 = y
  along them;
* ``atom_style bpm/sphere`` data files through woodspec.lammps_io (``Atoms # bpm/sphere``
  lines are ``id mol type diameter density x y z``; LAMMPS sets
  rmass = density * 4/3 pi r^3);
* the common input header and helpers that drive an in-process LAMMPS
  instance (set positions/rotations, evaluate energy, forces and torques).

Units are LAMMPS ``micro`` (um, pg, us): a pressure unit is 1e3 Pa.
"""
import math

import numpy as np

from woodspec.lammps_io import write_data as write_lammps_data
from woodspec.lattice import HexLattice

# --- lattices -------------------------------------------------------------


def honeycomb(nx, ny, l, h=None, theta_deg=30.0, periodic=False):
    """Honeycomb of nx x ny rectangular periods (4 nodes, 6 walls each): the specimen
    tool's lattice (woodspec.HexLattice.patch), h walls along y, l walls at theta to x.

    Period: 2 l cos(theta) along x, 2 (h + l sin(theta)) along y.
    Returns dict(pos (n,2), bonds (m,2) 0-based, kind (m,) 0 = h wall, 1 = l wall,
    box (xlo, xhi, ylo, yhi): the periodic box, or the nodes' extent + l, a=(ax, ay)).
    """
    h = l if h is None else h
    lat = HexLattice(h=h, l=l, theta=math.radians(theta_deg))
    pos, bonds, kind = lat.patch(0, nx, 0, ny, periodic=periodic)
    if periodic:
        box = (0.0, nx * lat.a1, 0.0, ny * lat.a2)
    else:
        box = (pos[:, 0].min() - l, pos[:, 0].max() + l, pos[:, 1].min() - l, pos[:, 1].max() + l)
    # periodic: the walls wrap around the box (no image flags make them all short)
    return dict(pos=pos, bonds=bonds, kind=kind.astype(int), box=box, a=(lat.a1, lat.a2), l=l, h=h,
                theta=lat.theta, reference="minimum_image" if periodic else None)


def chain(n, L, angle_deg=0.0, origin=(0.0, 0.0)):
    """n beams of length L in a straight line (n + 1 nodes)."""
    e = np.array([math.cos(math.radians(angle_deg)), math.sin(math.radians(angle_deg))])
    pos = np.asarray(origin) + np.outer(np.arange(n + 1) * L, e)
    bonds = np.array([(i, i + 1) for i in range(n)], dtype=int)
    return dict(pos=pos, bonds=bonds, kind=np.zeros(n, int))


# --- data files -----------------------------------------------------------


def write_data(path, pos, bonds, box, diameter=1.0, density=1.0, bond_types=None,
               tilt=None, nbondtypes=None, comment="WOODBEAM test lattice", image=None):
    """Write an ``atom_style bpm/sphere`` data file (woodspec.lammps_io.write_data, all
    digits). ``pos`` (n,2), ``bonds`` (m,2) 0-based; ``diameter`` and ``density`` scalars
    or per-atom arrays; ``tilt``: the xy tilt factor of a triclinic box; ``image`` (n,2)
    image flags."""
    with open(path, "w") as fh:
        write_lammps_data(fh, f"# {comment}", box, pos, diameter, density, bonds=bonds, bond_type=bond_types,
                          bond_types=nbondtypes, tilt=tilt, image=image)


def header(data, coeffs="1 1000.0 0.2 1.0", boundary="f f p", newton="on", extra="", reference=None):
    """Input lines up to the bond coefficients. ``coeffs``: one or a list of
    ``bond_coeff`` argument strings; ``reference``: the bond style's keyword (None: default)."""
    if isinstance(coeffs, str):
        coeffs = [coeffs]
    lines = ["units micro", "dimension 2", f"boundary {boundary}", "atom_style bpm/sphere",
             "atom_modify map array sort 0 0.0", f"newton on {newton}", "comm_modify vel yes",
             f"read_data {data}", bond_style(reference)]
    lines += [f"bond_coeff {c}" for c in coeffs]
    lines += ["thermo_style custom step ebond pe press pxx pyy pxy", "thermo_modify norm no format float %.17g",
              extra]
    return "\n".join(lines) + "\n"


def bond_style(reference=None):
    """The bond_style line; ``reference`` image | minimum_image (a periodic lattice whose
    walls wrap around the box: honeycomb(periodic=True)["reference"])."""
    return "bond_style timoshenko" + (f" reference {reference}" if reference else "")


def stiffness_constants(E, w, depth, L, G=None):
    """(ka, kb, kc, Phi) exactly as documented (A = w depth, I = depth w^3/12)."""
    G = 0.5 * E if G is None else G
    A, I = w * depth, depth * w ** 3 / 12.0
    Phi = 12.0 * E * I / (G * A * L * L)
    return (E * A / L, E * I * (4 + Phi) / (L * (1 + Phi)), E * I * (2 - Phi) / (L * (1 + Phi)), Phi)


# --- in-process LAMMPS driving ------------------------------------------


def quat_z(theta):
    """Quaternions (n, 4) of rotations by theta about z."""
    theta = np.asarray(theta, float)
    q = np.zeros(theta.shape + (4,))
    q[..., 0] = np.cos(0.5 * theta)
    q[..., 3] = np.sin(0.5 * theta)
    return q


def theta_of_quat(q):
    q = np.asarray(q, float).reshape(-1, 4)
    return 2.0 * np.arctan2(q[:, 3], q[:, 0])


class Driver:
    """Thin wrapper of an in-process LAMMPS instance with atoms 1..n."""

    def __init__(self, L):
        self.L = L
        self.n = int(L.get_natoms())

    def _gather(self, name, count):
        return np.array(self.L.gather_atoms(name, 1, count)[:], float).reshape(self.n, count)

    def _scatter(self, name, count, arr):
        import ctypes
        flat = np.ascontiguousarray(np.asarray(arr, float).reshape(self.n * count))
        c = (ctypes.c_double * (self.n * count))(*flat)
        self.L.scatter_atoms(name, 1, count, c)

    def positions(self):
        return self._gather("x", 3)[:, :2]

    def thetas(self):
        return theta_of_quat(self._gather("quat", 4))

    def set_state(self, pos=None, theta=None, quat=None):
        if pos is not None:
            x = self._gather("x", 3)
            x[:, :2] = pos
            self._scatter("x", 3, x)
        if theta is not None:
            quat = quat_z(theta)
        if quat is not None:
            self._scatter("quat", 4, quat)

    def evaluate(self):
        """run 0; returns (bond energy, forces (n,2), torques (n,))."""
        self.L.command("run 0 post no")
        e = self.L.get_thermo("ebond")
        f = self._gather("f", 3)
        t = self._gather("torque", 3)
        return e, f[:, :2].copy(), t[:, 2].copy()

    def energy_at(self, pos, theta):
        self.set_state(pos=pos, theta=theta)
        self.L.command("run 0 post no")
        return self.L.get_thermo("ebond")


def start(lammps_py, tmp_path, lat, coeffs, boundary="f f p", newton="on", diameter=None,
          density=1.0, extra="", tilt=None, bond_types=None):
    """Write ``lat`` to a data file, create an instance, store the reference (run 0).
    ``lat`` may hold ``image`` (n,2) image flags and ``reference`` (bond_style keyword)."""
    data = tmp_path / "data.lat"
    box = lat.get("box")
    if box is None:
        p = lat["pos"]
        m = 2.0 * max(np.ptp(p[:, 0]), np.ptp(p[:, 1]), 1.0)
        box = (p[:, 0].min() - m, p[:, 0].max() + m, p[:, 1].min() - m, p[:, 1].max() + m)
    dia = diameter if diameter is not None else 0.25 * lat.get("l", 1.0)
    write_data(data, lat["pos"], lat["bonds"], box, diameter=dia, density=density, tilt=tilt,
               bond_types=bond_types, image=lat.get("image"))
    L = lammps_py()
    L.commands_string(header(data, coeffs, boundary=boundary, newton=newton, extra=extra,
                             reference=lat.get("reference")))
    L.command("run 0 post no")
    return Driver(L)
