"""The package's dependency rule: layers import only downward, and the import graph has no cycles.

    contract  <-  language (nlu, corpus, graph), planning, bt, world
              <-  transport, recording, skillserver
              <-  app, service
              <-  cli

Packages on one level do not import each other (planning knows nothing of
the world's simulation, the behaviour trees nothing of Zenoh), except where
a level lists an order (the service is built on the app). ``bench`` and the
package's ``__init__``/``__main__`` sit on top. See docs/architecture.md.
"""

from __future__ import annotations

import ast
from pathlib import Path

import decomplex_bt

PACKAGE = Path(decomplex_bt.__file__).parent

#: area -> (level, areas on the same level it may import)
LAYERS: dict[str, tuple[int, frozenset[str]]] = {
    "contract": (0, frozenset()),
    "nlu": (1, frozenset({"corpus", "graph"})),
    "corpus": (1, frozenset({"nlu", "graph"})),
    "graph": (1, frozenset()),
    "planning": (1, frozenset()),
    "bt": (1, frozenset()),
    "world": (1, frozenset()),
    "transport": (2, frozenset()),
    "recording": (2, frozenset()),
    "skillserver": (2, frozenset()),
    "app": (3, frozenset()),
    "service": (3, frozenset({"app"})),
    "cli": (4, frozenset()),
    "bench": (5, frozenset()),
    "": (5, frozenset()),  # decomplex_bt/__init__.py
    "__main__": (5, frozenset()),
}

#: the parts of the language stage a running robot needs: they must not pull in the corpus or training
INFERENCE_ONLY = ("nlu",)


def _area(module: str) -> str:
    """``decomplex_bt.planning.grounding`` -> ``planning``; ``decomplex_bt.graph`` -> ``graph``."""
    parts = module.split(".")
    return parts[1] if len(parts) > 1 else ""


def _module_name(path: Path) -> str:
    rel = path.relative_to(PACKAGE.parent).with_suffix("")
    parts = list(rel.parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


def _imports(path: Path) -> set[str]:
    """Every decomplex_bt module ``path`` imports, at the top or inside a function."""
    found: set[str] = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            if node.module == "decomplex_bt":
                found.update(f"decomplex_bt.{alias.name}" for alias in node.names)
            elif node.module.startswith("decomplex_bt."):
                found.add(node.module)
        elif isinstance(node, ast.Import):
            found.update(a.name for a in node.names if a.name.startswith("decomplex_bt."))
    return found


def _graph() -> dict[str, set[str]]:
    return {_module_name(p): _imports(p) for p in sorted(PACKAGE.rglob("*.py"))}


def test_every_module_belongs_to_a_layer() -> None:
    unknown = {m for m in _graph() if _area(m) not in LAYERS}
    assert not unknown, f"modules outside every layer (add their area to LAYERS and docs/architecture.md): {unknown}"


def test_layers_import_only_downward() -> None:
    wrong = []
    for module, imported in _graph().items():
        if _area(module) not in LAYERS:
            continue  # reported by test_every_module_belongs_to_a_layer
        level, siblings = LAYERS[_area(module)]
        for target in imported:
            area = _area(target)
            if area == _area(module) or area in siblings:
                continue
            if LAYERS.get(area, (level, frozenset()))[0] >= level:
                wrong.append(f"{module} imports {target}")
    assert not wrong, "imports against the layering:\n" + "\n".join(sorted(wrong))


def test_the_contract_layer_imports_nothing_else_of_ours() -> None:
    wrong = [f"{m} imports {t}" for m, imported in _graph().items() if _area(m) == "contract"
             for t in imported if _area(t) != "contract"]
    assert not wrong, wrong


def test_the_import_graph_has_no_cycles() -> None:
    graph = _graph()
    modules = set(graph)

    def resolve(target: str) -> str | None:
        # "from decomplex_bt.bt import behaviours" names a module; "from decomplex_bt.bt.xml import f" its parent
        while target and target not in modules:
            target = target.rpartition(".")[0]
        return target or None

    edges = {m: {r for t in imported if (r := resolve(t)) and r != m} for m, imported in graph.items()}
    # A package's __init__ importing its own submodules is not a cycle of concepts.
    for module in edges:
        edges[module] = {t for t in edges[module] if not t.startswith(module + ".")}
    state: dict[str, int] = {}
    cycle: list[str] = []

    def visit(node: str, path: list[str]) -> bool:
        state[node] = 1
        for nxt in sorted(edges.get(node, ())):
            if state.get(nxt) == 1:
                cycle.extend([*path[path.index(nxt):], nxt])
                return True
            if state.get(nxt) is None and visit(nxt, [*path, nxt]):
                return True
        state[node] = 2
        return False

    for module in sorted(edges):
        if state.get(module) is None and visit(module, [module]):
            break
    assert not cycle, "import cycle: " + " -> ".join(cycle)


def test_the_simulated_world_knows_nothing_of_zenoh() -> None:
    """The world simulates; the skill server SDK (``skillserver``) serves it, as it serves any robot."""
    wrong = []
    for path in sorted((PACKAGE / "world").rglob("*.py")):
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            names = [a.name for a in node.names] if isinstance(node, ast.Import) else (
                [node.module or ""] if isinstance(node, ast.ImportFrom) else [])
            wrong += [f"{_module_name(path)} imports {n}" for n in names if n.split(".")[0] == "zenoh"]
    assert not wrong, wrong
