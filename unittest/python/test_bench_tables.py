"""bench/README.md, the guide to the benchmarks: its results tables are what
bench/results_tables.py makes of bench/results/*.json, it stays short (<= 300 lines), carries no
history, and every heading another file cites by name exists.

Needs no LAMMPS build: run alone with
    /usr/bin/python3 -m pytest -q --noconftest unittest/python/test_bench_tables.py
"""
import re
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
README = REPO / "bench" / "README.md"
sys.path.insert(0, str(REPO / "bench"))
import results_tables  # noqa: E402

MAX_LINES = 300
# "15 Dec 2026", "2026-12-15", "issue 29", "issue #29" (as test_deck_comments.py), and the
# machine letters of earlier sessions
HISTORY = re.compile(r"\b(?:(?:Jan|Feb|Mar|Apr|May|Jun|Jul|Aug|Sep|Oct|Nov|Dec)[a-z]*\.? (?:19|20)\d\d"
                     r"|(?:19|20)\d\d-\d\d-\d\d|[Ii]ssues? #?\d+|[Mm]achine [AB]\b)")
# where other files cite the guide: bench/README.md, "Heading" or bench/README.md § 6
CITED = re.compile(r"bench/README(?:\.md)?`*,?\s*\"([^\"]{1,80})\"")
NUMBERED = re.compile(r"bench/README(?:\.md)?`*,?\s*§\s*\d")
SOURCES = ("README.md", "doc", "examples", "src", "unittest", "tools", "scripts", "bench")
SUFFIXES = {".md", ".rst", ".py", ".sh", ".lmp", ".txt", ".cpp", ".h", ".cmake"}


def test_tables_match_the_json_files():
    problems = results_tables.check(README)
    assert not problems, "\n".join(problems) + "\n(regenerate: /usr/bin/python3 bench/results_tables.py)"


def test_check_sees_a_changed_or_missing_table(tmp_path):
    text = README.read_text()
    m = results_tables.MARK.search(text)
    assert m, "no marked table in bench/README.md"
    body = m.group(3)
    digit = re.search(r"\d", body)
    changed = text[:m.start(3) + digit.start()] + str((int(digit.group()) + 1) % 10) + text[m.start(3) + digit.end():]
    (tmp_path / "changed.md").write_text(changed)
    assert results_tables.check(tmp_path / "changed.md")
    (tmp_path / "missing.md").write_text(text[:m.start()] + text[m.end():])
    assert any("no markers" in p for p in results_tables.check(tmp_path / "missing.md"))
    assert results_tables.main(["--check", "--readme", str(README)]) == 0
    assert results_tables.main(["--check", "--readme", str(tmp_path / "changed.md")]) == 1


def test_fill_is_idempotent():
    text = README.read_text()
    assert results_tables.fill(text) == text


def test_guide_is_short():
    n = len(README.read_text().splitlines())
    assert n <= MAX_LINES, f"bench/README.md has {n} lines (at most {MAX_LINES}): history lives in git"


def test_guide_has_no_history():
    hits = [f"{n}: {line.strip()}" for n, line in enumerate(README.read_text().splitlines(), 1)
            if HISTORY.search(line)]
    assert not hits, "\n".join(hits)


def _sources():
    for top in SOURCES:
        p = REPO / top
        files = [p] if p.is_file() else sorted(p.rglob("*"))
        for f in files:
            if not f.is_file() or "results" in f.relative_to(REPO).parts or f in (README, Path(__file__).resolve()):
                continue
            if f.suffix in SUFFIXES or f.name.startswith("in."):
                yield f


def test_cited_headings_exist():
    headings = {re.sub(r"^#+\s*", "", ln).strip() for ln in README.read_text().splitlines() if ln.startswith("#")}
    missing, numbered = [], []
    for f in _sources():
        try:
            text = f.read_text()
        except UnicodeDecodeError:
            continue
        flat = re.sub(r"\s*\n\s*(?:#\s*)?", " ", text)     # citations broken over (comment) lines
        rel = f.relative_to(REPO)
        missing += [f"{rel}: {name!r}" for name in CITED.findall(flat) if " ".join(name.split()) not in headings]
        numbered += [f"{rel}: {m.group()}" for m in NUMBERED.finditer(flat)]
    assert not missing, "headings cited but not in bench/README.md:\n" + "\n".join(missing)
    assert not numbered, "bench/README.md has no numbered sections:\n" + "\n".join(numbered)
