"""Layers import only downward: the physics layer imports nothing above it.

``pneumo_env/physics`` is the bottom layer (numba kernels over flat arrays). Every
module in it is parsed with ``ast`` and each of its imports, at module level or
inside a function, must be the standard library, numpy/numba, or
``pneumo_env.physics`` itself; never ``pneumo_env.plant``, ``pneumo_env.params``,
the env or anything else above it.
"""

from __future__ import annotations

import ast
import sys
from pathlib import Path

import pytest

import pneumo_env.physics.layout as layout_module

PHYSICS_DIR = Path(layout_module.__file__).parent
PACKAGE = "pneumo_env.physics"
ALLOWED_THIRD_PARTY = {"numpy", "numba"}
MODULES = sorted(PHYSICS_DIR.glob("*.py"))


def imported_modules(path: Path) -> list[tuple[int, str]]:
    """(line, absolute module name) for every import in the file, relative ones resolved."""
    tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))
    out = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            out += [(node.lineno, alias.name) for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                parts = PACKAGE.split(".")
                base = ".".join(parts[: len(parts) - node.level + 1])
                name = f"{base}.{node.module}" if node.module else base
            else:
                name = node.module or ""
            out.append((node.lineno, name))
    return out


def test_the_physics_package_has_modules() -> None:
    names = {p.stem for p in MODULES}
    assert {"layout", "valve", "cylinder", "rhs", "integrator", "reference_solver"} <= names


@pytest.mark.parametrize("path", MODULES, ids=lambda p: p.name)
def test_physics_module_imports_nothing_above_it(path: Path) -> None:
    for line, name in imported_modules(path):
        top = name.split(".")[0]
        if top == "pneumo_env":
            assert name == PACKAGE or name.startswith(PACKAGE + "."), (
                f"{path.name}:{line} imports {name}, above the physics layer"
            )
        else:
            assert top in ALLOWED_THIRD_PARTY or top in sys.stdlib_module_names, (
                f"{path.name}:{line} imports {name}"
            )


def test_layout_imports_nothing_from_the_package() -> None:
    """The contracts at the very bottom: layout.py depends on nothing."""
    assert not [n for _, n in imported_modules(PHYSICS_DIR / "layout.py") if "pneumo_env" in n]


def test_the_checker_sees_a_violation(tmp_path: Path) -> None:
    """The parser resolves absolute, relative and function-level imports (cannot pass vacuously)."""
    bad = tmp_path / "bad.py"
    bad.write_text(
        "from . import layout\n"
        "from ..plant import rest_state\n"
        "def f():\n"
        "    import pneumo_env.envs\n",
        encoding="utf-8",
    )
    names = [n for _, n in imported_modules(bad)]
    assert names == ["pneumo_env.physics", "pneumo_env.plant", "pneumo_env.envs"]
