"""The import graph of the Python tools tools/woodspec and tools/beamref (issue 31, item 3):

* every module imports alone, in a fresh interpreter (no hidden dependency on an import
  order that another module happens to provide);
* parsed with ast: the imports between a package's modules have no cycle, no module
  imports a private name (``_x``) of another, by ``from .m import _x`` or as an attribute
  ``m._x`` of an imported module, and every import of a package module is at module level
  (a function-local import is how a cycle hides);
* no Python file of the repository (tools, tests, benchmarks, examples) imports a private
  name of either package (``from beamref.frame import _x``);
* doc/specimen_tool.md lists every module of tools/woodspec.
"""
import ast
import os
import subprocess
import sys

import pytest

from conftest import REPO

TOOLS = REPO / "tools"
PACKAGES = ("woodspec", "beamref")


def modules(package):
    """The package's module names (its __init__ as the package name itself)."""
    return sorted(f[:-3] for f in os.listdir(TOOLS / package) if f.endswith(".py"))


def _module_of(package, mod, node):
    """[(imported package module, names imported from it, the name the module itself is
    bound to or None)] of an Import / ImportFrom node in module ``mod``; a name that is
    itself a module (from . import m) counts as that module."""
    mods = set(modules(package))
    if isinstance(node, ast.Import):
        out = []
        for a in node.names:
            parts = a.name.split(".")
            if parts[0] == package:
                out.append((parts[1] if len(parts) > 1 else "__init__", [], a.asname))
        return out
    if node.level == 0 and (node.module or "").split(".")[0] != package:
        return []
    if node.level > 1:
        raise AssertionError(f"{package}.{mod}: relative import beyond the package")
    parts = (node.module or "").split(".")
    target = parts[1] if node.level == 0 and len(parts) > 1 else (parts[0] if node.level == 1 and parts[0] else None)
    if target is None:          # from . import a, b  /  from package import a, b
        return [(a.name, [], a.asname or a.name) if a.name in mods else ("__init__", [a.name], None)
                for a in node.names]
    return [(target, [a.name for a in node.names], None)]


def import_graph(package):
    """{module: {imported module: line}} and a list of violations of the rules above."""
    graph, bad = {}, []
    for mod in modules(package):
        tree = ast.parse((TOOLS / package / f"{mod}.py").read_text())
        edges, bound = {}, {}
        top = set(map(id, tree.body))
        for node in ast.walk(tree):
            if not isinstance(node, (ast.Import, ast.ImportFrom)):
                continue
            for target, names, alias in _module_of(package, mod, node):
                if target == mod:
                    continue
                edges.setdefault(target, node.lineno)
                if id(node) not in top:
                    bad.append(f"{package}/{mod}.py:{node.lineno}: function-local import of {target}")
                for n in names:
                    if n.startswith("_"):
                        bad.append(f"{package}/{mod}.py:{node.lineno}: imports the private {target}.{n}")
                if alias:           # the module itself is bound to a name: check m._x below
                    bound[alias] = target
        for node in ast.walk(tree):
            if (isinstance(node, ast.Attribute) and isinstance(node.value, ast.Name) and node.value.id in bound
                    and node.attr.startswith("_") and not node.attr.startswith("__")):
                bad.append(f"{package}/{mod}.py:{node.lineno}: uses the private {bound[node.value.id]}.{node.attr}")
        graph[mod] = edges
    return graph, bad


def cycles(graph):
    """Every cycle found by a depth-first search (as module lists), [] if none."""
    found, state = [], {}

    def visit(m, path):
        state[m] = 1
        for t in sorted(graph.get(m, {})):
            if state.get(t) == 1:
                found.append(path[path.index(t):] + [t])
            elif t not in state:
                visit(t, path + [t])
        state[m] = 2
    for m in sorted(graph):
        if m not in state:
            visit(m, [m])
    return found


@pytest.mark.parametrize("package", PACKAGES)
def test_no_cycle_no_private_import_no_local_import(package):
    graph, bad = import_graph(package)
    assert not bad, "\n".join(bad)
    assert not cycles(graph), cycles(graph)


def test_no_private_name_of_the_tools_imported_anywhere():
    bad = []
    files = subprocess.run(["git", "ls-files", "*.py"], cwd=REPO, capture_output=True, text=True,
                           check=True).stdout.split()
    for f in files:
        if f.startswith(tuple(f"tools/{p}/" for p in PACKAGES)):
            continue            # inside the packages: test_no_cycle_no_private_import_no_local_import
        for node in ast.walk(ast.parse((REPO / f).read_text())):
            if (isinstance(node, ast.ImportFrom) and node.level == 0
                    and (node.module or "").split(".")[0] in PACKAGES):
                bad += [f"{f}:{node.lineno}: {node.module}.{a.name}" for a in node.names if a.name.startswith("_")]
    assert not bad, "\n".join(bad)


def test_the_checks_see_a_cycle_and_a_private_import():
    """The checker itself: a two-module cycle and the old graded_build's private imports."""
    assert cycles({"a": {"b": 1}, "b": {"a": 2}, "c": {"a": 3}}) == [["a", "b", "a"]]
    node = ast.parse("from .specimen import (Specimen, _Patch)").body[0]
    assert _module_of("woodspec", "graded_build", node) == [("specimen", ["Specimen", "_Patch"], None)]
    node = ast.parse("from woodspec import lammps_io as L, Params").body[0]
    assert _module_of("woodspec", "x", node) == [("lammps_io", [], "L"), ("__init__", ["Params"], None)]


@pytest.mark.parametrize("name", [f"{p}.{m}" if m != "__init__" else p
                                  for p in PACKAGES for m in modules(p) if m != "__main__"])
def test_module_imports_alone(name):
    env = dict(os.environ, PYTHONPATH=str(TOOLS))
    r = subprocess.run([sys.executable, "-c", f"import {name}"], env=env, capture_output=True, text=True,
                       stdin=subprocess.DEVNULL, timeout=60)
    assert r.returncode == 0, r.stderr


def test_doc_lists_every_woodspec_module():
    doc = (REPO / "doc" / "specimen_tool.md").read_text()
    listing = doc.split("tools/woodspec/            importable package")[1].split("```")[0]
    missing = [m for m in modules("woodspec") if f"{m}.py" not in listing]
    assert not missing, missing
