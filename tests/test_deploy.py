"""deploy/, checked without a container engine or a cluster: every file parses, and the
compose file, nginx and the Kubernetes manifests point at the service's real routes and
the port it listens on, at Redis with its AOF fsynced at every write, and at the API key
Secret."""

from __future__ import annotations

import re
from pathlib import Path

import pytest
import yaml
from pydantic import ValidationError

from service.app import create_app
from service.config import Settings
from tests.live import make_settings

ROOT = Path(__file__).resolve().parent.parent
DEPLOY = ROOT / "deploy"


def service_port() -> int:
    """The port the image's service listens on (the Dockerfile's CMD)."""
    cmd = re.search(r"^CMD (.*)$", (ROOT / "Dockerfile").read_text(), re.M).group(1)
    args = yaml.safe_load(cmd)
    return int(args[args.index("--port") + 1])


@pytest.fixture(scope="module")
def routes() -> set[str]:
    return set(create_app(make_settings()).openapi()["paths"])


@pytest.fixture(scope="module")
def k8s() -> dict[str, dict]:
    docs = {}
    for path in sorted((DEPLOY / "k8s").glob("*.yaml")):
        for doc in yaml.safe_load_all(path.read_text()):
            docs[f"{doc['kind']}/{doc['metadata']['name']}"] = doc
    return docs


def aof_always(args: list[str]) -> bool:
    """Redis arguments with the append-only file on, fsynced before each reply."""

    def value(flag: str) -> str | None:
        return args[args.index(flag) + 1] if flag in args else None

    return value("--appendonly") == "yes" and value("--appendfsync") == "always"


def test_compose_runs_replicas_behind_nginx_on_one_redis(routes):
    compose = yaml.safe_load((DEPLOY / "compose.yaml").read_text())
    services = compose["services"]
    assert set(services) == {"redis", "api", "lb"}
    assert aof_always(services["redis"]["command"])
    api = services["api"]
    assert api["deploy"]["replicas"] >= 2
    assert api["environment"]["GLSEQ_SESSION_STORE"] == "redis://redis:6379/0"
    port = service_port()
    cmd = api["command"]
    assert cmd[cmd.index("--port") + 1] == str(port) and api["expose"] == [str(port)]
    probe = " ".join(api["healthcheck"]["test"])
    path = re.search(rf"127\.0\.0\.1:{port}(/\w+)", probe).group(1)
    assert path == "/readyz" and path in routes
    conf = (DEPLOY / "nginx.conf").read_text()
    assert f"server api:{port}" in conf
    assert services["lb"]["volumes"] == ["./nginx.conf:/etc/nginx/nginx.conf:ro"]


def test_k8s_probes_ports_autoscaler_redis_and_secret(k8s, routes):
    pod = k8s["Deployment/glseqnet"]["spec"]["template"]["spec"]
    (api,) = pod["containers"]
    ports = {p["name"]: p["containerPort"] for p in api["ports"]}
    assert ports == {"http": service_port()}
    assert api["command"][api["command"].index("--port") + 1] == str(service_port())
    for probe, path in (("readinessProbe", "/readyz"), ("livenessProbe", "/healthz")):
        get = api[probe]["httpGet"]
        assert get["path"] == path and path in routes and get["port"] in ports

    svc = k8s["Service/glseqnet"]["spec"]
    assert svc["selector"] == pod.get(
        "labels", k8s["Deployment/glseqnet"]["spec"]["selector"]["matchLabels"]
    )
    assert svc["ports"][0]["targetPort"] in ports

    hpa = k8s["HorizontalPodAutoscaler/glseqnet"]["spec"]
    assert hpa["scaleTargetRef"] == {
        "apiVersion": "apps/v1",
        "kind": "Deployment",
        "name": "glseqnet",
    }
    assert hpa["metrics"][0]["resource"]["name"] == "cpu"
    assert "cpu" in api["resources"]["requests"]  # what a CPU utilization target is a share of

    env = {e["name"]: e for e in api["env"]}
    store = env["GLSEQ_SESSION_STORE"]["value"]
    redis_svc = k8s["Service/redis"]["spec"]
    assert store == f"redis://redis:{redis_svc['ports'][0]['port']}/0"
    redis = k8s["StatefulSet/redis"]["spec"]
    assert redis["serviceName"] == "redis"
    assert aof_always(redis["template"]["spec"]["containers"][0]["args"])

    ref = env["GLSEQ_API_KEY"]["valueFrom"]["secretKeyRef"]
    secret = k8s[f"Secret/{ref['name']}"]
    assert ref["key"] in secret["stringData"]


def test_the_secrets_empty_placeholder_stops_the_start():
    """The shipped Secret has no key: a service given it refuses to start, loudly."""
    with pytest.raises(ValidationError, match="api_key"):
        Settings(model_path=ROOT / "weights" / "glseqnet.onnx", api_key="")
