"""Specimen parameters: the presets, Params (defaults, units) and their resolution and
checks; every bad value is a SpecimenError with a one-line message.

Internal units: micrometre, picogram, microsecond (LAMMPS ``units micro``).
"""
from dataclasses import dataclass, replace
import math

from .errors import SpecimenError
from .graded import validate_graded
from .lattice import HexLattice
from .rings import RingFunction, DEFAULT_RING, calibrate

KGM3 = 1.0e-3          # 1 kg/m^3 in pg/um^3
VERSION = "1.0"        # the tool's version: the sidecar's "tool" entry and --version

PRESETS = {
    # name: (length_mm, width_mm, beta_deg, notched, loading_points)
    "block": (1.0, 1.0, 0.0, False, False),
    "rt": (2.4, 1.2, 0.0, True, True),
    "tr": (2.4, 1.2, 90.0, True, True),
    "rt45": (2.4, 1.2, 45.0, True, True),
    "nail": (1.5, 1.5, 0.0, False, False),
}
NOTCH_DEFAULT = (0.3, 0.05)   # depth, width (mm) at size "default"
SIZE_FACTOR = {"default": 1.0, "large": 2.5}


@dataclass
class Params:
    preset: str = "rt"
    size: str = "default"
    length_mm: float = None        # specimen extent along global x (loading axis)
    width_mm: float = None         # extent along global y
    beta_deg: float = None         # angle of R to the global x axis
    periodic: bool = False
    notch_depth_mm: float = None
    notch_width_mm: float = None
    notch_shape: str = "round"     # round | straight
    cell_size_um: float = 30.0     # h + 2 l sin(theta)
    h_over_l: float = 1.5
    theta_deg: float = 12.0
    ring_width_mm: float = 1.0
    ring_tilt_deg: float = 0.0
    ring_phase: float = 0.25       # relative ring position x at the notch tip / specimen centre
    rho_min: float = DEFAULT_RING.rho_min
    ring_a: float = DEFAULT_RING.a
    ring_b: float = DEFAULT_RING.b
    ring_c: float = DEFAULT_RING.c
    calibrate: tuple = None        # (rho_min, rho_max, rho_mean) -> a, c (with ring_b)
    rho_c: float = 1500.0          # cell wall density, kg/m^3
    ntypes: int = 64
    Ec: float = 1.1e7              # pg/(um us^2) = 1e3 Pa  (11 GPa)
    Gc: float = None               # default Ec / 2 (paper: b = 2a)
    depth_um: float = 1.0
    lp_offset: float = 0.1         # loading point distance outside the end face / width
    mass_model: str = "wall"       # wall: rho_c w L depth | cell: overlap-corrected
    max_nodes: int = 4_000_000
    cell_shape: str = "regular"    # regular: one cell (the paper's simplification) | graded (graded.py)
    radial_size_um: tuple = (40.0, 12.0)   # graded: radial cell size at ring start / end
    grips: str = "bonds"           # bonds: tie bonds to the loading points | fix: for fix beam/grip

    @property
    def graded(self):
        return self.cell_shape == "graded"

    def resolved(self):
        """Copy with preset defaults filled in and all values checked."""
        p = replace(self)
        if p.preset not in PRESETS:
            raise SpecimenError(f"unknown preset '{p.preset}' (choose {', '.join(PRESETS)})")
        if p.size not in SIZE_FACTOR:
            raise SpecimenError(f"unknown size '{p.size}' (choose default or large)")
        L0, W0, b0, notched, _ = PRESETS[p.preset]
        f = SIZE_FACTOR[p.size]
        if p.length_mm is None:
            p.length_mm = L0 * f
        if p.width_mm is None:
            p.width_mm = W0 * f
        if p.beta_deg is None:
            p.beta_deg = b0
        if notched:
            if p.notch_depth_mm is None:
                p.notch_depth_mm = NOTCH_DEFAULT[0] * f
            if p.notch_width_mm is None:
                p.notch_width_mm = NOTCH_DEFAULT[1] * f
        elif p.notch_depth_mm is not None or p.notch_width_mm is not None:
            raise SpecimenError(f"a notch is only available for the rt, tr and rt45 presets, not '{p.preset}'")
        if p.Gc is None:
            p.Gc = 0.5 * p.Ec
        if p.calibrate is not None:
            try:
                rf = calibrate(*p.calibrate, b=p.ring_b)
            except ValueError as e:
                raise SpecimenError(f"--calibrate: {e}") from None
            p.rho_min, p.ring_a, p.ring_c = rf.rho_min, rf.a, rf.c
            p.calibrate = tuple(float(v) for v in p.calibrate)
        _validate(p)
        return p


def _finite(name, v):
    if v is None or not math.isfinite(v):
        raise SpecimenError(f"{name} must be a finite number")


def _validate(p):
    for name in ("length_mm", "width_mm", "beta_deg", "cell_size_um", "h_over_l", "theta_deg",
                 "ring_width_mm", "ring_tilt_deg", "ring_phase", "rho_min", "ring_a", "ring_b",
                 "ring_c", "rho_c", "Ec", "Gc", "depth_um", "lp_offset"):
        _finite(name, getattr(p, name))
    if not 0.0 < p.theta_deg < 90.0:
        raise SpecimenError(f"theta must lie in (0, 90) degrees, got {p.theta_deg:g}")
    for name, unit in (("length_mm", "mm"), ("width_mm", "mm"), ("cell_size_um", "um"),
                       ("h_over_l", ""), ("ring_width_mm", "mm"), ("depth_um", "um"),
                       ("rho_c", "kg/m^3"), ("Ec", ""), ("Gc", ""), ("lp_offset", ""),
                       ("rho_min", "kg/m^3")):
        if getattr(p, name) <= 0:
            raise SpecimenError(f"{name.replace('_mm', '').replace('_um', '')} must be positive, "
                                f"got {getattr(p, name):g}{(' ' + unit) if unit else ''}")
    if not 0.0 <= p.ring_phase < 1.0:
        raise SpecimenError(f"ring phase must lie in [0, 1), got {p.ring_phase:g}")
    if not -90.0 < p.ring_tilt_deg < 90.0:
        raise SpecimenError(f"ring tilt must lie in (-90, 90) degrees, got {p.ring_tilt_deg:g}")
    if p.ring_b < 0:
        raise SpecimenError(f"ring exponent b must be >= 0, got {p.ring_b:g}")
    if p.notch_shape not in ("round", "straight"):
        raise SpecimenError(f"notch shape must be round or straight, got '{p.notch_shape}'")
    if p.mass_model not in ("wall", "cell"):
        raise SpecimenError(f"mass model must be wall or cell, got '{p.mass_model}'")
    if not isinstance(p.ntypes, int) or not 1 <= p.ntypes <= 100000:
        raise SpecimenError(f"ntypes must be an integer in [1, 100000], got {p.ntypes}")
    lat = HexLattice.from_cell_size(p.cell_size_um, p.h_over_l, p.theta_deg)
    cell = max(lat.cell_size_t, lat.a1)
    if p.ring_width_mm * 1e3 <= cell:
        raise SpecimenError(f"ring width {p.ring_width_mm:g} mm is not larger than a cell ({cell:.4g} um)")
    for name in ("length_mm", "width_mm"):
        if getattr(p, name) * 1e3 < 3 * cell:
            raise SpecimenError(f"{name[:-3]} {getattr(p, name):g} mm is smaller than 3 cells ({3 * cell:.4g} um)")
    if p.notch_depth_mm is not None:
        d, w = p.notch_depth_mm, p.notch_width_mm
        _finite("notch depth", d)
        _finite("notch width", w)
        if d < 0:
            raise SpecimenError(f"notch depth must not be negative, got {d:g} mm")
        if w <= 0:
            raise SpecimenError(f"notch width must be positive, got {w:g} mm")
        if d > 0:
            if d >= p.width_mm - 2 * cell * 1e-3:
                raise SpecimenError(f"notch depth {d:g} mm leaves no ligament in a {p.width_mm:g} mm wide specimen")
            if w >= p.length_mm - 2 * cell * 1e-3:
                raise SpecimenError(f"notch width {w:g} mm is larger than the specimen length {p.length_mm:g} mm")
            if p.notch_shape == "round" and d < 0.5 * w:
                raise SpecimenError(f"a round notch needs depth >= width/2 ({0.5 * w:g} mm), got {d:g} mm")
    if p.cell_shape not in ("regular", "graded"):
        raise SpecimenError(f"cell shape must be regular or graded, got '{p.cell_shape}'")
    if p.grips not in ("bonds", "fix"):
        raise SpecimenError(f"grips must be bonds or fix, got '{p.grips}'")
    if p.graded:
        validate_graded(p)
    if p.periodic:
        if p.preset != "block":
            raise SpecimenError("--periodic is only available for the block preset")
        if p.beta_deg not in (0.0, 90.0):
            raise SpecimenError(f"a periodic block needs beta 0 or 90, got {p.beta_deg:g}")
        if p.ring_tilt_deg != 0.0:
            raise SpecimenError("a periodic block needs ring tilt 0")
    rf = RingFunction(p.rho_min, p.ring_a, p.ring_b, p.ring_c)
    lo, hi = rf.extremes()
    if lo <= 0:
        raise SpecimenError(f"ring function reaches a non-positive density ({lo:g} kg/m^3)")
    rmax = lat.rho_rel_valid_max * p.rho_c
    if hi >= rmax and not p.graded:
        raise SpecimenError(f"ring function reaches {hi:.4g} kg/m^3, above the densest hexagonal cell "
                            f"({rmax:.4g} kg/m^3 for rho_c = {p.rho_c:g})")
    est = 2.0 * p.length_mm * p.width_mm * 1e6 / lat.cell_area
    if est > p.max_nodes:
        raise SpecimenError(f"specimen would have ~{est:.3g} nodes, more than --max-nodes {p.max_nodes}")
