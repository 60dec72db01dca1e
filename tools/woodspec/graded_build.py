"""build() of the ring-graded cell shape (graded.py): the stages of specimen.build with
the graded lattice's patch, per-wall geometry, thickness and masses."""
import math

import numpy as np

from .graded import graded_lattice_of
from .graded_walls import cell_densities, solve_ring_walls
from .lattice import HexLattice, hex_relative_density, rotation
from .rings import RingFunction
from .specimen import (KGM3, Outline, Specimen, SpecimenError, _Patch, _attach_loading_points, _lump, tie_bond_length,
                       _node_box, _quantised_grading, _summary, _wall_ring_position, prune)


def _interface_offset(p, outline, beta):
    """Lattice x1 of a ring interface (the lattice origin is the outline centre)."""
    origin = outline.tip if outline.notch_depth > 0 else outline.center
    n = np.array([math.cos(beta), math.sin(beta)])
    return -p.ring_phase * p.ring_width_mm * 1e3 - float((outline.center - origin) @ n)


def _rotated_patch(p, g, beta):
    L, W = p.length_mm * 1e3, p.width_mm * 1e3
    nd = (p.notch_depth_mm or 0.0) * 1e3
    nw = (p.notch_width_mm or 0.0) * 1e3
    outline = Outline(L, W, nd, nw if nd > 0 else 0.0, p.notch_shape)
    C, Rm = outline.center, rotation(beta)
    lc = (np.array([[0, 0], [L, 0], [L, W], [0, W]], float) - C) @ Rm
    x_if = _interface_offset(p, outline, beta)
    r0 = math.floor((lc[:, 0].min() - x_if) / g.W) - 1
    r1 = math.ceil((lc[:, 0].max() - x_if) / g.W) + 1
    j0 = math.floor(lc[:, 1].min() / g.a2) - 1
    j1 = math.ceil(lc[:, 1].max() / g.a2) + 1
    lpos, walls, kind, cols = g.patch(r0 * g.N, r1 * g.N, j0, j1)
    lpos[:, 0] += x_if
    gpos = lpos @ Rm.T + C
    keep = (lpos[:, 0] > lc[:, 0].min() - 2 * g.W / g.N * 4) & (lpos[:, 0] < lc[:, 0].max() + 8 * g.W / g.N)
    node_ok = outline.inside(gpos) & keep
    wall_ok = np.ones(len(walls), bool)
    if outline.notch_depth > 0:
        wall_ok = ~outline.segment_hits_notch(gpos[walls[:, 0]], gpos[walls[:, 1]])
    patch = _Patch(outline, gpos, walls, kind, node_ok, wall_ok, g.W, None,
                   (int((r1 - r0) * g.N), int(j1 - j0)), [])
    patch.cols = cols
    return patch


def _periodic_patch(p, g):
    """Whole rings along R and whole T periods in a periodic box (beta 0 or 90)."""
    L, W = p.length_mm * 1e3, p.width_mm * 1e3
    LR, LT = (L, W) if p.beta_deg == 0.0 else (W, L)
    n_rings = max(1, round(LR / g.W))
    n2 = max(2, round(LT / g.a2))
    LR, LT = n_rings * g.W, n2 * g.a2
    lpos, walls, kind, cols = g.patch(0, n_rings * g.N, 0, n2, periodic=True)
    outline = Outline(LR, LT) if p.beta_deg == 0.0 else Outline(LT, LR)
    # ring interface at relative position -phase from the box centre (as specimen._grade)
    lpos[:, 0] = np.mod(lpos[:, 0] + 0.5 * LR - p.ring_phase * g.W, LR)
    gpos = lpos if p.beta_deg == 0.0 else np.stack([LT - lpos[:, 1], lpos[:, 0]], axis=1)
    notes = []
    if abs(LR - (p.length_mm if p.beta_deg == 0.0 else p.width_mm) * 1e3) > 1e-9 * LR:
        notes.append(f"box adjusted to {n_rings} whole rings ({LR:.6g} um) along R")
    patch = _Patch(outline, gpos, walls, kind, np.ones(len(gpos), bool), np.ones(len(walls), bool),
                   g.W, ((0.0, outline.L), (0.0, outline.W)), (int(n_rings * g.N), int(n2)), notes)
    patch.cols = cols
    return patch


def _cut(patch):
    n_alive, w_alive = prune(len(patch.pos), patch.walls, patch.node_ok, patch.wall_ok)
    if n_alive.sum() < 4:
        raise SpecimenError("no lattice left after cutting (specimen too small?)")
    newid = np.cumsum(n_alive) - 1
    return patch.pos[n_alive], newid[patch.walls[w_alive]], patch.kind[w_alive], patch.cols[w_alive]


def _wall_masses(p, g, kind, cols, wq):
    Lw = g.wall_length(cols, kind)
    rho_c = p.rho_c * KGM3
    if p.mass_model == "wall":
        mw = rho_c * wq * Lw * p.depth_um
    else:
        h, l, th = g.cell_geometry(g.wall_local_run(cols, kind))
        area, per = 2 * l * np.cos(th) * (h + l * np.sin(th)), h + 2 * l
        mw = rho_c * hex_relative_density(h, l, th, wq) * Lw * area / per * p.depth_um
    return mw, Lw


def build_graded(p):
    """specimen.build for resolved Params with cell_shape 'graded'."""
    g, scale = graded_lattice_of(p)
    lat = HexLattice.from_cell_size(p.cell_size_um, p.h_over_l, p.theta_deg)
    ring = RingFunction(p.rho_min, p.ring_a, p.ring_b, p.ring_c)
    cell = max(g.h + 2 * g.s, float((g.gaps + np.roll(g.gaps, 1)).max()))
    if p.periodic:
        if p.beta_deg not in (0.0, 90.0):
            raise SpecimenError(f"a periodic block needs beta 0 or 90, got {p.beta_deg:g}")
        patch = _periodic_patch(p, g)
    else:
        patch = _rotated_patch(p, g, math.radians(p.beta_deg))
    pos, walls, kind, cols = _cut(patch)
    patch.pos = patch.walls = patch.kind = patch.node_ok = patch.wall_ok = patch.cols = None
    wx, normal, origin = _wall_ring_position(p, patch, pos, walls)
    rw = solve_ring_walls(g, ring, p.rho_c)
    grading = _quantised_grading(p, wx, ring.density(wx), rw.thickness(cols, kind), rw.thickness_range(),
                                 normal, origin)
    mw, Lw = _wall_masses(p, g, kind, cols, grading.wq)
    mass, inertia = _lump(mw, Lw, walls, len(pos))
    atoms = _attach_loading_points(p, patch.outline, cell, pos, walls, mass, inertia, grading)
    box = patch.box if patch.box is not None else _node_box(atoms.pos, cell)
    spec = Specimen(params=p, lattice=lat, ring=ring, pos=atoms.pos, atype=atoms.atype, mass=atoms.mass,
                    inertia=atoms.inertia, bonds=atoms.bonds, btype=atoms.btype, n_nodes=len(pos),
                    n_walls=len(walls), wall_kind=kind, wall_x=grading.x, wall_rho=grading.rho,
                    wall_w=grading.w, wall_wq=grading.wq, type_w=atoms.type_w, box=box,
                    periodic=p.periodic, outline=patch.outline, lp_ids=atoms.lp_ids, wall_len=Lw, graded=g,
                    molecule=atoms.molecule)
    spec.wall_col = cols
    spec.meta = _summary(spec, patch, grading, atoms, cell)
    _graded_summary(spec, g, scale, rw, Lw, atoms)
    return spec


def _graded_summary(spec, g, scale, rw, Lw, atoms):
    """Replace the regular lattice's geometry and density entries of the summary."""
    p, meta, ring = spec.params, spec.meta, spec.ring
    lat = dict(g.summary(scale), theta_deg_reference=p.theta_deg, h_over_l_reference=p.h_over_l,
               radial_size_profile_um=list(p.radial_size_um), periods=meta["lattice"]["periods"],
               beta_deg=p.beta_deg, frame=meta["lattice"]["frame"])
    frac, area = cell_densities(g, rw.t_h, rw.t_l)
    rho_q = hex_relative_density(*g.cell_geometry(g.wall_local_run(spec.wall_col, spec.wall_kind)),
                                 spec.wall_wq) * p.rho_c
    lw = Lw.sum()
    meta["lattice"] = lat
    meta["density"] = dict(
        ring_mean_kgm3=ring.mean(), ring_min_kgm3=ring.extremes()[0], ring_max_kgm3=ring.extremes()[1],
        cells_mean_kgm3=float((frac * area).sum() / area.sum() * p.rho_c),
        cells_max_rel_dev_target=float(np.max(np.abs(frac / rw.target - 1))),
        cells_target_kgm3=[float(rw.target.min() * p.rho_c), float(rw.target.max() * p.rho_c)],
        wall_rule_newton_steps=rw.iterations, walls_max_rel_change_local_rule=rw.max_rel_change(),
        walls_quantised_mean_kgm3=float((rho_q * Lw).sum() / lw),
        lumped_mean_kgm3=float(spec.mass[:spec.n_nodes].sum() / (spec.outline.area * p.depth_um) / KGM3),
        note="cells_*: exact area fraction of every cell of a ring with its walls' continuous thicknesses "
             "(area-weighted mean; largest deviation from its target, the mean of eq. 5 over the cell, "
             "every cell); walls_max_rel_change_local_rule: largest |t / t0 - 1| against the local cells' rule "
             "(graded_walls.py); walls_quantised: local-cell density of the quantised walls, wall-length weighted")
    wmax = float(Lw.max())
    meta.update(wall_length_max_um=wmax, bond_length_max_um=max(wmax, tie_bond_length(atoms.ties)))
