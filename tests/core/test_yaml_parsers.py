"""The strict YAML loader gives the same document and the same verdicts on libyaml's parser
as on PyYAML's Python one (the loader takes the fastest present)."""

from __future__ import annotations

import re
from pathlib import Path

import pytest
import yaml
from agility_sim import yaml_doc
from agility_sim.aircraft import BUNDLED_DIR
from agility_sim.yaml_doc import FastParser, PythonParser, YamlError, load_yaml, strict_loader

PY = strict_loader(PythonParser)
FAST = strict_loader(FastParser)

BAD = {
    "duplicate key": "a: 1\nb: 2\na: 3\n",
    "deep nesting": "x: " + "[" * (yaml_doc.MAX_DEPTH + 5) + "]" * (yaml_doc.MAX_DEPTH + 5),
    "alias in its own anchor": "a: &x [1, *x]\n",
    "alias flood": "a: &x 1\nb: [" + ", ".join(["*x"] * (yaml_doc.MAX_ALIASES + 1)) + "]\n",
    "alias bomb": "a: &a [1,1,1,1,1,1,1,1,1,1]\n" + "".join(
        f"{chr(98 + i)}: &{chr(98 + i)} [{', '.join(['*' + chr(97 + i)] * 10)}]\n"
        for i in range(6)),
    "syntax": "a: b: c\n",
    "unclosed flow": "a: [1, 2\n",
    "python tag": "a: !!python/object/apply:os.system ['true']\n",
    "tab indent": "a:\n\t- 1\n",
}


def _line(msg: str) -> str | None:
    m = re.search(r"line (\d+)", msg)
    return m.group(1) if m else None


@pytest.mark.parametrize("path", sorted(Path(BUNDLED_DIR).glob("*.yaml")), ids=lambda p: p.name)
def test_bundled_aircraft_files_load_the_same(path: Path) -> None:
    text = path.read_text()
    assert load_yaml(text, path.name, FAST) == load_yaml(text, path.name, PY)


@pytest.mark.parametrize("name", sorted(BAD))
def test_bad_documents_are_refused_by_both_at_the_same_line(name: str) -> None:
    errors = []
    for loader in (FAST, PY):
        with pytest.raises(YamlError) as info:
            load_yaml(BAD[name], "doc.yaml", loader)
        errors.append(str(info.value))
        assert "\n" not in str(info.value)
    assert _line(errors[0]) == _line(errors[1]), errors
    if name == "deep nesting":
        assert all(f"nested deeper than {yaml_doc.MAX_DEPTH} levels" in e for e in errors)


def test_the_default_loader_is_libyamls_where_pyyaml_has_it() -> None:
    assert issubclass(yaml_doc.StrictLoader, FastParser)
    assert (FastParser is not PythonParser) == yaml.__with_libyaml__
