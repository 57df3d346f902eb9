"""``python -m export.flops`` reproduces the paper's compute budget."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

PAPER = {"56/56": 0.734, "112/56": 1.100, "224/56": 2.567}


def test_flops_cli_prints_gmacs_within_ten_percent_of_the_paper(repo_env):
    proc = subprocess.run(
        [sys.executable, "-m", "export.flops"],
        capture_output=True,
        text=True,
        env=repo_env,
        timeout=120,
        check=True,
    )
    out = json.loads(proc.stdout.strip().splitlines()[-1])
    for key, paper in PAPER.items():
        assert out[key] == pytest.approx(paper, rel=0.10), key
    assert out["56/56"] < out["112/56"] < out["224/56"]
    assert out["params"] > 0
