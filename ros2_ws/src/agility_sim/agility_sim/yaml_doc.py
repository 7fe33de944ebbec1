"""The one YAML loader of the project's user files (aircraft files, channel maps, specs).

Safe (plain data only: no Python tags), strict where YAML's defaults lie quietly:

- a key given twice in one mapping is an error naming both lines (YAML requires unique keys;
  PyYAML would let the last one win);
- nesting deeper than :data:`MAX_DEPTH`, more than :data:`MAX_ALIASES` aliases and an alias
  inside its own anchor are errors (no recursion overflow, no alias bombs, no cycles).

Every problem is one :class:`YamlError` line with its line number.

The text is scanned and parsed by libyaml (PyYAML's C extension) where it is present, five
times faster on a bundled aircraft file than PyYAML's Python scanner; the composing, where
the checks above sit, is Python either way, so both give the same document and the same
errors.
"""

from __future__ import annotations

import yaml
from yaml.composer import Composer
from yaml.constructor import ConstructorError, SafeConstructor
from yaml.events import AliasEvent
from yaml.nodes import MappingNode, SequenceNode
from yaml.parser import Parser
from yaml.reader import Reader
from yaml.resolver import Resolver
from yaml.scanner import Scanner

from agility_sim.errors import AgilityError


class PythonParser(Reader, Scanner, Parser):
    """PyYAML's scanner and parser in Python (events only)."""

    def __init__(self, stream) -> None:
        Reader.__init__(self, stream)
        Scanner.__init__(self)
        Parser.__init__(self)


try:  # libyaml's scanner and parser, the same events from C
    from yaml._yaml import CParser as FastParser
except ImportError:  # PyYAML built without libyaml
    FastParser = PythonParser

MAX_DEPTH = 50  #: deepest nesting of collections accepted
MAX_ALIASES = 1000  #: most alias (``*name``) uses accepted in one document
#: most nodes of the document with every alias expanded (an alias bomb stays small as
#: text and as a graph, but explodes for whoever walks it)
MAX_EXPANDED_NODES = 1_000_000
_MERGE = "tag:yaml.org,2002:merge"
#: libyaml's wording when its scanner meets its own nesting limit (it may look ahead of ours)
LIBYAML_DEPTH = "exceeded maximum nesting depth"


class YamlError(AgilityError):
    """A YAML document that is not accepted: ``problem`` says what and where."""

    def __init__(self, source: str, problem: str) -> None:
        super().__init__(f"{source}: {problem}")
        self.source = source
        self.problem = problem


class _Limit(Exception):
    def __init__(self, problem: str) -> None:
        super().__init__(problem)
        self.problem = problem


class _Strict(Composer, SafeConstructor, Resolver):
    """A safe loader that refuses duplicate keys, deep nesting and alias floods; the parser
    (the events) is mixed in by :func:`strict_loader`. Composer comes before it, so its
    Python ``compose_node`` (checked here) runs on the parser's events."""

    _parser: type = PythonParser

    def __init__(self, stream) -> None:
        self._parser.__init__(self, stream)
        Composer.__init__(self)
        SafeConstructor.__init__(self)
        Resolver.__init__(self)
        self._depth = 0
        self._aliases = 0
        self._open: set[str] = set()  # anchors of the collections being composed

    def compose_node(self, parent, index):
        if self.check_event(AliasEvent):
            event = self.peek_event()
            self._aliases += 1
            if self._aliases > MAX_ALIASES:
                raise _Limit(f"more than {MAX_ALIASES} aliases (line {event.start_mark.line + 1})")
            if event.anchor in self._open:
                raise _Limit(f"alias *{event.anchor} inside its own anchor "
                             f"(line {event.start_mark.line + 1}); cycles are not allowed")
            return super().compose_node(parent, index)
        event = self.peek_event()
        anchor = getattr(event, "anchor", None)
        self._depth += 1
        if anchor:
            self._open.add(anchor)
        try:
            if self._depth > MAX_DEPTH:
                raise _Limit(f"nested deeper than {MAX_DEPTH} levels "
                             f"(line {event.start_mark.line + 1})")
            return super().compose_node(parent, index)
        finally:
            self._depth -= 1
            self._open.discard(anchor)

    def construct_mapping(self, node, deep=False):
        if isinstance(node, MappingNode):
            seen: dict[object, int] = {}
            for key_node, _ in node.value:
                if key_node.tag == _MERGE:
                    continue
                key = self.construct_object(key_node, deep=True)
                line = key_node.start_mark.line + 1
                try:
                    first = seen.get(key)
                    seen.setdefault(key, line)
                except TypeError:  # unhashable: the base constructor says so
                    continue
                if first is not None:
                    where = f"twice on line {line}" if first == line else \
                        f"at lines {first} and {line}"
                    raise _Limit(f"duplicate key {key!r} {where}; each key may appear once")
        return super().construct_mapping(node, deep)


def strict_loader(parser: type) -> type:
    """The strict loader class on ``parser`` (:data:`FastParser` or :class:`PythonParser`)."""
    return type(f"Strict{parser.__name__}", (_Strict, parser), {"_parser": parser})


#: the loader :func:`load_yaml` uses: the strict checks on the fastest parser present
StrictLoader = strict_loader(FastParser)


def _expanded_size(node, memo: dict[int, int]) -> int:
    """Nodes of ``node``'s tree with aliases expanded (shared nodes counted per use)."""
    key = id(node)
    if key not in memo:
        if isinstance(node, MappingNode):
            kids = [n for pair in node.value for n in pair]
        elif isinstance(node, SequenceNode):
            kids = node.value
        else:
            kids = []
        memo[key] = 1 + sum(_expanded_size(k, memo) for k in kids)
    return memo[key]


def _where(exc: yaml.YAMLError) -> str:
    mark = getattr(exc, "problem_mark", None) or getattr(exc, "context_mark", None)
    return f" (line {mark.line + 1})" if mark else ""


def load_yaml(text: str, source: str, loader_class: type = StrictLoader) -> object:
    """Parse one YAML document; YamlError (one line) on anything not accepted."""
    loader = loader_class(text)
    try:
        node = loader.get_single_node()
        if node is None:
            return None
        if _expanded_size(node, {}) > MAX_EXPANDED_NODES:
            raise _Limit(f"expands to more than {MAX_EXPANDED_NODES:,} values through its "
                         "aliases")
        return loader.construct_document(node)
    except _Limit as exc:
        raise YamlError(source, exc.problem) from None
    except ConstructorError as exc:
        problem = (exc.problem or "cannot be read").split("\n")[0]
        raise YamlError(source, f"not accepted YAML: {problem}{_where(exc)}") from None
    except yaml.YAMLError as exc:
        problem = (getattr(exc, "problem", None) or "syntax error").split("\n")[0]
        if LIBYAML_DEPTH in problem:  # libyaml's own depth limit, met before ours
            raise YamlError(source, f"nested deeper than {MAX_DEPTH} levels{_where(exc)}") \
                from None
        raise YamlError(source, f"not valid YAML: {problem}{_where(exc)}") from None
    except RecursionError:  # belt and braces: the depth limit comes first
        raise YamlError(source, f"nested deeper than {MAX_DEPTH} levels") from None
    finally:
        loader.dispose()


__all__ = ["MAX_ALIASES", "MAX_DEPTH", "MAX_EXPANDED_NODES", "FastParser", "PythonParser",
           "StrictLoader", "YamlError", "load_yaml", "strict_loader"]
