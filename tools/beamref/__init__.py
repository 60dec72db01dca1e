"""beamref: independent linear reference solutions for bond_style timoshenko.

* :mod:`beamref.element`      -- linear 2D Timoshenko beam element (local and global
  stiffness, one beam or a batch), small frame assembly and solution;
* :mod:`beamref.honeycomb`    -- exact periodic honeycomb frame solution (affine +
  periodic fluctuation, free rotations, Schur complement) and the closed-form
  uniaxial moduli including wall stretching and shear;
* :mod:`beamref.gibson_ashby` -- Gibson--Ashby's bending-only honeycomb moduli and
  Wittel et al.'s eq. 7;
* :mod:`beamref.paper`        -- the beam forces as printed in Wittel et al. eqs. 2--4
  and the corrected moment;
* :mod:`beamref.frame`        -- exact periodic homogenisation of any 2D beam frame (a
  periodic woodspec specimen);
* :mod:`beamref.linear_pull`  -- linear static solve of a woodspec tension specimen for a
  unit pull (the reference of fix beam/load's static solves);
* :mod:`beamref.nested_dissection` -- the fill-reducing elimination order of that solve.

numpy (frame, linear_pull: scipy's sparse solvers); nothing here calls LAMMPS or the C++
code. frame, linear_pull and nested_dissection are imported by name, not here.
"""
from .element import (section, local_stiffness, rotation_matrix, global_stiffness,
                      global_stiffness_batch, assemble, solve_frame, cantilever_tip)
from .honeycomb import Honeycomb, periodic_moduli, uniaxial_closed_form
from .gibson_ashby import gibson_ashby, paper_eq7
from . import paper

__all__ = ["section", "local_stiffness", "rotation_matrix", "global_stiffness",
           "global_stiffness_batch", "assemble",
           "solve_frame", "cantilever_tip", "Honeycomb", "periodic_moduli",
           "uniaxial_closed_form", "gibson_ashby", "paper_eq7", "paper"]
