"""Shared fixtures: a small device on the default backend."""

from __future__ import annotations

from collections.abc import Iterator

import pytest
from helpers import make_device

from d3d9emu import IDirect3DDevice9


def pytest_addoption(parser: pytest.Parser) -> None:
    parser.addoption(
        "--fuzz-sequences",
        type=int,
        default=0,
        help="sequences per case of tests/test_fuzz.py (default: its own few hundred)",
    )


@pytest.fixture
def device() -> Iterator[IDirect3DDevice9]:
    dev = make_device()
    yield dev
    dev.Release()
