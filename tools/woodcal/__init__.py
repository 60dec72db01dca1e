"""woodcal: calibrate the lattice microstructure (h/l, theta, E_c, the radial cell size
profile) to target moduli E_R, E_T, G_RT, nu_RT with the exact periodic-frame
homogenisation of one ring of the lattice woodspec generates (beamref.frame)."""
from .model import SPRUCE, KEYS, ring_moduli, fit_params
from .fit import calibrate, sensitivities, trade_off

__all__ = ["SPRUCE", "KEYS", "ring_moduli", "fit_params", "calibrate", "sensitivities", "trade_off"]
