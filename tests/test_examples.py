"""examples/ run as written against a live server, with only what the serving install and the
``client`` extra provide: any other installed package (torch, supervision, ...) is hidden from
the example, so a stray import fails here as it would on the robot's install."""

from __future__ import annotations

import importlib.metadata as md
import json
import os
import subprocess
import sys
import tomllib

from packaging.requirements import Requirement
from packaging.utils import canonicalize_name

from tests.live import ROOT, free_port, start_server, stop_server

EXAMPLES = ROOT / "examples"

# Runs argv[1] as __main__ with every top-level module of a distribution outside
# GLSEQ_ALLOWED_DISTS refused, as if that distribution were not installed.
GUARD = """
import importlib.metadata as md, json, os, runpy, sys
allowed = set(json.loads(os.environ["GLSEQ_ALLOWED_DISTS"]))
owners = md.packages_distributions()
norm = lambda name: name.lower().replace("_", "-").replace(".", "-")
class Refuse:
    def find_spec(self, name, path=None, target=None):
        top = name.partition(".")[0]
        dists = owners.get(top)
        if dists and not any(norm(d) in allowed for d in dists):
            raise ModuleNotFoundError(f"No module named {top!r} (not in the serving install)")
        return None
sys.meta_path.insert(0, Refuse())
sys.argv = sys.argv[1:]
runpy.run_path(sys.argv[0], run_name="__main__")
"""


def serving_dists(extras: tuple[str, ...] = ("client",)) -> set[str]:
    """Distributions ``pip install '.[client]'`` installs: pyproject's dependencies and those
    extras, and everything they require, as installed here."""
    project = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    todo = [Requirement(r) for r in project["dependencies"]]
    for extra in extras:
        todo += [Requirement(r) for r in project["optional-dependencies"][extra]]
    seen = {canonicalize_name(project["name"])}
    while todo:
        req = todo.pop()
        name = canonicalize_name(req.name)
        if name in seen:
            continue
        seen.add(name)
        wanted = ["", *sorted(req.extras)]
        for line in md.distribution(req.name).requires or []:
            sub = Requirement(line)
            if sub.marker is None or any(sub.marker.evaluate({"extra": e}) for e in wanted):
                todo.append(sub)
    return seen


def run_guarded(script, *args, timeout=120) -> subprocess.CompletedProcess:
    env = {
        **os.environ,
        "GLSEQ_ALLOWED_DISTS": json.dumps(sorted(serving_dists())),
        "PYTHONPATH": str(ROOT),
    }
    return subprocess.run(
        [sys.executable, "-c", GUARD, str(script), *args],
        capture_output=True,
        text=True,
        cwd=ROOT,
        env=env,
        timeout=timeout,
    )


def test_guard_hides_what_the_serving_install_lacks(tmp_path):
    probe = tmp_path / "probe.py"
    probe.write_text("import httpx, numpy\nimport torch\n")
    p = run_guarded(probe)
    assert p.returncode == 1
    assert "No module named 'torch' (not in the serving install)" in p.stderr


def test_robot_loop_harvests_the_sample_cluster_in_the_serving_install(tmp_path):
    sample = json.loads((EXAMPLES / "cluster.json").read_text())
    ids = [f["id"] for f in sample["fruits"]]
    port = free_port()
    server = start_server(port, tmp_path / "sessions.db")
    try:
        p = run_guarded(EXAMPLES / "robot_loop.py", "--url", f"http://127.0.0.1:{port}")
    finally:
        stop_server(server)
    assert p.returncode == 0, p.stderr
    lines = p.stdout.splitlines()
    assert lines[0].startswith("session ") and sorted(lines[0].split()[3:]) == sorted(ids)
    steps = lines[1:-1]
    assert [s.split()[1] for s in steps] == [f"{k}:" for k in range(1, len(ids) + 1)]
    assert all(" picked, next " in s for s in steps)
    picked = [s.split()[2] for s in steps]
    assert sorted(picked) == sorted(ids)
    assert lines[-1] == f"done: harvested {' '.join(picked)}"


def readme_blocks() -> list[str]:
    """The code blocks of the README's "Try it" section, in order."""
    text = (ROOT / "README.md").read_text()
    section = text.split("## Try it", 1)[1].split("\n## ", 1)[0]
    return section.split("```")[1::2]


def test_readme_examples_run_as_written_in_the_serving_install(tmp_path):
    shell, answer, python = readme_blocks()[:3]
    assert python.startswith("python\n") and "curl" in shell
    port = free_port()
    url = f"http://127.0.0.1:{port}"
    demo = str(tmp_path / "demo")
    shell = shell.replace(".venv/bin/python", sys.executable).replace("/tmp/demo", demo)
    python = python.removeprefix("python\n").replace("/tmp/demo", demo)
    server = start_server(port, tmp_path / "sessions.db")
    try:
        p = subprocess.run(
            ["bash", "-c", "set -euo pipefail\n" + shell.replace("http://127.0.0.1:8000", url)],
            capture_output=True,
            text=True,
            cwd=ROOT,
            timeout=120,
        )
        assert p.returncode == 0, p.stderr
        ranked = json.loads(p.stdout.splitlines()[-1])  # after the generator's summary
        script = tmp_path / "readme.py"
        script.write_text(python.replace("http://127.0.0.1:8000", url))
        q = run_guarded(script)
    finally:
        stop_server(server)
    # The answers the README shows.
    assert '"order":["b","a","c"]' in answer and ranked["order"] == ["b", "a", "c"]
    assert q.returncode == 0, q.stderr
    assert q.stdout.splitlines() == ["['b', 'a']"]
