"""dump custom/fast (WOODBEAM; the decks' node frames) writes the same files as dump custom,
byte for byte: default formats (its fast text), user formats (dump_modify format: snprintf),
buffer yes and no, 1 and 2 ranks, on a notched specimen pulled until beams break (values
of every magnitude and sign, exponents, zeros)."""
import filecmp
import sys

import pytest

from conftest import MPIRUN, REPO, run_lmp

sys.path.insert(0, str(REPO / "bench"))
import common as C  # noqa: E402

COLS = "id type mol x y z vx vy omegaz fx fy tqz f_brk"
MODIFY = {"default": "", "user": "format float %.17g format int %7d format 4 %12.4f",
          "buffer_no": "buffer no"}


@pytest.mark.parametrize("np", [1, 2])
def test_same_files_as_dump_custom(tmp_path, np):
    if np > 1 and not MPIRUN:
        pytest.skip("no mpirun")
    data, js = C.specimen("rt", "rt_fast", ["--length", "0.8", "--width", "0.4", "--notch-depth", "0.1"],
                          workdir=tmp_path)
    extra = []
    for name, mod in MODIFY.items():
        for style in ("custom", "custom/fast"):
            tag = f"{name}_{style.replace('/', '_')}"
            extra.append(f"dump {tag} all {style} 1000 out/{tag}.*.dump {COLS}")
            if mod:
                extra.append(f"dump_modify {tag} {mod}")
    deck = C.scene_deck(data, js, 3000, thermo=1000, dump_every=1000, extra_run="\n".join(extra),
                        var=dict(vel=20.0, t_ramp=0.001))
    run_lmp(deck, tmp_path, np=np)
    out = tmp_path / "out"
    for name in MODIFY:
        a = sorted(p.name for p in out.glob(f"{name}_custom.*.dump"))
        assert len(a) == 4, a
        b = [n.replace("_custom.", "_custom_fast.") for n in a]
        for x, y in zip(a, b):
            assert filecmp.cmp(out / x, out / y, shallow=False), (name, x)
    text = (out / "user_custom_fast.3000.dump").read_text()
    assert "e-" in (out / "default_custom_fast.3000.dump").read_text()      # exponents exercised
    line = text.splitlines()[9]
    row = line.split()
    assert len(line) - len(line.lstrip()) == 7 - len(row[0])                  # %7d
    assert len(row[3].split(".")[1]) == 4 and len(row[4]) > 15, line         # %12.4f, %.17g


def test_custom_fast_keeps_dump_customs_errors(tmp_path):
    """A bad column is dump custom's error (the style is dump custom's parser)."""
    data, js = C.specimen("rt", "rt_fast", ["--length", "0.8", "--width", "0.4", "--notch-depth", "0.1"],
                          workdir=tmp_path)
    deck = C.scene_deck(data, js, 10, thermo=10, dump_every=0, extra_run="dump bad all custom/fast 10 bad.dump id bogus")
    res = run_lmp(deck, tmp_path, check=False)
    assert res.returncode != 0 and "ERROR" in res.stdout + res.stderr
