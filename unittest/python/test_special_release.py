"""Special lists without a pair style (src/WOODBEAM/special_release.*): bond_style
timoshenko releases LAMMPS' 1-2 special lists when no pair style is defined (a loading
point with n tie beams makes every atom's list n long), and rebuilds them when a pair
style appears (also after a restart). The dynamics do not depend on the lists: a pulled
notched specimen gives bitwise the same thermo and final state with the lists released
(no pair style) and kept (pair_style zero with a cutoff below any non-bonded distance)."""
import re
import sys

import pytest

from conftest import MPIRUN, REPO, run_lmp

sys.path.insert(0, str(REPO / "bench"))
import common as C  # noqa: E402

RELEASED = "no pair style: LAMMPS' special lists released"
REBUILT = "a pair style is defined: rebuilding the special lists"


def _spec(tmp_path):
    return C.specimen("rt", "rt_special", ["--length", "0.8", "--width", "0.4", "--notch-depth", "0.1"],
                      workdir=tmp_path)


def _ave_special(text):
    return [float(v) for v in re.findall(r"Ave special neighs/atom = (\S+)", text)]


def _per_atom_memory(text):
    return [float(v) for v in re.findall(r"Per MPI rank memory allocation \(min/avg/max\) = (\S+)", text)]


@pytest.mark.parametrize("np", [1, 2])
def test_released_lists_do_not_change_the_dynamics(tmp_path, np):
    if np > 1 and not MPIRUN:
        pytest.skip("no mpirun")
    data, js = _spec(tmp_path)
    res = {}
    for variant, extra in (("released", ""), ("kept", "pair_style zero 0.5\npair_coeff * *")):
        # pulled fast: beams break within the run; ghost single: no run 0 (of ghost multi)
        # before the pair style of the hook
        deck = C.scene_deck(data, js, 3000, thermo=500, dump_every=0, var=dict(vel=20.0, t_ramp=0.001), ghost="single",
                            extra_run=extra + "\ncompute q all property/atom quatw quatk")
        deck += f"write_dump all custom final_{variant}.dump id x y vx vy c_q[*] modify sort id format float %.17g\n"
        r = run_lmp(deck, tmp_path, np=np)
        res[variant] = r
    rel, kept = res["released"], res["kept"]
    assert RELEASED in rel.text and RELEASED not in kept.text
    assert _ave_special(rel.text)[-1] == 0.0
    assert _ave_special(kept.text)[-1] == pytest.approx(2.0 * js["counts"]["bonds"] / js["counts"]["atoms"], rel=1e-4)
    # the released run holds less: one tagint per atom instead of (ties + 1)
    assert _per_atom_memory(rel.text)[0] < _per_atom_memory(kept.text)[0]
    t_rel, t_kept = rel.thermo(), kept.thermo()
    assert t_rel["f_brk[1]"][-1] + t_rel["f_brk[2]"][-1] > 5, "no beam broke"
    assert t_rel == t_kept
    assert (tmp_path / "final_released.dump").read_text() == (tmp_path / "final_kept.dump").read_text()


def test_pair_style_after_release_and_restart_rebuilds_the_lists(tmp_path):
    data, js = _spec(tmp_path)
    expect = 2.0 * js["counts"]["bonds"] / js["counts"]["atoms"]
    head = f"""units micro
dimension 2
boundary s s p
atom_style bpm/sphere
special_bonds lj/coul 0.0 1.0 1.0
bond_style timoshenko
"""
    r = run_lmp(head + f"""read_data {data}
comm_modify vel yes cutoff {C.ghost_cut(js)}
fix g all gear
timestep 0.0008
run 10
write_restart released.restart
pair_style zero 0.5
pair_coeff * *
run 10
""", tmp_path)
    assert r.text.count(RELEASED) == 1 and r.text.count(REBUILT) == 1
    assert _ave_special(r.text)[-1] == pytest.approx(expect, rel=1e-4)
    # a restart written with released lists, read with a pair style: the lists are back
    # before the run (read_restart rebuilds them; else the bond style would)
    r2 = run_lmp(f"""read_restart released.restart
comm_modify vel yes cutoff {C.ghost_cut(js)}
pair_style zero 0.5
pair_coeff * *
fix g all gear
run 10
""", tmp_path)
    assert _ave_special(r2.text)[-1] == pytest.approx(expect, rel=1e-4)
