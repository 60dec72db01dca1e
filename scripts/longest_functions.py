#!/usr/bin/python3
"""Print the longest functions of each folder given (default: src/WOODBEAM tools examples bench unittest).

usage: /usr/bin/python3 scripts/longest_functions.py [--top N] [DIR ...]
Python functions are measured with ast (def line to last line); C++ functions by brace
matching from the line that opens a top-level body (a function or a member function
defined outside its class; bodies inside a class or struct count as their own entries).
"""
import argparse
import ast
import pathlib
import re

def py_functions(path):
    try:
        tree = ast.parse(path.read_text())
    except (SyntaxError, UnicodeDecodeError):
        return []
    return [(n.end_lineno - n.lineno + 1, f"{path}:{n.lineno} {n.name}")
            for n in ast.walk(tree) if isinstance(n, (ast.FunctionDef, ast.AsyncFunctionDef))]


def cpp_functions(path):
    """Top-level (namespace-level) bodies that follow a signature: functions."""
    out, lines = [], path.read_text(errors="replace").splitlines()
    depth, start, name, ns_depth = 0, None, None, 0
    for k, raw in enumerate(lines):
        line = re.sub(r"//.*", "", raw)
        if "{" in line and depth == ns_depth and start is None:
            if re.match(r"\s*(namespace|extern)\b", line):
                ns_depth += line.count("{") - line.count("}")
            elif not re.match(r"\s*(struct|class|enum|union)\b", line):
                head = " ".join(lines[max(0, k - 6):k + 1])
                names = re.findall(r"([A-Za-z_~][\w:~]*)\s*\(", head)
                names = [s for s in names if s not in ("if", "for", "while", "switch", "return", "sizeof")]
                if names:
                    scoped = [s for s in names if "::" in s and not s.startswith("std::")]
                    start, name = k, (scoped or names)[0]
        depth += line.count("{") - line.count("}")
        if start is not None and depth == ns_depth:
            out.append((k - start + 1, f"{path}:{start + 1} {name}"))
            start = None
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("dirs", nargs="*", default=["src/WOODBEAM", "tools", "examples", "bench", "unittest"])
    ap.add_argument("--top", type=int, default=3)
    args = ap.parse_args()
    for d in args.dirs:
        found = []
        for p in sorted(pathlib.Path(d).rglob("*")):
            if p.suffix == ".py":
                found += py_functions(p)
            elif p.suffix in (".cpp", ".h"):
                found += cpp_functions(p)
        found.sort(key=lambda t: -t[0])
        print(d)
        for n, where in found[:args.top]:
            print(f"  {n:4d} lines  {where}")


if __name__ == "__main__":
    main()
