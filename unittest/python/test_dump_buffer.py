"""`dump_modify ... buffer no` (bench scene and example decks, for memory) writes the
same files as the default buffer yes: nodes (dump custom), beams (dump local of
compute bond/local + property/local) and cracks (dump local of fix beam/break), on 1
and 2 ranks, for a notched specimen pulled until beams break."""
import filecmp
import sys

import pytest

from conftest import MPIRUN, REPO, run_lmp

sys.path.insert(0, str(REPO / "bench"))
import common as C  # noqa: E402


@pytest.mark.parametrize("np", [1, 2])
def test_buffer_no_same_files(tmp_path, np):
    if np > 1 and not MPIRUN:
        pytest.skip("no mpirun")
    data, js = C.specimen("rt", "rt_buf", ["--length", "0.8", "--width", "0.4", "--notch-depth", "0.1"],
                          workdir=tmp_path)
    files = {}
    for buf in (False, True):
        out = tmp_path / f"out_{int(buf)}"
        out.mkdir()
        # pulled fast so that beams break within the run (cracks dump not empty)
        deck = C.scene_deck(data, js, 3000, thermo=1000, dump_every=1000, outdir=out.name,
                            dump_buffer_no=buf).replace("velocity right set 0.2", "velocity right set 20.0")
        assert ("buffer no" in deck) == buf
        run_lmp(deck, tmp_path, np=np)
        files[buf] = sorted(p.name for p in out.iterdir())
    assert files[True] == files[False] and len(files[True]) == 3 * 4
    cracks = (tmp_path / "out_1" / "cracks.3000.dump").read_text().splitlines()
    assert len(cracks) > 10, "no beam broke: the cracks dump is not exercised"
    _, mismatch, errors = filecmp.cmpfiles(tmp_path / "out_0", tmp_path / "out_1", files[True], shallow=False)
    assert not mismatch and not errors, mismatch
