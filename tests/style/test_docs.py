"""The docs travel with the code: nothing in the repository points at a file a clone does
not have, and every ``docs/*.md`` the code cites exists."""

from __future__ import annotations

import re
import subprocess

from conftest import ROOT

#: the rationale files that were never in the repository, the shared notes, issue numbers
FORBIDDEN = re.compile("|".join([r"METRICS" r"\.md", r"DESIGN" r"\.md", r"\.\./" r"shared",
                                 r"\b[Ii]ssues? " r"\d"]))


def tracked_text_files():
    out = subprocess.run(["git", "ls-files"], cwd=ROOT, capture_output=True, text=True,
                         check=True).stdout.split()
    for name in out:
        if name.startswith("bags/") or not name.endswith((".py", ".md", ".yaml", ".txt",
                                                           ".xml", ".cfg", ".toml", ".ini")):
            continue
        path = ROOT / name
        if path.is_file():
            yield name, path.read_text(errors="replace")


def test_no_reference_to_files_outside_the_repository():
    bad = [f"{name}:{i}: {line.strip()}" for name, text in tracked_text_files()
           for i, line in enumerate(text.splitlines(), 1) if FORBIDDEN.search(line)]
    assert not bad, "\n".join(bad)


def test_cited_docs_exist():
    cited = {m for _, text in tracked_text_files()
             for m in re.findall(r"docs/([a-z0-9_]+\.md)", text)}
    assert cited, "the code cites no docs at all?"
    missing = sorted(c for c in cited if not (ROOT / "docs" / c).is_file())
    assert not missing, missing
