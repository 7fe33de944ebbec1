"""Point the ROS wheels' exported CMake include paths at this venv's Python and numpy.

The rosidl message wheels were built in a manylinux container, so their exported
targets name `/opt/python/cp311-cp311/include/python3.11` and that container's numpy
include directory. This rewrites those paths, in place and only inside the venv, to the
real ones. It is idempotent: a second run changes nothing.
"""

from __future__ import annotations

import pathlib
import re
import sys
import sysconfig

import numpy


def main() -> int:
    prefix = pathlib.Path(sys.prefix)
    python_inc = sysconfig.get_paths()["include"]
    numpy_inc = numpy.get_include()
    build_root = r"/opt/python/cp\d+-cp\d+"
    site = build_root + r"/lib/python3\.\d+/site-packages/numpy/"
    patterns = [
        (re.compile(site + r"_core/include"), numpy_inc),
        (re.compile(site + r"core/include"), numpy_inc),
        (re.compile(build_root + r"/include/python3\.\d+"), python_inc),
    ]
    changed = 0
    for path in (prefix / "share").glob("*/cmake/*.cmake"):
        text = path.read_text()
        if "/opt/python/" not in text:
            continue
        new = text
        for pattern, repl in patterns:
            new = pattern.sub(repl, new)
        if new != text:
            path.write_text(new)
            changed += 1
    print(f"fix_cmake_paths: {changed} CMake export file(s) repointed to {python_inc}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
