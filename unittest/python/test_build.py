"""The build (issue 'Build and run WOODBEAM'): styles built in, plugin, cache
reuse, and one clear message for each way getting LAMMPS can fail."""
import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

from conftest import REPO, lmp_help

BUILD = Path(os.environ.get("WOODBEAM_BUILD", REPO / "build"))
FETCH = REPO / "cmake" / "fetch_lammps.sh"
STYLES = {"bond": ["timoshenko"], "fix": ["gear", "beam/break", "beam/load"]}
VERSION = os.environ.get("WOODBEAM_LAMMPS_VERSION", "4Feb2025")
SOURCE = Path(os.environ.get("WOODBEAM_LAMMPS_SOURCE", "/nonexistent"))
SUITES = {"4Feb2025": "trixie", "4Jul2026": "sid"}


def test_lmp_lists_package_and_styles():
    listed = lmp_help()
    assert "WOODBEAM" in listed["packages"]
    for style, names in dict(STYLES, dump=["beam"]).items():
        for n in names:
            assert n in listed[style], (style, n)


def test_plugin_loads_into_the_same_lammps(lmp):
    plugin = BUILD / "woodbeamplugin.so"
    assert plugin.exists()
    res = lmp(f"plugin load {plugin}\nplugin list\n")
    listed = re.findall(r"(\w+) style plugin (\S+)", res.stdout)
    for style, names in STYLES.items():
        for n in names:
            assert (style, n) in listed, listed


def _claim(ovl, bld, checkout):
    return subprocess.run(["bash", str(REPO / "cmake" / "claim_cache.sh"), str(ovl), str(bld), str(checkout)],
                          capture_output=True, text=True, timeout=60)


def test_claim_cache_takes_the_build_from_a_deleted_checkout(tmp_path):
    # the shared cache was last built by a checkout that no longer exists (e.g. a CI clone):
    # the overlay must point at this checkout again and the stale WOODBEAM objects go
    ovl, bld = tmp_path / "tree", tmp_path / "build"
    (ovl / "src").mkdir(parents=True)
    (ovl / "src" / "WOODBEAM").symlink_to(tmp_path / "gone" / "src" / "WOODBEAM")
    wb_obj = bld / "CMakeFiles" / "lammps.dir" / "x" / "WOODBEAM" / "fix_gear.cpp.o"
    core_obj = bld / "CMakeFiles" / "lammps.dir" / "x" / "BPM" / "bond_bpm.cpp.o"
    for o in (wb_obj, core_obj):
        o.parent.mkdir(parents=True)
        o.write_text("o")
    (bld / "woodbeam-checkout.txt").write_text(str(tmp_path / "gone"))
    p = _claim(ovl, bld, REPO)
    assert p.returncode == 0, p.stderr
    assert (ovl / "src" / "WOODBEAM").resolve() == REPO / "src" / "WOODBEAM"
    assert not wb_obj.exists() and core_obj.exists()
    assert (bld / "woodbeam-checkout.txt").read_text() == str(REPO)
    assert f"used by {tmp_path / 'gone'}" in p.stdout
    # claimed again by the same checkout: nothing is dropped, nothing is said
    wb_obj.write_text("o")
    p = _claim(ovl, bld, REPO)
    assert p.returncode == 0 and p.stdout == "" and wb_obj.exists()
    # a checkout without sources is an error, and the claim is left alone
    p = _claim(ovl, bld, tmp_path / "nothing")
    assert p.returncode == 1 and "has no src/WOODBEAM" in p.stderr
    assert (bld / "woodbeam-checkout.txt").read_text() == str(REPO)


def test_suite_refuses_another_checkouts_build(tmp_path):
    # an lmp whose cached build holds another checkout's styles: the suite stops at once
    lmp = tmp_path / "lmp"
    lmp.write_text("#!/bin/sh\n")
    lmp.chmod(0o755)
    (tmp_path / "woodbeam-checkout.txt").write_text(str(tmp_path / "elsewhere"))
    p = subprocess.run([sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider",
                        str(REPO / "unittest" / "python" / "test_validate_rules.py")],
                       capture_output=True, text=True, timeout=120, env={**os.environ, "WOODBEAM_LMP": str(lmp)})
    assert p.returncode == 2, p.stdout[-2000:]
    assert f"last built for the checkout {tmp_path / 'elsewhere'}, not for {REPO}" in " ".join(p.stdout.split())


def test_second_build_does_not_rebuild_lammps():
    # the test suite itself ran after a build: a further build compiles nothing
    p = subprocess.run(["cmake", "--build", str(BUILD), "--target", "lammps"], capture_output=True, text=True,
                       timeout=900)
    assert p.returncode == 0, p.stdout[-2000:]
    compiled = [l for l in p.stdout.splitlines() if "Building CXX object" in l]
    assert compiled == [], compiled[:5]


def test_wrong_lammps_source_dir_is_one_clear_message(tmp_path):
    p = subprocess.run(["cmake", "-S", str(REPO), "-B", str(tmp_path / "b"), f"-DLAMMPS_SOURCE_DIR={tmp_path}"],
                       capture_output=True, text=True, timeout=300)
    assert p.returncode != 0
    # CMake wraps long messages: compare with white space folded
    assert f"WOODBEAM: LAMMPS_SOURCE_DIR={tmp_path} is not a LAMMPS source tree" in " ".join(p.stderr.split())


def tarball():
    """The Debian tarball this build's LAMMPS tree was unpacked from (cache/src/lammps-V ->
    cache/download/lammps_V.orig.tar.*)."""
    ver = SOURCE.name.removeprefix("lammps-")
    found = sorted((SOURCE.parent.parent / "download").glob(f"lammps_{ver}.orig.tar.*"))
    if not found:
        pytest.skip("no downloaded LAMMPS tarball in the cache (LAMMPS_SOURCE_DIR build)")
    return found[0]


def test_checksum_mismatch_is_one_clear_message(tmp_path):
    t = tarball()
    (tmp_path / "download").mkdir()
    os.link(t, tmp_path / "download" / t.name)
    env = dict(os.environ, WOODBEAM_LAMMPS_SHA256="0" * 64)
    p = subprocess.run(["bash", str(FETCH), str(tmp_path), VERSION], capture_output=True, text=True, env=env)
    assert p.returncode != 0
    lines = p.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("WOODBEAM: checksum mismatch"), p.stderr
    assert not (tmp_path / "src").exists() or not any((tmp_path / "src").iterdir())


def test_good_tarball_unpacks_atomically(tmp_path):
    t = tarball()
    (tmp_path / "download").mkdir()
    os.link(t, tmp_path / "download" / t.name)
    p = subprocess.run(["bash", str(FETCH), str(tmp_path), VERSION], capture_output=True, text=True, timeout=600)
    assert p.returncode == 0, p.stderr
    root = Path(p.stdout.strip())
    assert (root / "src" / "version.h").read_text() == (SOURCE / "src" / "version.h").read_text()
    assert [d.name for d in (tmp_path / "src").iterdir()] == [root.name]   # no temp leftovers


@pytest.mark.parametrize("version,suite", SUITES.items())
def test_missing_apt_source_is_one_clear_message(tmp_path, version, suite):
    empty = tmp_path / "sources"
    empty.mkdir()
    env = dict(os.environ, WOODBEAM_APT_SOURCES=str(empty), WOODBEAM_NO_APT_SOURCE="1")
    p = subprocess.run(["bash", str(FETCH), str(tmp_path / "cache"), version], capture_output=True, text=True,
                       env=env)
    assert p.returncode != 0
    lines = p.stderr.strip().splitlines()
    assert len(lines) == 1 and f"no 'deb-src ... {suite} main' apt source" in lines[0], p.stderr


def _configure(tmp_path, *args):
    p = subprocess.run(["cmake", "-S", str(REPO), "-B", str(tmp_path / "b"), *args],
                       capture_output=True, text=True, timeout=300)
    return p.returncode, " ".join(p.stderr.split())   # CMake wraps long messages


def test_unsupported_lammps_version_is_one_clear_message(tmp_path):
    rc, err = _configure(tmp_path, "-DWOODBEAM_LAMMPS_VERSION=22Jul2025")
    assert rc != 0 and "WOODBEAM: WOODBEAM_LAMMPS_VERSION=22Jul2025 is not supported: choose 4Feb2025 or 4Jul2026" in err


def test_source_tree_of_an_unsupported_version_is_one_clear_message(tmp_path):
    tree = tmp_path / "lammps"
    (tree / "src").mkdir(parents=True)
    (tree / "cmake").mkdir()
    (tree / "cmake" / "CMakeLists.txt").write_text("")
    (tree / "src" / "version.h").write_text('#define LAMMPS_VERSION "22 Jul 2025"\n')
    rc, err = _configure(tmp_path, f"-DLAMMPS_SOURCE_DIR={tree}")
    assert rc != 0 and "WOODBEAM: this is LAMMPS 22 Jul 2025" in err
    assert "WOODBEAM supports LAMMPS 4Feb2025 and 4Jul2026" in err


def test_version_and_source_tree_that_disagree_is_one_clear_message(tmp_path):
    other = next(v for v in SUITES if v != VERSION)
    rc, err = _configure(tmp_path, f"-DLAMMPS_SOURCE_DIR={SOURCE}", f"-DWOODBEAM_LAMMPS_VERSION={other}")
    assert rc != 0
    assert f"WOODBEAM_LAMMPS_VERSION={other}, but LAMMPS_SOURCE_DIR={SOURCE} is LAMMPS {VERSION}" in err


def test_plugin_only_build_against_an_existing_tree(tmp_path, lmp):
    """WOODBEAM_PLUGIN_ONLY: the plugin alone, against a LAMMPS tree's headers."""
    if not (SOURCE / "src" / "version.h").exists():
        pytest.skip("no unpacked LAMMPS tree")
    b = tmp_path / "b"
    p = subprocess.run(["cmake", "-S", str(REPO), "-B", str(b), "-DWOODBEAM_PLUGIN_ONLY=on",
                        f"-DLAMMPS_SOURCE_DIR={SOURCE}"], capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stderr
    p = subprocess.run(["cmake", "--build", str(b)], capture_output=True, text=True, timeout=600)
    assert p.returncode == 0, p.stdout[-2000:]
    assert not (b / "lammps-configure.log").exists()      # no LAMMPS was configured
    res = lmp(f"plugin load {b / 'woodbeamplugin.so'}\nplugin list\n")
    listed = re.findall(r"(\w+) style plugin (\S+)", res.stdout)
    assert ("bond", "timoshenko") in listed and ("fix", "beam/break") in listed
