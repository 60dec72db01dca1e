"""`dump_modify ... buffer no` (the example decks, for memory) writes the
same files as the default buffer yes: nodes (dump custom), beams (dump beam) and cracks (dump local of fix beam/break), on 1
and 2 ranks, for a notched specimen pulled until beams break."""
import filecmp
import sys

import pytest

from conftest import MPIRUN, REPO, run_lmp

sys.path.insert(0, str(REPO / "bench"))
import common as C  # noqa: E402
from woodspec.lammps_io import read_events  # noqa: E402


@pytest.mark.parametrize("np", [1, 2])
def test_buffer_no_same_files(tmp_path, np):
    if np > 1 and not MPIRUN:
        pytest.skip("no mpirun")
    files = {}
    for buf in (False, True):
        d = tmp_path / f"run_{int(buf)}"
        d.mkdir()
        data, js = C.specimen("rt", "rt_buf", ["--length", "0.8", "--width", "0.4", "--notch-depth", "0.1"],
                              workdir=d)
        # pulled fast so that beams break within the run (cracks dump not empty)
        deck = C.scene_deck(data, js, 3000, thermo=1000, dump_every=1000, dump_buffer_no=buf,
                            var=dict(vel=20.0, t_ramp=0.001))
        assert ("buffer yes" not in deck) == buf
        run_lmp(deck, d, np=np)
        files[buf] = sorted(p.name for p in (d / "out").glob("*.*.dump"))
    assert files[True] == files[False] and len(files[True]) == 3 * 4
    assert len(read_events(tmp_path / "run_1" / "out" / "cracks.3000.dump")) > 5, \
        "no beam broke: the cracks dump is not exercised"
    _, mismatch, errors = filecmp.cmpfiles(tmp_path / "run_0" / "out", tmp_path / "run_1" / "out", files[True],
                                           shallow=False)
    assert not mismatch and not errors, mismatch
