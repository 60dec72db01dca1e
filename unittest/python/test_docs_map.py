"""The documentation is a map: README.md stays short (at most 120 lines) and every link in
it and in doc/index.md leads to a file of the tree; doc/index.md names every page of doc/."""
import re
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
LINK = re.compile(r"\]\(([^)#\s]+)(?:#[^)]*)?\)")


def _links(path):
    return [m for m in LINK.findall(path.read_text()) if not re.match(r"[a-z]+://", m)]


def test_readme_is_short():
    n = len((REPO / "README.md").read_text().splitlines())
    assert n <= 120, f"README.md has {n} lines (at most 120: details belong in doc/)"


def test_links_lead_to_files():
    for page in (REPO / "README.md", REPO / "doc" / "index.md"):
        links = _links(page)
        assert links, page
        missing = [l for l in links if not (page.parent / l).exists()]
        assert not missing, (page.name, missing)


def test_the_index_names_every_page():
    listed = {(REPO / "doc" / l).resolve() for l in _links(REPO / "doc" / "index.md")}
    pages = [p for p in (REPO / "doc").iterdir() if p.suffix in (".md", ".rst") and p.name != "index.md"]
    missing = sorted(p.name for p in pages if p.resolve() not in listed)
    assert not missing, f"doc/index.md does not name {missing}"
