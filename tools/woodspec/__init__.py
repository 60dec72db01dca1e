"""woodspec -- specimen generator for WOODBEAM (2D hexagonal Timoshenko-beam
lattice model of soft-wood perpendicular to grain, Wittel et al.).

    from woodspec import Params, build, write_outputs
    spec = build(Params(preset="rt"))
    write_outputs(spec, "spec.data", "spec.json", "spec.png")
"""
from .lattice import HexLattice, gibson_ashby_regular, WALL_H, WALL_L
from .rings import RingFunction, DEFAULT_RING, calibrate, ring_position
from .errors import SpecimenError
from .params import Params, PRESETS, VERSION
from .outline import Outline
from .cutting import prune
from .grading import quantise
from .specimen import Specimen, build
from .datafile import write_data, write_outputs, read_data, json_text

__all__ = ["HexLattice", "gibson_ashby_regular", "WALL_H", "WALL_L", "RingFunction", "DEFAULT_RING",
           "calibrate", "ring_position", "Params", "Specimen", "SpecimenError", "Outline", "build",
           "quantise", "prune", "PRESETS", "VERSION", "write_data", "write_outputs", "read_data",
           "json_text"]
__version__ = VERSION
