"""Shared fixtures: a tiny synthetic dataset, a 3-step training run on it and its export.

Everything is session-scoped and small, so the whole suite runs in well under a minute on
two busy cores. Torch is limited to one thread (set before torch is first imported): on a
machine whose cores are already busy, more threads only make every forward pass slower.
"""

from __future__ import annotations

import importlib.util
import os
import shutil
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

os.environ.setdefault("OMP_NUM_THREADS", "1")

TINY_CLUSTERS = 6
TINY_SEED = 123


@pytest.fixture(scope="session")
def repo_env() -> dict[str, str]:
    """Environment for ``python -m export.*`` subprocesses: the repo on PYTHONPATH, 1 thread."""
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join(p for p in (str(ROOT), env.get("PYTHONPATH", "")) if p)
    env["OMP_NUM_THREADS"] = "1"
    return env


@pytest.fixture(scope="session")
def tiny_dataset(tmp_path_factory) -> Path:
    """A 6-cluster synthetic dataset (seed 123), generated once per session."""
    from export.synth import SynthParams, generate

    out = tmp_path_factory.mktemp("tiny_dataset")
    generate(out, clusters=TINY_CLUSTERS, seed=TINY_SEED, params=SynthParams(), workers=1)
    return out


@pytest.fixture(scope="session")
def tiny_run(tiny_dataset, tmp_path_factory) -> Path:
    """The run folder of a 3-step training on ``tiny_dataset`` (train and validation)."""
    from export.train import TrainConfig, train

    out = tmp_path_factory.mktemp("tiny_run")
    config = TrainConfig(
        data=[tiny_dataset],
        val=tiny_dataset,
        out=out,
        epochs=1,
        max_steps=3,
        batch_size=4,
        threads=1,
        quiet=True,
    )
    train(config)
    return out


@pytest.fixture(scope="session")
def exported_weights(tiny_run, tiny_dataset, tmp_path_factory) -> Path:
    """The weights folder (glseqnet.ts, glseqnet.onnx, model.json) of ``tiny_run``'s best.pt."""
    from export.export import export_all

    out = tmp_path_factory.mktemp("weights")
    export_all(tiny_run / "best.pt", out, data=tiny_dataset)
    return out


def _redis_server_exe() -> str:
    """redis-server and the redis client, or a failure naming what to install; a skip only
    when the user asked for one (GLSEQ_SKIP_REDIS=1)."""
    if os.environ.get("GLSEQ_SKIP_REDIS") == "1":
        pytest.skip("GLSEQ_SKIP_REDIS=1: Redis tests skipped on request")
    exe = shutil.which("redis-server")
    if exe is None:
        pytest.fail(
            "redis-server not found: install it (Debian: apt-get install -y redis-server; "
            "`make redis-server` does it), or set GLSEQ_SKIP_REDIS=1 to skip the Redis tests"
        )
    if importlib.util.find_spec("redis") is None:
        pytest.fail("the redis client is missing: pip install -e '.[redis]' (dev has it)")
    return exe


@pytest.fixture(scope="session")
def redis_server(tmp_path_factory):
    """One redis-server for the session's store tests (each empties it: ``redis_url``)."""
    from tests.live import RedisServer

    server = RedisServer(tmp_path_factory.mktemp("redis"), _redis_server_exe()).start()
    yield server
    server.stop()


@pytest.fixture
def redis_url(redis_server) -> str:
    """The URL of an empty Redis."""
    import redis

    with redis.Redis.from_url(redis_server.url) as r:
        r.flushdb()
    return redis_server.url


@pytest.fixture
def own_redis(tmp_path):
    """A redis-server of the test's own, which it may kill and start again."""
    from tests.live import RedisServer

    server = RedisServer(tmp_path / "redis", _redis_server_exe()).start()
    yield server
    server.stop()
