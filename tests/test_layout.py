"""The package layout's rules: no import cycles, the runtime never imports training code,
and the core (domain, ranking, the harvest state machine, the use cases, the stores) never
reaches an HTTP framework.

Every import statement counts, function-local ones too, since a cycle hidden inside a
function still ties two modules together."""

from __future__ import annotations

import ast
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


HTTP = {"fastapi", "starlette", "uvicorn", "httpx", "h11", "multipart", "python_multipart"}
CORE = (
    "core.domain",
    "core.ranking",
    "core.harvest",
    "core.picking",
    "core.sessions",
    "core.stores",
    "core.store_redis",
    "core.errors",
    "runtime.card",
)


def module_files() -> dict[str, Path]:
    files = {}
    for pkg in ("service", "export"):
        for path in (ROOT / pkg).rglob("*.py"):
            name = ".".join(path.relative_to(ROOT).with_suffix("").parts)
            files[name.removesuffix(".__init__")] = path
    return files


def imports(path: Path) -> set[str]:
    """Every module an import statement of the file names (``from a import b``: a and a.b)."""
    out: set[str] = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            out |= {a.name for a in node.names}
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            out |= {node.module, *(f"{node.module}.{a.name}" for a in node.names)}
    return out


def import_graph() -> dict[str, set[str]]:
    """{module: project modules it imports} over service/ and export/."""
    files = module_files()
    return {
        name: {t for t in imports(path) if t in files and t != name} for name, path in files.items()
    }


def reached(graph: dict[str, set[str]], start: str) -> set[str]:
    """The project modules importing ``start`` loads, itself included."""
    seen, todo = set(), [start]
    while todo:
        if (m := todo.pop()) not in seen:
            seen.add(m)
            todo += graph[m]
    return seen


def find_cycle(graph: dict[str, set[str]]) -> list[str] | None:
    """One import cycle as a path that ends where it starts, or None."""
    state: dict[str, int] = {}  # 1: on the current path, 2: done
    path: list[str] = []

    def visit(node: str) -> list[str] | None:
        state[node] = 1
        path.append(node)
        for nxt in sorted(graph[node]):
            if state.get(nxt) == 1:
                return [*path[path.index(nxt) :], nxt]
            if nxt not in state and (found := visit(nxt)):
                return found
        path.pop()
        state[node] = 2
        return None

    for start in sorted(graph):
        if start not in state and (found := visit(start)):
            return found
    return None


def test_the_checker_finds_a_cycle():
    assert find_cycle({"a": {"b"}, "b": {"c"}, "c": {"a"}}) == ["a", "b", "c", "a"]
    assert find_cycle({"a": {"b"}, "b": set()}) is None


def test_no_import_cycles_in_service_or_export():
    graph = import_graph()
    assert len(graph) > 50  # the scan saw the packages
    assert find_cycle(graph) is None


def test_service_never_imports_export():
    backwards = [
        f"{m} -> {t}"
        for m, targets in import_graph().items()
        for t in targets
        if m.startswith("service") and t.startswith("export")
    ]
    assert backwards == []


def test_the_core_never_reaches_an_http_framework():
    graph, files = import_graph(), module_files()
    found = {
        f"service.{core} -> {m} -> {t}"
        for core in CORE
        for m in reached(graph, f"service.{core}")
        for t in imports(files[m])
        if t.split(".")[0] in HTTP
    }
    assert reached(graph, "service.core.picking") >= {
        "service.core.harvest",
        "service.core.sessions",
    }
    assert "fastapi" in {t.split(".")[0] for t in imports(files["service.http.app"])}  # it can see
    assert found == set()
