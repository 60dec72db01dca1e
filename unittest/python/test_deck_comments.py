"""Decks and style pages say what a thing is, not when it changed: no date and no issue
number in a deck (examples/**/*.lmp, examples/*/in.*) or a style page (doc/*.rst);
history lives in git."""
import re
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]

MONTHS = "Jan|Feb|Mar|Apr|May|Jun|Jul|Aug|Sep|Oct|Nov|Dec"
# "15 Dec 2026", "Dec 2026", "2026-12-15", "issue 29", "issue #29"; not LAMMPS' version
# names (4Feb2025, 4Jul2026: no space)
HISTORY = re.compile(rf"\b(?:(?:{MONTHS})[a-z]*\.? (?:19|20)\d\d|(?:19|20)\d\d-\d\d-\d\d|[Ii]ssues? #?\d+)")
FILES = sorted([*(REPO / "examples").glob("**/*.lmp"), *(REPO / "examples").glob("*/in.*"),
                *(REPO / "doc").glob("*.rst")])


def test_the_pattern_sees_history():
    for text in ("Before 15 Dec 2026 (damp 50)", "measured Dec. 2026", "on 2026-12-15", "issue 29", "(issue #7)"):
        assert HISTORY.search(text), text
    for text in ("LAMMPS 4Feb2025 or 4Jul2026", "thermo 2000", "run 200000", "seed 2026"):
        assert not HISTORY.search(text), text


@pytest.mark.parametrize("path", FILES, ids=[str(p.relative_to(REPO)) for p in FILES])
def test_no_date_or_issue_number(path):
    hits = [f"{path.relative_to(REPO)}:{n}: {line.strip()}" for n, line in enumerate(path.read_text().splitlines(), 1)
            if HISTORY.search(line)]
    assert not hits, "\n".join(hits)
