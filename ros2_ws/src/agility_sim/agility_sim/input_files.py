"""Reading the files a user names, safely, and keeping outputs off them.

Every user-supplied input file (aircraft file, channel map, CSV time history, run records)
is read through :func:`read_bytes` / :func:`read_text`: regular files only (a FIFO, device
or socket is refused before it is opened, so nothing blocks or streams forever), at most a
size limit, and every problem is one :class:`InputFileError` line naming the file.
:func:`refuse_overwrite` keeps an output path from being one of the run's input files.
"""

from __future__ import annotations

import os
import stat
from collections.abc import Iterable
from pathlib import Path

from agility_sim.errors import AgilityError

MIB = 1024 * 1024
#: Largest YAML document (aircraft file, channel map) [bytes]; a real one is a few kB.
MAX_YAML_BYTES = 1 * MIB
#: Largest CSV time history [bytes] (about 2 million rows of 30 channels).
MAX_CSV_BYTES = 1024 * MIB
#: Largest JSON run record [bytes].
MAX_JSON_BYTES = 64 * MIB

_KINDS = ((stat.S_ISFIFO, "a FIFO (named pipe)"), (stat.S_ISCHR, "a character device"),
          (stat.S_ISBLK, "a block device"), (stat.S_ISSOCK, "a socket"),
          (stat.S_ISDIR, "a directory"))


class InputFileError(AgilityError):
    """A user-supplied input file that cannot be read: names the file and the problem."""

    def __init__(self, path: str | os.PathLike, what: str, problem: str) -> None:
        super().__init__(f"{path}: cannot read the {what}: {problem}")
        self.path = str(path)
        self.problem = problem


def _size_text(n: int) -> str:
    return f"{n / MIB:g} MiB" if n >= MIB else f"{n} bytes"


def _not_regular(mode: int) -> str | None:
    for test, name in _KINDS:
        if test(mode):
            return f"it is {name}; allowed: a regular file"
    return None if stat.S_ISREG(mode) else "not a regular file"


def check_regular_file(path: str | os.PathLike, what: str = "input file") -> os.stat_result:
    """The file's stat if ``path`` is a regular file (symlinks followed), else InputFileError."""
    try:
        st = os.stat(path)
    except FileNotFoundError:
        raise InputFileError(path, what, "no such file") from None
    except OSError as exc:
        raise InputFileError(path, what, exc.strerror or str(exc)) from None
    problem = _not_regular(st.st_mode)
    if problem:
        raise InputFileError(path, what, problem)
    return st


def read_bytes(path: str | os.PathLike, what: str = "input file",
               limit: int = MAX_YAML_BYTES) -> bytes:
    """The content of a regular file of at most ``limit`` bytes (InputFileError otherwise)."""
    st = check_regular_file(path, what)
    too_big = f"larger than the {_size_text(limit)} limit"
    if st.st_size > limit:
        raise InputFileError(path, what, f"{_size_text(st.st_size)} is {too_big}")
    try:
        # non-blocking: a FIFO swapped in after the check still cannot block the open
        fd = os.open(path, os.O_RDONLY | os.O_NONBLOCK | getattr(os, "O_CLOEXEC", 0))
    except OSError as exc:
        raise InputFileError(path, what, exc.strerror or str(exc)) from None
    try:
        problem = _not_regular(os.fstat(fd).st_mode)
        if problem:
            raise InputFileError(path, what, problem)
        parts, total = [], 0
        while True:
            chunk = os.read(fd, min(MIB, limit + 1 - total))
            if not chunk:
                break
            parts.append(chunk)
            total += len(chunk)
            if total > limit:  # the file grew while being read
                raise InputFileError(path, what, too_big)
    except OSError as exc:
        raise InputFileError(path, what, exc.strerror or str(exc)) from None
    finally:
        os.close(fd)
    return b"".join(parts)


def read_text(path: str | os.PathLike, what: str = "input file",
              limit: int = MAX_YAML_BYTES) -> str:
    """A UTF-8 text file (a byte-order mark is dropped), read like :func:`read_bytes`."""
    data = read_bytes(path, what, limit)
    try:
        return data.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        raise InputFileError(path, what, f"not a UTF-8 text file (byte {exc.start})") from None


def refuse_overwrite(output: str | os.PathLike, inputs: Iterable[str | os.PathLike | None],
                     option: str) -> None:
    """AgilityError if ``output`` already is one of ``inputs`` (same file, any spelling)."""
    out = Path(output)
    if not out.exists():
        return
    for inp in inputs:
        if inp is None:
            continue
        try:
            same = os.path.samefile(out, inp)
        except OSError:
            continue
        if same:
            raise AgilityError(f"{option} {output}: that is the input file {inp}; refusing to "
                               "overwrite an input, give another path")


__all__ = ["InputFileError", "MAX_CSV_BYTES", "MAX_JSON_BYTES", "MAX_YAML_BYTES",
           "check_regular_file", "read_bytes", "read_text", "refuse_overwrite"]
