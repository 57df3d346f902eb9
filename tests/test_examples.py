"""examples/ run as written against a live server, with only what the serving install and the
``client`` extra provide: any other installed package (torch, supervision, ...) is hidden from
the example, so a stray import fails here as it would on the robot's install. The README's
detector block is handed ``detections`` that supervision made before the guard went up.

This install is emulated: the tests run in the dev venv with an import guard (GUARD), not in
a venv built from ``.[client]``."""

from __future__ import annotations

import ast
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
# GLSEQ_ALLOWED_DISTS refused, as if that distribution were not installed; such modules that
# code run before it (``given`` of run_guarded) imported are dropped from sys.modules, so
# that an import of them meets the guard too. GIVEN, if that code set it: the script's globals.
GUARD = """
import importlib.metadata as md, json, os, runpy, sys
allowed = set(json.loads(os.environ["GLSEQ_ALLOWED_DISTS"]))
owners = md.packages_distributions()
norm = lambda name: name.lower().replace("_", "-").replace(".", "-")
def refused(name):
    dists = owners.get(name.partition(".")[0])
    return bool(dists) and not any(norm(d) in allowed for d in dists)
class Refuse:
    def find_spec(self, name, path=None, target=None):
        if refused(name):
            top = name.partition(".")[0]
            raise ModuleNotFoundError(f"No module named {top!r} (not in the serving install)")
        return None
for name in [m for m in sys.modules if refused(m)]:
    del sys.modules[name]
sys.meta_path.insert(0, Refuse())
sys.argv = sys.argv[1:]
runpy.run_path(sys.argv[0], globals().get("GIVEN"), run_name="__main__")
"""

# What a robot's perception code hands a script: ``detections``, made by supervision itself
# from the sample cluster's boxes, with a tracker's ids and one fruit of another class. It
# runs before GUARD (the guard's own test): supervision is the dev extra's, not the serving
# install's.
DETECTIONS = """
import json, numpy as np, supervision as sv
sample = json.load(open("examples/cluster.json"))
GIVEN = {"detections": sv.Detections(
    xyxy=np.array([f["box"] for f in sample["fruits"]], np.float32),
    class_id=np.array([0, 1, 0, 0, 0]),  # fruit f1 is of class 1, which the block leaves out
    tracker_id=np.array([7, 3, 12, 5, 9]),
)}
del json, np, sv, sample
"""


def serving_dists(extras: tuple[str, ...] = ("client",), also: tuple[str, ...] = ()) -> set[str]:
    """Distributions ``pip install '.[client]'`` installs: pyproject's dependencies and those
    extras, and everything they require, as installed here; ``also``: further requirements a
    snippet names (the detector block's supervision)."""
    project = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    todo = [Requirement(r) for r in [*project["dependencies"], *also]]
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


def run_guarded(
    script, *args, timeout=120, given: str = "", also: tuple[str, ...] = ()
) -> subprocess.CompletedProcess:
    """``script`` run under GUARD; ``given`` is code run before the guard that may set
    ``GIVEN``, a dict of the script's starting globals; ``also``: requirements allowed beside
    the serving install."""
    env = {
        **os.environ,
        "GLSEQ_ALLOWED_DISTS": json.dumps(sorted(serving_dists(also=also))),
        "PYTHONPATH": str(ROOT),
    }
    return subprocess.run(
        [sys.executable, "-c", given + GUARD, str(script), *args],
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
    probe.write_text("print(type(detections).__name__)\nimport supervision\n")
    p = run_guarded(probe, given=DETECTIONS)
    assert p.returncode == 1 and p.stdout == "Detections\n"
    assert "No module named 'supervision' (not in the serving install)" in p.stderr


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
    """The README's "Try it" blocks against a live server: the shell block (export.synth and
    curl, unguarded), the session block under GUARD, and the detector-to-service block under
    GUARD too, with supervision allowed beside the serving install and the client extra: the
    block builds its own detections, as a robot's perception code would."""
    shell, answer, python, detector = readme_blocks()[:4]
    assert python.startswith("python\n") and "curl" in shell
    assert detector.startswith("python\n") and "fruits_from_supervision(detections" in detector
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
        script = tmp_path / "readme_detector.py"
        script.write_text(detector.removeprefix("python\n").replace("http://127.0.0.1:8000", url))
        d = run_guarded(script, also=("supervision",))  # the block makes its own detections
    finally:
        stop_server(server)
    # The answers the README shows.
    assert '"order":["b","a","c"]' in answer and ranked["order"] == ["b", "a", "c"]
    assert q.returncode == 0, q.stderr
    assert q.stdout.splitlines() == ["['b', 'a']"]
    assert d.returncode == 0, d.stderr
    # Every fruit of class 0, by its tracker id, in the README's order; f1 (class 1, tracker
    # id 3) is left out.
    assert "# ['5', '7', '9', '12']" in detector
    assert ast.literal_eval(d.stdout.strip()) == ["5", "7", "9", "12"]
