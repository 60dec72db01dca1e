"""The JSON sidecar's metadata of a built specimen, in the sidecar's order; the lattice
and density sections and the longest wall come from the cell-geometry strategy."""
from dataclasses import asdict
import math

import numpy as np

from .lattice import WALL_H, WALL_L
from .params import VERSION


def summary(spec, cells, patch, grading, atoms):
    """The specimen's metadata, in the order of the JSON sidecar (``cells``: the
    cell-geometry strategy that built it)."""
    p = spec.params
    meta = dict(
        tool=f"woodspec {VERSION}",
        units="LAMMPS units micro: um, pg, us, pN; pressure 1 pg/(um us^2) = 1e3 Pa",
        parameters=_params_dict(p),
        notes=patch.notes,
        lattice=cells.lattice_summary(list(patch.periods)),
        counts=_counts(spec, atoms.walls),
        loading_points=_loading_point_summary(spec, atoms.ties),
        bond_types=_bond_type_summary(spec, len(grading.type_w)),
        thickness=dict(range_um=list(grading.w_range), walls_min_um=float(grading.w.min()),
                       walls_max_um=float(grading.w.max()),
                       quantisation="geometric bins over range_um, type value = bin log-centre",
                       ntypes_walls=len(grading.type_w), max_rel_error_bound=grading.qbound,
                       max_rel_error=grading.qerr),
        mean_wall_area=float((grading.wq * p.depth_um).mean()),   # um^2, peeling area
        density=cells.density_summary(spec),
        rings=_ring_summary(spec, patch, grading),
        ring_tangent_angle_deg=p.beta_deg + 90.0 + p.ring_tilt_deg,
        mass=dict(model=p.mass_model, nodes_total_pg=float(spec.mass[:spec.n_nodes].sum()),
                  depth_um=p.depth_um, rho_c_kgm3=p.rho_c,
                  radius_rule="r = sqrt(2 I / m), LAMMPS density = m / (4/3 pi r^3)"),
    )
    meta.update(_outline_summary(spec, cells.cell))
    wall_max = cells.wall_length_max(spec)
    meta.update(wall_length_max_um=wall_max, bond_length_max_um=max(wall_max, tie_bond_length(atoms.ties)))
    return meta


def tie_bond_length(ties):
    """Longest tie bond (0 when fix beam/grip makes the ties: no bonds)."""
    return 0.0 if ties.get("grips") == "fix" else ties.get("length_max_um", 0.0)


def _counts(spec, walls):
    deg = np.bincount(walls.ravel(), minlength=spec.n_nodes)
    kind, nb = spec.wall_kind, len(spec.bonds)
    return dict(atoms=int(spec.n_atoms), nodes=int(spec.n_nodes),
                loading_points=0 if spec.lp_ids is None else 2,
                bonds=int(nb), walls=int(spec.n_walls), walls_h=int((kind == WALL_H).sum()),
                walls_l=int((kind == WALL_L).sum()), tie_beams=int(nb - spec.n_walls),
                nodes_deg3=int((deg == 3).sum()), nodes_deg2=int((deg == 2).sum()),
                atom_types=3, bond_types=int(len(spec.type_w)))


def _loading_point_summary(spec, ties):
    if spec.lp_ids is None:
        return None
    n = spec.n_nodes
    return dict(left_id=spec.lp_ids[0], right_id=spec.lp_ids[1], left_type=2, right_type=3,
                left_pos_um=spec.pos[n].tolist(), right_pos_um=spec.pos[n + 1].tolist(),
                mass_pg=spec.mass[n:].tolist(), inertia_pg_um2=spec.inertia[n:].tolist(),
                inertia_rule="sum of the rotational inertias of the held nodes",
                tie_bond_order="i = lattice node, j = loading point", ties=ties)


def _bond_type_summary(spec, n_wall_types):
    p, lps = spec.params, spec.lp_ids is not None
    return dict(walls=[1, n_wall_types],
                ties=[n_wall_types + 1, n_wall_types + 2] if lps else None,
                tie_left=n_wall_types + 1 if lps else None,
                tie_right=n_wall_types + 2 if lps else None,
                thickness_um=spec.type_w.tolist(), E=p.Ec, G=p.Gc, depth_um=p.depth_um)


def _ring_summary(spec, patch, grading):
    p, notched = spec.params, spec.outline.notch_depth > 0
    return dict(function="rho* = rho_min (1 + 2 a x^b exp(c x))", rho_min_kgm3=p.rho_min,
                a=p.ring_a, b=p.ring_b, c=p.ring_c, ring_width_um=p.ring_width_mm * 1e3,
                ring_width_effective_um=patch.ring_width, tilt_deg=p.ring_tilt_deg,
                phase_at_origin=p.ring_phase, growth_direction_deg=math.degrees(grading.normal),
                origin_um=grading.origin.tolist(), origin_is="notch tip" if notched else "specimen centre")


def _outline_summary(spec, cell):
    p, o, box = spec.params, spec.outline, spec.box
    return dict(
        box=dict(x=list(box[0]), y=list(box[1]), z=[-0.5, 0.5], periodic=p.periodic,
                 margin_um=None if p.periodic else 2.0 * cell),
        specimen=dict(length_um=o.L, width_um=o.W, area_um2=o.area, axis="global x",
                      center_um=o.center.tolist()),
        notch=None if o.notch_depth <= 0 else dict(
            edge="y = 0", center_x_um=0.5 * o.L, depth_um=o.notch_depth,
            width_um=o.notch_width, shape=o.notch_shape),
        nail=dict(center_um=o.center.tolist()) if p.preset == "nail" else None)


def _params_dict(p):
    d = asdict(p)
    if p.grips == "bonds":    # the sidecar of tie bonds stays as it was
        del d["grips"]
    if not p.graded:      # the regular lattice's sidecar stays as it was
        del d["cell_shape"], d["radial_size_um"]
    else:
        d["radial_size_um"] = list(d["radial_size_um"])
    if d["calibrate"] is not None:
        d["calibrate"] = list(d["calibrate"])
    return d
