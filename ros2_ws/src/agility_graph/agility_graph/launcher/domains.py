"""DDS isolation of graph runs: every launcher run gets a ROS domain of its own, with
discovery kept on this host, unless the user joins one on purpose (``--domain-id N``).

A private domain is one that no other launcher run on this host holds (a lock file per
domain, held for the run; the lock dies with its process, so a killed run frees its domain)
and in which the launcher's first look finds no ROS node at all. Runs started at the same
instant therefore never share a domain, and a domain used by some other ROS 2 graph on the
host is skipped. The supervisor still watches for nodes that are not its own during the
run (:mod:`agility_graph.launcher.supervisor`) and refuses to report success if it sees one.
"""

from __future__ import annotations

import fcntl
import os
import tempfile
from pathlib import Path

#: The domain ids ROS 2 accepts: with Fast DDS, port 7400 + 250 * id must stay a valid port.
DOMAIN_MIN, DOMAIN_MAX = 0, 232
#: Where private domains are chosen from: the ids whose ports stay clear of Linux's
#: ephemeral port range (ROS 2's advice: 0..101), without the default 0.
PRIVATE = range(1, 102)
LOCK_DIR = Path(tempfile.gettempdir()) / "agility-domains"


class DomainError(ValueError):
    """A domain id that ROS 2 cannot use (one line: the value and the allowed range)."""


def parse_domain_id(text: object, what: str = "--domain-id") -> int:
    """``text`` as a domain id, or DomainError naming the value and the allowed range."""
    try:
        value = int(str(text).strip(), 10)
    except ValueError:
        raise DomainError(f"{what}={text!r} is not a domain id; allowed: an integer "
                          f"{DOMAIN_MIN}..{DOMAIN_MAX}") from None
    if not DOMAIN_MIN <= value <= DOMAIN_MAX:
        raise DomainError(f"{what}={value} is out of range; allowed: "
                          f"{DOMAIN_MIN}..{DOMAIN_MAX}")
    return value


def check_environment() -> None:
    """Validate an inherited ROS_DOMAIN_ID (DomainError if it is not a usable id)."""
    text = os.environ.get("ROS_DOMAIN_ID", "")
    if text.strip():
        parse_domain_id(text, "ROS_DOMAIN_ID")


class DomainLease:
    """A domain held by this process: the lock file stays locked until :meth:`release`."""

    def __init__(self, domain_id: int, fd: int | None, chosen: bool) -> None:
        self.domain_id = domain_id
        self._fd = fd
        self.chosen = chosen  #: picked here (True) or given by the user (False)

    def release(self) -> None:
        if self._fd is not None:
            os.close(self._fd)
            self._fd = None


def _try_lock(domain_id: int) -> int | None:
    LOCK_DIR.mkdir(parents=True, exist_ok=True)
    fd = os.open(LOCK_DIR / f"{domain_id}.lock", os.O_RDWR | os.O_CREAT, 0o666)
    try:
        fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except OSError:
        os.close(fd)
        return None
    os.ftruncate(fd, 0)
    os.write(fd, f"{os.getpid()}\n".encode())
    return fd


def lease(domain_id: int | None = None, skip: set[int] | None = None) -> DomainLease:
    """The given domain (locked if free of other launcher runs, but used either way: the
    user joins it on purpose), or else a free private one (RuntimeError if none is)."""
    if domain_id is not None:
        return DomainLease(domain_id, _try_lock(domain_id), False)
    skip = skip or set()
    start = os.getpid() % len(PRIVATE)
    order = [PRIVATE[(start + k) % len(PRIVATE)] for k in range(len(PRIVATE))]
    for d in order:
        if d in skip:
            continue
        fd = _try_lock(d)
        if fd is not None:
            return DomainLease(d, fd, True)
    raise RuntimeError(f"no free ROS domain among {PRIVATE.start}..{PRIVATE.stop - 1} "
                       "(every one is held by another run on this host)")


def child_environment(domain_id: int) -> dict[str, str]:
    """What a node of the run gets: its domain, discovery on this host only."""
    return {"ROS_DOMAIN_ID": str(domain_id), "ROS_AUTOMATIC_DISCOVERY_RANGE": "LOCALHOST",
            "ROS_STATIC_PEERS": ""}
