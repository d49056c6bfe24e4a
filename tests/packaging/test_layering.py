"""Layers: the library ``pneumo_env`` never imports the controllers or the agents.

Only the application layer — the command line and ``pneumo_env/policies.py``, the resolver of
policy names the CLI and the suite's workers use — imports them, locally inside functions.
"""

from __future__ import annotations

import ast
import subprocess
import sys
from pathlib import Path

import pneumo_env

PACKAGE = Path(pneumo_env.__file__).parent
UPPER = ("agents", "baselines")
CLI = {
    PACKAGE / "cli.py",
    PACKAGE / "evaluation" / "cli.py",
    PACKAGE / "evaluation" / "thesis_cli.py",
    PACKAGE / "policies.py",
    PACKAGE / "demo.py",
}


def _upper_imports(tree: ast.AST) -> list[tuple[ast.AST, str]]:
    """(node, module) of every import of an upper layer in ``tree``."""
    found = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            names = [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            names = [node.module]
        else:
            continue
        found += [(node, n) for n in names if n.split(".")[0] in UPPER]
    return found


def test_no_library_module_imports_agents_or_baselines():
    offenders = []
    for path in sorted(PACKAGE.rglob("*.py")):
        tree = ast.parse(path.read_text(), str(path))
        imports = _upper_imports(tree)
        if path in CLI:  # allowed inside a function only
            local = set()
            for fn in ast.walk(tree):
                if isinstance(fn, (ast.FunctionDef, ast.AsyncFunctionDef)):
                    local |= {id(node) for node, _ in _upper_imports(fn)}
            imports = [(n, m) for n, m in imports if id(n) not in local]
        offenders += [f"{path.relative_to(PACKAGE)}:{n.lineno} imports {m}" for n, m in imports]
    assert offenders == []


_PROBE = """
import importlib, pkgutil, sys
import pneumo_env
for info in pkgutil.walk_packages(pneumo_env.__path__, "pneumo_env."):
    importlib.import_module(info.name)
print(sorted(m for m in sys.modules if m.split(".")[0] in ("agents", "baselines")))
"""


def test_importing_every_library_module_loads_no_upper_layer():
    out = subprocess.run(
        [sys.executable, "-c", _PROBE], capture_output=True, text=True, timeout=300, check=True
    )
    assert out.stdout.strip() == "[]"
