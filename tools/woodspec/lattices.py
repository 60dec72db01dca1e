"""Named lattices (``woodspec --lattice NAME``, the decks' ``-var lattice NAME``): the one
place of their microstructure parameters, as defaults of the woodspec options (explicit
options still override them).

paper:  the paper's simplification (Wittel et al., section 3(b)): one regular cell,
        h = 1.5 l, theta = 12 deg, 30 um tangential, E_c = 11 GPa, G_c = E_c / 2 (b = 2a);
        only the wall thickness follows the ring.
spruce: the ring-graded cell shape fitted to the spruce moduli (E_R 1200, E_T 800,
        G_RT 50 MPa, nu_RT 0.38) with the exact periodic frame of one 1 mm ring,
        within the paper's table (radial cell size 12-40 um, tangential 30 um), by
            /usr/bin/python3 tools/woodcal_cli.py
        (equal weights on the four log residuals, G_c = E_c / 2; the walls: every cell
        eq. 5's mean over it, graded_walls.py). Its moduli: E_R +0.5 %, E_T +13.5 %,
        G_RT -12.4 %, nu_RT +26.9 % (the latewood size at the table's 12 um;
        doc/paper_deviations.md). test_woodcal.py checks that these values are the fit's.
"""
LATTICES = {
    "paper": {},
    "spruce": dict(cell_shape="graded", theta=18.2447, Ec=1.0538e7, radial_size=[36.1677, 12.0]),
}


def lattice_defaults(name):
    """woodspec option defaults (argparse dest -> value) of the named lattice."""
    if name not in LATTICES:
        raise KeyError(f"unknown lattice '{name}' (known: {', '.join(LATTICES)})")
    return dict(LATTICES[name])
