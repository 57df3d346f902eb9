"""The package layout's rules, one test each: the folders are the layers.

- ``service.core`` (domain, errors, ranking, harvest steps, use cases, stores) and
  ``service.runtime`` (images, preprocessing, model card, backends, lanes, Ranker) never reach
  an HTTP framework, and import nothing outside those two folders;
- of the core, the runtime imports only the types (``service.core.domain``, ``.errors``);
- ``service.http`` (the app, its routers and middleware) takes from the top of ``service/``
  only the settings, and the load generator's multipart encoder for its warm-up requests;
- the tools (``service.bench``, ``.profile``, ``.loadgen``) never import the HTTP edge or the
  core, and the client (``service.client``) is the standard library and httpx alone;
- ``service/`` never imports ``export/``; ``export/`` takes of ``service/`` only the core, the
  runtime and the settings, and its libraries (``export.data``, ``.training``, ``.evaluation``)
  import no other export code;
- the tops of both packages hold only what a user runs or imports, and no import cycles.

Every import statement counts, function-local ones too, since a cycle hidden inside a
function still ties two modules together."""

from __future__ import annotations

import ast
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


HTTP = {"fastapi", "starlette", "uvicorn", "httpx", "h11", "multipart", "python_multipart"}
LAYERS = ("service.core", "service.runtime")  # the HTTP-free layers
CORE_TYPES = {"service.core", "service.core.domain", "service.core.errors"}  # and its docstring
TOOLS = ("service.bench", "service.profile", "service.loadgen")
# The top of service/: the commands a user types, the settings, the tools and the client.
SERVICE_TOP = {"service", "service.__main__", "service.config", "service.client", *TOOLS}
EXPORT_LIBRARIES = ("export.data", "export.training", "export.evaluation")
# The warm-up requests (service.http.warmup) are built with the load generator's multipart
# encoder, the one HTTP-edge import of a tool.
ALLOWED = {"service.http.warmup -> service.loadgen"}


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


def in_(module: str, *packages: str) -> bool:
    """Whether ``module`` is one of ``packages`` or lies inside one."""
    return any(module == p or module.startswith(p + ".") for p in packages)


def edges(source: tuple[str, ...], rule) -> list[str]:
    """Every ``module -> target`` import from the ``source`` packages that breaks ``rule``."""
    return sorted(
        f"{m} -> {t}"
        for m, targets in import_graph().items()
        if in_(m, *source)
        for t in targets
        if not rule(t) and f"{m} -> {t}" not in ALLOWED
    )


def test_the_checker_finds_a_cycle():
    assert find_cycle({"a": {"b"}, "b": {"c"}, "c": {"a"}}) == ["a", "b", "c", "a"]
    assert find_cycle({"a": {"b"}, "b": set()}) is None


def test_no_import_cycles_in_service_or_export():
    graph = import_graph()
    assert len(graph) > 50  # the scan saw the packages
    assert find_cycle(graph) is None


def test_service_never_imports_export():
    assert edges(("service",), lambda t: not in_(t, "export")) == []


def test_the_core_and_the_runtime_never_reach_an_http_framework():
    graph, files = import_graph(), module_files()
    found = {
        f"{layer} -> {m} -> {t}"
        for layer in graph
        if in_(layer, *LAYERS)
        for m in reached(graph, layer)
        for t in imports(files[m])
        if t.split(".")[0] in HTTP
    }
    assert reached(graph, "service.core.picking") >= {
        "service.core.harvest",
        "service.core.sessions",
    }
    assert "fastapi" in {t.split(".")[0] for t in imports(files["service.http.app"])}  # it sees
    assert found == set()


def test_the_core_and_the_runtime_import_nothing_outside_them():
    assert edges(LAYERS, lambda t: in_(t, *LAYERS)) == []


def test_the_runtime_takes_only_the_cores_types():
    assert (
        edges(("service.runtime",), lambda t: not in_(t, "service.core") or t in CORE_TYPES) == []
    )


def test_the_http_edge_takes_only_the_settings_from_the_top():
    top = SERVICE_TOP - {"service.config"}
    assert edges(("service.http",), lambda t: t not in top) == []


def test_the_tools_never_import_the_http_edge_or_the_core():
    assert edges(TOOLS, lambda t: not in_(t, "service.http", "service.core")) == []


def test_the_client_is_the_standard_library_and_httpx_alone():
    files = module_files()
    outside = {
        t
        for t in imports(files["service.client"])
        if t.split(".")[0] not in sys.stdlib_module_names and t.split(".")[0] != "httpx"
    }
    assert outside == set()
    assert edges(("service", "export"), lambda t: t != "service.client") == []


def test_export_takes_only_the_core_the_runtime_and_the_settings_of_service():
    allowed = (*LAYERS, "service.config")
    assert edges(("export",), lambda t: not in_(t, "service") or in_(t, *allowed)) == []


def test_the_export_libraries_import_no_other_export_code():
    for lib in EXPORT_LIBRARIES:
        assert edges((lib,), lambda t, lib=lib: not in_(t, "export") or in_(t, lib)) == []


def test_the_tops_hold_what_a_user_runs_or_imports():
    files = module_files()
    service = {m for m in files if in_(m, "service")}
    assert {m for m in service if not in_(m, *LAYERS, "service.http")} == SERVICE_TOP
    export = {m: p.relative_to(ROOT / "export").parts for m, p in files.items() if in_(m, "export")}
    commands = [m for m, parts in export.items() if len(parts) == 1 and m != "export"]
    not_run = [m for m in commands if 'if __name__ == "__main__":' not in files[m].read_text()]
    assert len(commands) > 10 and not_run == []  # each one is python -m export.<name>
    folders = {parts[0] for parts in export.values() if len(parts) > 1}
    assert folders == {*(lib.split(".")[1] for lib in EXPORT_LIBRARIES), "experiments"}
