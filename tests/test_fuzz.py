"""The seeded fuzzer of the D3D surface (d3d9emu.lab.fuzz) in the default run: a few hundred random call
sequences mixing valid and invalid arguments, on both backends and both error modes.

Each call must end in D3DError (or, on an errors="return" device, an HRESULT) or succeed; a failed call
must leave ``device.emu.snapshot()`` and the pixels as they were; a sequence played twice must give the
same results and pixels. ``pytest --fuzz-sequences N`` plays N sequences per case instead (the long
mode); ``python -m d3d9emu.lab.fuzz`` prints what it finds.
"""

from __future__ import annotations

import pytest

from d3d9emu.lab.fuzz import fuzz

CASES = [
    ("gl", "raise", 300),
    ("gl", "return", 100),
    ("reference", "raise", 100),
    ("reference", "return", 50),
]


@pytest.mark.parametrize(("backend", "errors", "default_count"), CASES)
def test_random_call_sequences_keep_the_promises(
    backend: str, errors: str, default_count: int, request: pytest.FixtureRequest
) -> None:
    count = request.config.getoption("--fuzz-sequences") or default_count
    findings = fuzz(seed=9, first=0, count=count, backend=backend, errors=errors)
    assert findings == [], "\n".join(
        f"sequence {f.sequence} call {f.call} {f.method}: {f.problem}" for f in findings[:20]
    )
