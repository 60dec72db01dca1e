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
here), so the files are hashed as written. The numbers are floating point results of
numpy/scipy (formatted to 10-12 digits in the data file, repr in the JSON): another
numpy/scipy build could round a last digit differently, which would show here first.
"""
import hashlib
import io
import sys
from contextlib import redirect_stdout, redirect_stderr

import pytest

from conftest import REPO  # noqa: F401  (puts tools/ on sys.path)
from woodspec.cli import main as woodspec_main

# name: (CLI arguments, sha256 of .data, .json, .vars)
CASES = {
    "rt": (["rt"],
        "4d5aae930949567c5432f73edb1ae6ea9c697fd3b3bfa3bfd14687677837a3e9",
        "b3b46b82255680a78e11f98b323861587d236fb124a5f019f3946b55cf34a339",
        "d0070056801aab5c8ef8b82699b7e5935fc9109734e827d1a13607353f0599f7"),
    "rt_fix": (["rt", "--grips", "fix"],
        "387225e4786886d02c90654d90bedeca4a0a60c6356d452cb19cd32c7460f46b",
        "393cea9362657e990579d8ce6841442c7793db6f09a69ca0b6ac80508645ed32",
        "96ce7c914cb83c245a70e4c781ed94a154be93b10dec84159409939508d3c0c4"),
    "tr_fix": (["tr", "--grips", "fix"],
        "e5ca8330fad813522f3f2860329add9c7e5c9970f1307d5a726069329ebd89f3",
        "5f3229488c12616fb260c197323d46eecaec2842243240a19bab6b70607e7232",
        "f11144ef8ce2b130085a6ab851abfb8dca8357e0840db22540bedf2ceab22a07"),
    "rt45": (["rt45"],
        "070929866e9e92d68528a590861ffb9478fef512ee6ab997965f8b66250795aa",
        "bc33c5266f806d64df581738c0fc0ed9789b88ec1775793cdc94a095c5051b8f",
        "069c0875ebcc30f69778eb1c60173e43db86d506b42ea6b5aa3f3dbf72269133"),
    "rt_beta30_tilt5_straight": (["rt", "--beta", "30", "--ring-tilt", "5", "--notch-shape", "straight"],
        "8e116e7498c745429d7063f5ce9d80715464f0965a158959e064e6c6c561b19e",
        "ec6978e2e2ccbe83a16f5dea5d5be12f53d0833ff0c4f3ed47dd6cb5dbd56f24",
        "f21ad747d234abbbb74bfbee7b1aef426002a7a7058dfd0499171504765fe5b2"),
    "rt_uniform": (["rt", "--ring-a", "0"],
        "688c72f0100e4b74ba3fba7950a4bee89b88401c1068308e82e32078731fa5bf",
        "d44b8f6361f39e5846e84ffb86e6b37d8dc3224a765844fe6de789c03f5cd943",
        "03b9a37758dd6d0edc8552d33819c38ac2979e383ed1cafebc253a92e7ddcea2"),
    "rt_cell_mass": (["rt", "--mass-model", "cell", "--length", "1.2", "--width", "0.6"],
        "655fec759511de0615fb763059f59c6919b08e118f0d2c97b1c2d8f300296d2e",
        "c0d18c8f2951d645f0b7803737a1c960b5cded22d4d29ccf98d690518306e7f2",
        "98096e6cbb62b74f21d6ea6cfeb6a00208fe15aeafef89bfef4d37ecefc6af60"),
    "nail_8types": (["nail", "--mass-model", "cell", "--ntypes", "8"],
        "f7eec81104581e0acd5211fd2a489852916fe553d6ddb21972e06e30fc709e0a",
        "24b3e2dbb72dca77b7d0a0f3fd10c4f19c5820f7d33e312e444d80e52537c8f9",
        "f587af941e1c095b6743c0da8b9d6cc87fcd4d4a72e6f49e50cb4c503b46386d"),
    "block": (["block"],
        "7d19261edf0c0314cc0abe2c47a889611c13b7a893e693119fe747d3e05b288b",
        "2ecfb7a87af1eb953d10a64b0ce147ccacf13250b79fd394be1638cae0409efd",
        "1158ebd463114feb87789d80774e2ddae8ade6a4eff2a67555bebd7366f96c81"),
    "block_periodic": (["block", "--periodic"],
        "da924b1ffe859f2c45031f52b3ce3fb8d779950777b883c0ee99b79bf4a2777a",
        "7fdc2c5415de8b22912f4fd43b8cb00cb251e5c29ca645260c7241d5de4e926c",
        "70d59075edeea10ac3cf95c4655cc7fe8909a5926df7bab7bec974fa3446ce53"),
    "block_periodic_90": (["block", "--periodic", "--beta", "90", "--length", "0.5", "--width", "0.6"],
        "495e127fd16663dbd7e0562f1ee05dec11d76a4eba3a4b5b542144ed2a54c7ec",
        "6367e6a6b84a81a6cd82f6730aaa1cec1ee2f06172c9598545c7b2865082852f",
        "fe2ca0094787cbcaec4ef2ed99299ea16c21e212d91d6a4aaa8d9ca2bdd61a6e"),
    "spruce_rt": (["rt", "--lattice", "spruce"],
        "1f8e58def9cd2e48feba53f5626ac23f1d657b24afc5ffc183e1edce755778f3",
        "b22d7d80e7823c40d14d6c674f2ca81b158ed5ce74f5f08349d3843a00512844",
        "baad16e48dd8714bc908aa5f110890033e8c969c20b3ccac7aa58fa3e4bd5126"),
    "spruce_tr_fix": (["tr", "--lattice", "spruce", "--grips", "fix"],
        "b432aba3177e45a8d62ee77028410f4f7950819fae7909d574b2d74a62facfa2",
        "5e771b12eeb1f74a2e33b582900582e51fe19861a2e24089930c5c68e2d450c4",
        "7d2e929c35577b7ca6aaf7144b71871bfde7513c2c47569c8fd08127ddc04b72"),
    "graded_rt45_cell_fix": (["rt45", "--cell-shape", "graded", "--mass-model", "cell", "--grips", "fix"],
        "9d69829daddc4bb15fc7cd076b7438937eea83b079f3d0f5e3c73f52b71b51f1",
        "3f775ab74fe3a2e8626295a82b9f43eea67fb8bfe68a394e497bef1ec40f8dee",
        "69597ad8b4d8413a9f68f103abdd382f1d336f97815bcac7b53b0eebddf51223"),
    "spruce_nail": (["nail", "--lattice", "spruce"],
        "375e8ad425396f3dcd241a4a4e78472c6e706a35e5de6fafddf4e6962dfd3aef",
        "e481e297a0d117a83e8fa477af963f002990068fc3f1626ee8628223c37792ba",
        "da58ad00d2cedde45e76b4f0cad795b8f0b26b54ab29211069c3eeecdaeb7e82"),
    "spruce_block": (["block", "--lattice", "spruce"],
        "a122888f7aa075e9665242defa217efde222e41a77748d95038fec70ec6b3358",
        "a02b0bdcef967527276db9ede263ceb980cb6b5941f19db6562fab5bcc5b1ad6",
        "ecb174b5c9271476ce27bd43807b2b75c94adb3ab8257cd1d71c147e67a77a1b"),
    "spruce_block_periodic": (["block", "--lattice", "spruce", "--periodic", "--length", "1.4"],
        "74c56ce357bcf20d07b809c868824510c2a3810bbe3f49f56063111e0a7045e9",
        "20179a29bbfeb81b92320513bc713c5e356e3dc3b88ae7e97de460c2064d942c",
        "9c53c3f01f7216ac8e9e2ce835b0b36d0fe433e3c87d13959b382d9487370c29"),
    "spruce_block_periodic_90": (["block", "--lattice", "spruce", "--periodic", "--beta", "90"],
        "401e9206fcc292d50662db316d28e4247d9ad2403154d263956388e3b912eacf",
        "d097d31a1a694eea78f4eb347449acc1cd9a4d6b3858236d8ccd641e79baae4e",
        "753769aa0568497847e94628e0f0778d8b8918f57fc9c8a00fa2c1d8297072fd"),
    "graded_block_uniform": (["block", "--cell-shape", "graded", "--ring-a", "0", "--periodic"],
        "2bbebe46f128d9e4fe1e2d81222663906791223c627ff146a7b468d74761bc29",
        "7ac0d71da86d64afabd279743c90fb782fdf9662809cea8a4af11bb06fc7d4a8",
        "3a64f7d3ef74c6b4d5e95d55fd9ba4e3cf53075ae9336e124f213ad12aeb48c5"),
}

SUFFIXES = (".data", ".json", ".vars")


def build_hashes(args, folder):
    """Run the CLI with ``args`` writing SPEC.data/.json/.vars into ``folder``; their sha256."""
    out = folder / "spec.data"
    with redirect_stdout(io.StringIO()), redirect_stderr(io.StringIO()):
        rc = woodspec_main(list(args) + ["-o", str(out)])
    assert rc == 0, args
    return tuple(hashlib.sha256(out.with_suffix(s).read_bytes()).hexdigest() for s in SUFFIXES)


@pytest.mark.parametrize("name", list(CASES))
def test_outputs_are_the_pinned_ones(name, tmp_path):
    args, *pinned = CASES[name]
    got = build_hashes(args, tmp_path)
    for suffix, g, p in zip(SUFFIXES, got, pinned):
        assert g == p, f"{name}: the {suffix} file changed ({' '.join(args)})"


if __name__ == "__main__":
    import json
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
