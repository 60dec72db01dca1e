"""Pinned outputs of the specimen tool: every case below is rebuilt through the CLI
(woodspec.cli.main, in-process) and the sha256 of its .data, .json and .vars files must
equal the pinned ones.

The hashes were produced by the code of commit 446fa6d (before the regular and graded
cell shapes became one pipeline, issue 31 item 3), so a refactor of tools/woodspec must
leave every byte of the outputs as it was. An intentional change of the outputs must
update the table: run

    cd unittest/python && /usr/bin/python3 test_specimen_pipeline.py

and paste what it prints over CASES (say in the commit why the outputs changed).

The cases cover every preset, both cell shapes (regular: --lattice paper; graded:
--lattice spruce or --cell-shape graded), both grip kinds, the periodic block at beta 0
and 90 (with a box or ring width adjusted: the notes), rotated and tilted rings, the
straight notch, the cell mass model, a uniform ring (--ring-a 0: one bond type for the
regular cell) and few bond types. The sidecar holds nothing machine- or path-dependent
(no paths, times or host names; the .vars file names the sidecar by its base name, fixed
here). The .data and .vars files are hashed as written (positions are quantised, the
coefficients printed to 10-12 digits). The JSON holds derived lengths and angles in repr,
whose last digits follow the BLAS under numpy (reference BLAS and OpenBLAS differ there,
as OpenBLAS' kernels do between CPUs): it is hashed with every float rounded to 10
significant digits, so that the test is the same on every x86-64.
"""
import hashlib
import io
import json
import sys
from contextlib import redirect_stdout, redirect_stderr

import pytest

from conftest import REPO  # noqa: F401  (puts tools/ on sys.path)
from woodspec.cli import main as woodspec_main

# name: (CLI arguments, sha256 of .data, .json, .vars)
CASES = {
    "rt": (["rt"],
        "4d5aae930949567c5432f73edb1ae6ea9c697fd3b3bfa3bfd14687677837a3e9",
        "bafc2bb2af311cb9eefc7fd8da12bb1bffe2c44059083f6d1b6718d0b64886af",
        "d0070056801aab5c8ef8b82699b7e5935fc9109734e827d1a13607353f0599f7"),
    "rt_fix": (["rt", "--grips", "fix"],
        "387225e4786886d02c90654d90bedeca4a0a60c6356d452cb19cd32c7460f46b",
        "e1b60531dc7c2d053382ab0b37a4634a9847bfde45d8675c8049501a18813c18",
        "96ce7c914cb83c245a70e4c781ed94a154be93b10dec84159409939508d3c0c4"),
    "tr_fix": (["tr", "--grips", "fix"],
        "e5ca8330fad813522f3f2860329add9c7e5c9970f1307d5a726069329ebd89f3",
        "284bb98f88e95a914271ecced0bc81bc6f0737136628522fc50699b1754311d2",
        "f11144ef8ce2b130085a6ab851abfb8dca8357e0840db22540bedf2ceab22a07"),
    "rt45": (["rt45"],
        "070929866e9e92d68528a590861ffb9478fef512ee6ab997965f8b66250795aa",
        "1080f06240dff63ca6b9d8628334dcde9552c8aa77d57c0172faa326d534bbab",
        "069c0875ebcc30f69778eb1c60173e43db86d506b42ea6b5aa3f3dbf72269133"),
    "rt_beta30_tilt5_straight": (["rt", "--beta", "30", "--ring-tilt", "5", "--notch-shape", "straight"],
        "8e116e7498c745429d7063f5ce9d80715464f0965a158959e064e6c6c561b19e",
        "a949c300cb1cf949202bc2f0d719ba883a691583e1f47564d92692b6e056af21",
        "f21ad747d234abbbb74bfbee7b1aef426002a7a7058dfd0499171504765fe5b2"),
    "rt_uniform": (["rt", "--ring-a", "0"],
        "688c72f0100e4b74ba3fba7950a4bee89b88401c1068308e82e32078731fa5bf",
        "3f859686d5b0a98cc748c064feec029c69d1c794b586ac1576907ec0440ad652",
        "03b9a37758dd6d0edc8552d33819c38ac2979e383ed1cafebc253a92e7ddcea2"),
    "rt_cell_mass": (["rt", "--mass-model", "cell", "--length", "1.2", "--width", "0.6"],
        "655fec759511de0615fb763059f59c6919b08e118f0d2c97b1c2d8f300296d2e",
        "6caef71ebf2c9a800a2026676f919f9f7afac7f37a5155cb1fccb9a6bb906b7a",
        "98096e6cbb62b74f21d6ea6cfeb6a00208fe15aeafef89bfef4d37ecefc6af60"),
    "nail_8types": (["nail", "--mass-model", "cell", "--ntypes", "8"],
        "f7eec81104581e0acd5211fd2a489852916fe553d6ddb21972e06e30fc709e0a",
        "637cd7f7cb369a681afd6390c9a5beb6cdfc5cb7600e1801f622984ad47689a1",
        "f587af941e1c095b6743c0da8b9d6cc87fcd4d4a72e6f49e50cb4c503b46386d"),
    "block": (["block"],
        "7d19261edf0c0314cc0abe2c47a889611c13b7a893e693119fe747d3e05b288b",
        "e143f1707f40d007f1f47baad63f62637ae7e640fdce5d9d76de2256c1690688",
        "1158ebd463114feb87789d80774e2ddae8ade6a4eff2a67555bebd7366f96c81"),
    "block_periodic": (["block", "--periodic"],
        "da924b1ffe859f2c45031f52b3ce3fb8d779950777b883c0ee99b79bf4a2777a",
        "d120a92363c41c0e1b948a66db59ce2b2204ac17f91cfbf4de97c726f131bd02",
        "70d59075edeea10ac3cf95c4655cc7fe8909a5926df7bab7bec974fa3446ce53"),
    "block_periodic_90": (["block", "--periodic", "--beta", "90", "--length", "0.5", "--width", "0.6"],
        "495e127fd16663dbd7e0562f1ee05dec11d76a4eba3a4b5b542144ed2a54c7ec",
        "f0cbfa869cfa854fb4b78bb254e363356de97dd7bdd1c3297c6c15f70bc89b2d",
        "fe2ca0094787cbcaec4ef2ed99299ea16c21e212d91d6a4aaa8d9ca2bdd61a6e"),
    "spruce_rt": (["rt", "--lattice", "spruce"],
        "1f8e58def9cd2e48feba53f5626ac23f1d657b24afc5ffc183e1edce755778f3",
        "d2ca31d25780cff4ab791ed0ad411ac14da7c6ce266cb3b254cf1809e1f8bc68",
        "baad16e48dd8714bc908aa5f110890033e8c969c20b3ccac7aa58fa3e4bd5126"),
    "spruce_tr_fix": (["tr", "--lattice", "spruce", "--grips", "fix"],
        "b432aba3177e45a8d62ee77028410f4f7950819fae7909d574b2d74a62facfa2",
        "81b806826154c0604a0d939527c772fe0f62428059b27540971bfffd814a767f",
        "7d2e929c35577b7ca6aaf7144b71871bfde7513c2c47569c8fd08127ddc04b72"),
    "graded_rt45_cell_fix": (["rt45", "--cell-shape", "graded", "--mass-model", "cell", "--grips", "fix"],
        "9d69829daddc4bb15fc7cd076b7438937eea83b079f3d0f5e3c73f52b71b51f1",
        "3a747412bbdadf2132bdfbfa7299ac1bb832107aa758e9880d5374007d0968e8",
        "69597ad8b4d8413a9f68f103abdd382f1d336f97815bcac7b53b0eebddf51223"),
    "spruce_nail": (["nail", "--lattice", "spruce"],
        "375e8ad425396f3dcd241a4a4e78472c6e706a35e5de6fafddf4e6962dfd3aef",
        "b11001de535229b7ddb66b6a5179d215d602b01c4cb3f61a192d65ffa49b4685",
        "da58ad00d2cedde45e76b4f0cad795b8f0b26b54ab29211069c3eeecdaeb7e82"),
    "spruce_block": (["block", "--lattice", "spruce"],
        "a122888f7aa075e9665242defa217efde222e41a77748d95038fec70ec6b3358",
        "223b9657b9e2d46dec955efe528003f91ffb081a9cb3a81f3447d57c335a1b81",
        "ecb174b5c9271476ce27bd43807b2b75c94adb3ab8257cd1d71c147e67a77a1b"),
    "spruce_block_periodic": (["block", "--lattice", "spruce", "--periodic", "--length", "1.4"],
        "74c56ce357bcf20d07b809c868824510c2a3810bbe3f49f56063111e0a7045e9",
        "d631b97d329f60bdd818d3b076de015ae13e50d250a73a91a955bb158a965c94",
        "9c53c3f01f7216ac8e9e2ce835b0b36d0fe433e3c87d13959b382d9487370c29"),
    "spruce_block_periodic_90": (["block", "--lattice", "spruce", "--periodic", "--beta", "90"],
        "401e9206fcc292d50662db316d28e4247d9ad2403154d263956388e3b912eacf",
        "64521ce8cba23606f66a42328787e714a9b22d98aa68f44ac2dfbac158e92201",
        "753769aa0568497847e94628e0f0778d8b8918f57fc9c8a00fa2c1d8297072fd"),
    "graded_block_uniform": (["block", "--cell-shape", "graded", "--ring-a", "0", "--periodic"],
        "2bbebe46f128d9e4fe1e2d81222663906791223c627ff146a7b468d74761bc29",
        "83fb29ddc323fee961341fbeed184d277191d4f817e9f4845d794ffdf7ba9ac1",
        "3a64f7d3ef74c6b4d5e95d55fd9ba4e3cf53075ae9336e124f213ad12aeb48c5"),
}

SUFFIXES = (".data", ".json", ".vars")


def _rounded(v):
    """The JSON value v with every float at 10 significant digits."""
    if isinstance(v, float):
        return float(f"{v:.10g}")
    if isinstance(v, dict):
        return {k: _rounded(x) for k, x in v.items()}
    if isinstance(v, list):
        return [_rounded(x) for x in v]
    return v


def _digest(path):
    raw = path.read_bytes()
    if path.suffix == ".json":
        raw = json.dumps(_rounded(json.loads(raw)), sort_keys=True).encode()
    return hashlib.sha256(raw).hexdigest()


def build_hashes(args, folder):
    """Run the CLI with ``args`` writing SPEC.data/.json/.vars into ``folder``; their sha256
    (the JSON's of its floats at 10 digits)."""
    out = folder / "spec.data"
    with redirect_stdout(io.StringIO()), redirect_stderr(io.StringIO()):
        rc = woodspec_main(list(args) + ["-o", str(out)])
    assert rc == 0, args
    return tuple(_digest(out.with_suffix(s)) for s in SUFFIXES)


@pytest.mark.parametrize("name", list(CASES))
def test_outputs_are_the_pinned_ones(name, tmp_path):
    args, *pinned = CASES[name]
    got = build_hashes(args, tmp_path)
    for suffix, g, p in zip(SUFFIXES, got, pinned):
        assert g == p, f"{name}: the {suffix} file changed ({' '.join(args)})"


if __name__ == "__main__":
    import tempfile
    from pathlib import Path
    print("CASES = {")
    for name, (args, *_) in CASES.items():      # the same cases, their hashes by this code
        with tempfile.TemporaryDirectory() as d:
            h = build_hashes(args, Path(d))
        print(f'    "{name}": ({json.dumps(args)},')
        for k, v in enumerate(h):
            print(f'        "{v}"' + (")," if k == 2 else ","))
    print("}")
    sys.exit(0)
