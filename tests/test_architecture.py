"""The layering rules of docs/architecture.md, checked on the source.

- ``import d3d9emu`` needs only the runtime dependencies: it works with pytest and moderngl blocked, and the
  reference backend then renders.
- The import graph of the package has no cycle, function-level imports included (they may not hide one).
- Each layer imports only the layers below it; moderngl is imported only by the GL backend.
- No module reads another module's private names (``from m import _x``, or ``obj._x`` where ``_x`` is not
  defined in the reading module), in the package and in the tests.
"""

from __future__ import annotations

import ast
import subprocess
import sys
import textwrap
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
PACKAGE = ROOT / "d3d9emu"

# Lower layers never import higher ones. Within a layer, modules may import each other (without cycles).
LAYERS: list[tuple[str, tuple[str, ...]]] = [
    (
        "vocabulary",
        (
            "d3d9emu.errors",
            "d3d9emu.constants",
            "d3d9emu.structs",
            "d3d9emu.fvf",
            "d3d9emu.color",
            "d3d9emu.texformats",
        ),
    ),
    ("maths and state", ("d3d9emu.d3dx.math", "d3d9emu.state", "d3d9emu.interface", "d3d9emu.arguments")),
    ("fixed-function translation", ("d3d9emu.ffp",)),
    ("backends", ("d3d9emu.backends",)),
    (
        "D3D surface",
        (
            "d3d9emu.emu",
            "d3d9emu.resources",
            "d3d9emu.textures",
            "d3d9emu.device",
            "d3d9emu.stateblock",
            "d3d9emu.d3dx",
            "d3d9emu.headless",
            "d3d9emu.d3dutil",
            "d3d9emu.progress",
            "d3d9emu.animation",
            "d3d9emu.scene",
            "d3d9emu.vertex_memory",
            "d3d9emu.vertex_input",
            "d3d9emu.win32",
            "d3d9emu.tutorial",
        ),
    ),
    ("lab and tools", ("d3d9emu.lab", "d3d9emu.testing", "d3d9emu.cli", "d3d9emu.__main__")),
]
# The only upward edge: device.emu.explain_pixel loads the explainer of the lab when it is first asked for.
ALLOWED_UPWARD = {("d3d9emu.emu", "d3d9emu.lab.explain")}
# Function-level imports of project modules are allowed only where the importer is optional or a plug-in.
ALLOWED_LAZY = {
    ("d3d9emu.backends", "d3d9emu.backends.gl"),  # moderngl is needed only when GL is asked for
    ("d3d9emu.emu", "d3d9emu.lab.explain"),
    ("d3d9emu.cli", "d3d9emu.backends"),
    ("d3d9emu.cli", "d3d9emu.lab.goldens"),
    ("d3d9emu.cli", "d3d9emu.scene"),
}


def module_name(path: Path) -> str:
    parts = list(path.relative_to(ROOT).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


def package_modules() -> dict[str, Path]:
    return {module_name(p): p for p in sorted(PACKAGE.rglob("*.py"))}


@dataclass(frozen=True)
class Import:
    target: str
    lazy: bool  # inside a function
    line: int


def _type_checking_block(node: ast.AST) -> bool:
    return isinstance(node, ast.If) and "TYPE_CHECKING" in ast.unparse(node.test)


def _walk(tree: ast.AST, lazy: bool = False) -> Iterator[tuple[ast.AST, bool]]:
    for child in ast.iter_child_nodes(tree):
        if _type_checking_block(child):
            continue
        inner = lazy or isinstance(child, (ast.FunctionDef, ast.AsyncFunctionDef))
        yield child, inner
        yield from _walk(child, inner)


def imports_of(name: str, path: Path, modules: dict[str, Path]) -> list[Import]:
    """The project modules ``name`` imports (``from pkg import submodule`` resolves to the submodule)."""
    package = name if path.name == "__init__.py" else name.rpartition(".")[0]
    found = []
    for node, lazy in _walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            targets = [alias.name for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")[: len(package.split(".")) - node.level + 1]
                origin = ".".join(base + ([node.module] if node.module else []))
            else:
                origin = node.module or ""
            targets = [
                f"{origin}.{a.name}" if f"{origin}.{a.name}" in modules else origin for a in node.names
            ]
        else:
            continue
        found += [Import(t, lazy, node.lineno) for t in targets if t in modules and t != name]
    return found


def import_graph() -> dict[str, list[Import]]:
    modules = package_modules()
    return {name: imports_of(name, path, modules) for name, path in modules.items()}


def layer_of(module: str) -> int:
    if module == "d3d9emu":
        return len(LAYERS) - 1  # the package's __init__ gathers the public names of every layer
    best, index = -1, -1
    for i, (_, prefixes) in enumerate(LAYERS):
        for prefix in prefixes:
            if (module == prefix or module.startswith(prefix + ".")) and len(prefix) > best:
                best, index = len(prefix), i
    return index


def test_import_d3d9emu_needs_neither_pytest_nor_moderngl() -> None:
    code = textwrap.dedent(
        """
        import importlib.abc, sys, warnings

        class Blocked(importlib.abc.MetaPathFinder):
            def find_spec(self, name, path=None, target=None):
                if name.split(".")[0] in ("pytest", "_pytest", "moderngl", "glcontext"):
                    raise ModuleNotFoundError(f"blocked: {name}")
                return None

        sys.meta_path.insert(0, Blocked())
        import d3d9emu
        from d3d9emu import *
        from d3d9emu.headless import headless_device
        assert "d3d9emu.testing" not in sys.modules, "the package imported its pytest plugin"
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            device = headless_device(8, 8)
        assert any("reference backend" in str(w.message) for w in caught), [str(w.message) for w in caught]
        assert device.emu.backend.startswith("reference"), device.emu.backend
        device.SetRenderState(D3DRS_LIGHTING, FALSE)
        device.SetFVF(D3DFVF_XYZRHW | D3DFVF_DIFFUSE)
        import numpy as np
        quad = np.zeros(4, dtype=[("p", "<f4", 4), ("c", "<u4")])
        quad["p"] = [(-1, -1, 0.5, 1), (9, -1, 0.5, 1), (-1, 9, 0.5, 1), (9, 9, 0.5, 1)]
        quad["c"] = 0xFF336699
        device.Clear(0, None, D3DCLEAR_TARGET, 0, 1.0, 0)
        device.BeginScene()
        device.DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, quad, 20)
        device.EndScene()
        print(tuple(int(v) for v in device.GetRenderTarget(0).to_array()[4, 4]))
        """
    )
    command = [sys.executable, "-c", code]
    result = subprocess.run(command, capture_output=True, text=True, cwd=ROOT, timeout=120)
    assert result.returncode == 0, result.stderr
    assert result.stdout.strip() == "(51, 102, 153, 255)", result.stdout


def _cycles(graph: dict[str, list[str]]) -> list[list[str]]:
    """Strongly connected components of more than one module (Tarjan)."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    found: list[list[str]] = []

    def visit(node: str) -> None:
        index[node] = low[node] = len(index)
        stack.append(node)
        on_stack.add(node)
        for nxt in graph.get(node, []):
            if nxt not in index:
                visit(nxt)
                low[node] = min(low[node], low[nxt])
            elif nxt in on_stack:
                low[node] = min(low[node], index[nxt])
        if low[node] == index[node]:
            component = []
            while True:
                member = stack.pop()
                on_stack.discard(member)
                component.append(member)
                if member == node:
                    break
            if len(component) > 1:
                found.append(sorted(component))

    for node in sorted(graph):
        if node not in index:
            visit(node)
    return found


def test_the_import_graph_has_no_cycle() -> None:
    graph = {name: sorted({i.target for i in imports}) for name, imports in import_graph().items()}
    assert _cycles(graph) == []


def test_function_level_imports_hide_nothing() -> None:
    lazy = [
        (name, i.target, i.line)
        for name, imports in import_graph().items()
        for i in imports
        if i.lazy and (name, i.target) not in ALLOWED_LAZY
    ]
    assert lazy == [], "import these at module level (or explain the exception in ALLOWED_LAZY)"


def test_each_layer_imports_only_layers_below() -> None:
    wrong = []
    for name, imports in import_graph().items():
        assert layer_of(name) >= 0, f"{name} belongs to no layer of LAYERS"
        for i in imports:
            if layer_of(i.target) > layer_of(name) and (name, i.target) not in ALLOWED_UPWARD:
                wrong.append(f"{name}:{i.line} imports {i.target}")
    assert wrong == []


def test_the_two_backends_do_not_know_each_other() -> None:
    wrong = [
        f"{name} imports {i.target}"
        for name, imports in import_graph().items()
        for i in imports
        if (name.startswith("d3d9emu.backends.gl") and i.target.startswith("d3d9emu.backends.reference"))
        or (name.startswith("d3d9emu.backends.reference") and i.target.startswith("d3d9emu.backends.gl"))
    ]
    assert wrong == []


def test_only_the_gl_backend_imports_moderngl() -> None:
    wrong = []
    for name, path in package_modules().items():
        if name.startswith("d3d9emu.backends.gl"):
            continue
        for node, _ in _walk(ast.parse(path.read_text(encoding="utf-8"))):
            names = []
            if isinstance(node, ast.Import):
                names = [a.name for a in node.names]
            elif isinstance(node, ast.ImportFrom) and not node.level:
                names = [node.module or ""]
            wrong += [f"{name}:{node.lineno}" for n in names if n.split(".")[0] == "moderngl"]
    assert wrong == []


# --- private names --------------------------------------------------------------------------------
def _private(name: str) -> bool:
    # _x is private; __dunder__ and enum's _sunder_ names (_value2member_map_) are Python's API, and
    # D3DMATRIX's _11 .. _44 are D3D9's own field names
    if not name.startswith("_") or name.endswith("_"):
        return False
    return not (len(name) == 3 and name[1] in "1234" and name[2] in "1234")


def _defined_names(tree: ast.AST) -> set[str]:
    """Every name a module defines: functions, classes, assignment targets, attributes assigned."""
    names: set[str] = set()
    for node in ast.walk(tree):
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)):
            names.add(node.name)
        elif isinstance(node, ast.Name) and isinstance(node.ctx, ast.Store):
            names.add(node.id)
        elif isinstance(node, ast.Attribute) and isinstance(node.ctx, ast.Store):
            names.add(node.attr)
        elif isinstance(node, ast.arg):
            names.add(node.arg)
        elif isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name):
            names.add(node.target.id)
        elif isinstance(node, ast.keyword) and node.arg:
            names.add(node.arg)
    return names


def private_reads(path: Path) -> list[str]:
    tree = ast.parse(path.read_text(encoding="utf-8"))
    own = _defined_names(tree)
    wrong = []
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom):
            wrong += [f"{path.name}:{node.lineno} imports {a.name}" for a in node.names if _private(a.name)]
        elif (
            isinstance(node, ast.Attribute)
            and _private(node.attr)
            and node.attr not in own
            and ast.unparse(node.value) not in ("self", "cls", "super()")  # a class's own, inherited or not
        ):
            wrong += [f"{path.name}:{node.lineno} reads {ast.unparse(node)}"]
    return wrong


@pytest.mark.parametrize(
    "path",
    sorted(PACKAGE.rglob("*.py")) + sorted((ROOT / "tests").rglob("*.py")),
    ids=lambda p: str(p.relative_to(ROOT)),
)
def test_no_module_reads_another_modules_private_names(path: Path) -> None:
    allowed = {"sys._getframe", "os._exit"}
    assert [w for w in private_reads(path) if w.split(" reads ")[-1] not in allowed] == []


def test_architecture_page_names_every_part_of_the_package() -> None:
    """docs/architecture.md matches the tree: every module and sub-package is named on the page."""
    page = (ROOT / "docs" / "architecture.md").read_text(encoding="utf-8")
    missing = []
    for path in sorted(PACKAGE.iterdir()):
        if path.name.startswith(("_", ".")) or path.name == "py.typed" or path.suffix not in (".py", ""):
            continue
        name = f"{path.name}/" if path.is_dir() else path.stem
        if name not in page:
            missing.append(name)
    for folder in ("backends/gl/", "backends/reference/", "ffp/key.py", "ffp/uniforms.py", "ffp/drawcall.py"):
        if folder not in page:
            missing.append(folder)
    assert missing == []
