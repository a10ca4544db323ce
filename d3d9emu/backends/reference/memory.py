"""What the reference backend may allocate: the memory a target or a draw needs, checked before it is taken.

A request larger than the memory available (Linux's MemAvailable, capped by $D3D9EMU_MEMORY_LIMIT in bytes
when set) fails at once with D3DError(E_OUTOFMEMORY) naming the size, instead of a MemoryError or the
system's out-of-memory killer part way through.
"""

from __future__ import annotations

import os
from collections.abc import Iterator
from contextlib import contextmanager

from ...constants import E_OUTOFMEMORY
from ...errors import D3DError

LIMIT_VARIABLE = "D3D9EMU_MEMORY_LIMIT"
MEMINFO = "/proc/meminfo"
# Smaller requests are not measured against MemAvailable (reading it costs a system call per draw).
UNCHECKED_BELOW = 16 << 20


def _mem_available() -> int | None:
    try:
        with open(MEMINFO, encoding="ascii") as info:
            for line in info:
                if line.startswith("MemAvailable:"):
                    return int(line.split()[1]) * 1024
    except (OSError, ValueError, IndexError):
        pass
    return None


def _limit() -> int | None:
    value = os.environ.get(LIMIT_VARIABLE)
    if not value:
        return None
    try:
        return int(value)
    except ValueError:
        raise ValueError(f"{LIMIT_VARIABLE} must be a number of bytes, not {value!r}") from None


def available_bytes() -> int | None:
    """The memory a request may take: MemAvailable capped by $D3D9EMU_MEMORY_LIMIT (None: unknown)."""
    known = [n for n in (_mem_available(), _limit()) if n is not None]
    return min(known) if known else None


def out_of_memory(what: str, nbytes: int, available: int | None = None) -> D3DError:
    """The D3DError(E_OUTOFMEMORY) of a request for ``nbytes`` for ``what``."""
    have = "" if available is None else f"; {available} bytes are available"
    return D3DError(E_OUTOFMEMORY, f"{what} needs {nbytes} bytes{have}")


def reserve(nbytes: int, what: str) -> None:
    """Raises out_of_memory(what, nbytes) when ``nbytes`` more than the memory available."""
    limit = _limit()
    if nbytes < UNCHECKED_BELOW and (limit is None or nbytes <= limit):
        return
    available = available_bytes()
    if available is not None and nbytes > available:
        raise out_of_memory(what, nbytes, available)


@contextmanager
def allocating(what: str, nbytes: int) -> Iterator[None]:
    """Turns a MemoryError inside into out_of_memory(what, nbytes)."""
    try:
        yield
    except MemoryError:
        raise out_of_memory(what, nbytes) from None
