"""The shape of the house: no import cycles, packages that import only those below them,
stages that never call one another, registries that match the README, and an import of
suspctl that loads nothing heavy."""

from __future__ import annotations

import ast
import re
import subprocess
import sys

import pytest

from conftest import REPO
from suspctl.registry import ALL

PACKAGE = REPO / "suspctl"

LAYERS = [
    {"errors", "tree", "section", "limits", "serial", "fingerprint", "registry", "artifacts",
     "cache", "kernels", "conic", "threads", "simd"},
    {"roads"},
    {"vehicles"},
    {"controllers"},
    {"evaluation"},
    {"actuators"},
    {"simulation", "synthesis"},
    {"config"},
    {"reporting"},
    {"stages"},
    {"pipeline"},
    {"cli", "__init__"},
]
"""The top-level modules and packages of suspctl, lowest first: each imports only from its
own layer or those below it (within a layer, only between modules of one package)."""


def _module_name(path) -> str:
    parts = path.relative_to(REPO).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def _type_checking(node) -> bool:
    return isinstance(node, ast.If) and "TYPE_CHECKING" in ast.unparse(node.test)


def _imports(tree: ast.AST, modules) -> set[str]:
    """Every suspctl module a module imports, at the top or inside functions
    (``from suspctl import tree`` imports suspctl.tree, not suspctl)."""
    found = set()
    for node in ast.walk(tree):
        if _type_checking(node):
            node.body = []
        if isinstance(node, ast.ImportFrom) and node.module and node.module.startswith("suspctl"):
            subs = {f"{node.module}.{a.name}" for a in node.names} & modules
            found |= subs if subs else {node.module}
        elif isinstance(node, ast.Import):
            found.update(a.name for a in node.names if a.name.startswith("suspctl"))
    return found & modules


@pytest.fixture(scope="module")
def graph() -> dict[str, set[str]]:
    paths = {_module_name(p): p for p in PACKAGE.rglob("*.py")}
    return {name: _imports(ast.parse(path.read_text()), set(paths)) - {name}
            for name, path in paths.items()}


def _layer(module: str) -> int:
    top = module.split(".")[1] if "." in module else "__init__"
    return next(i for i, names in enumerate(LAYERS) if top in names)


def test_every_module_belongs_to_a_layer(graph):
    for module in graph:
        _layer(module)


def test_no_module_imports_one_of_a_higher_layer(graph):
    upward = [(a, b) for a, bs in graph.items() for b in bs if _layer(b) > _layer(a)]
    assert not upward


def test_packages_of_one_layer_do_not_import_each_other(graph):
    def top(m):
        return m.split(".")[1] if "." in m else "__init__"

    across = [(a, b) for a, bs in graph.items() for b in bs
              if _layer(a) == _layer(b) and top(a) != top(b) and _layer(a) > 0]
    assert not across


def test_there_are_no_import_cycles(graph):
    """Tarjan's strongly connected components: each must be a single module."""
    index, low, stack, on, cycles = {}, {}, [], set(), []

    def visit(v):
        index[v] = low[v] = len(index)
        stack.append(v)
        on.add(v)
        for w in graph[v]:
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            component = []
            while True:
                w = stack.pop()
                on.discard(w)
                component.append(w)
                if w == v:
                    break
            if len(component) > 1:
                cycles.append(sorted(component))

    for v in graph:
        if v not in index:
            visit(v)
    assert not cycles


def test_stages_do_not_call_each_other(graph):
    """A later stage reads its upstream artifacts only; it never calls an earlier stage."""
    stages = [m for m in graph if m.startswith("suspctl.stages.")]
    assert len(stages) == 6  # synthesize, simulate, evaluate, report; robustness, study
    for stage in stages:
        assert not {m for m in graph[stage] if m.startswith("suspctl.stages.")}, stage


def test_the_numeric_library_knows_no_experiment(graph):
    for module, imported in graph.items():
        if module.startswith("suspctl.evaluation"):
            assert not {m for m in imported if m.split(".")[1:2] in (["config"], ["stages"],
                                                                    ["pipeline"],
                                                                    ["synthesis"])}


def test_registered_types_are_the_readme_lists():
    """README, "Types": one line per kind, each name in backticks."""
    text = (REPO / "README.md").read_text()
    section = text.split("\n## Types\n", 1)[1].split("\n## ", 1)[0]
    items = ["- " + item for item in section.split("\n- ")]
    for registry in ALL:
        item = next(i for i in items if i.lstrip("\n").startswith(f"- {registry.kind}s:"))
        assert set(re.findall(r"`([a-z0-9_]+)`", item)) == set(registry.types()), registry.kind


def test_import_suspctl_loads_nothing_heavy():
    code = ("import sys, suspctl, suspctl.vehicles.signals; "
            "print(sorted(m for m in ('numpy', 'scipy', 'cvxpy', 'control', 'matplotlib', "
            "'pydantic') if m in sys.modules))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True).stdout
    assert out.strip() == "[]"

