"""deploy/, checked without a container engine or a cluster: every file parses, and the
compose file, nginx and the Kubernetes manifests point at the service's real routes and
the port it listens on, at Redis with its AOF fsynced at every write, and at the API key
Secret."""

from __future__ import annotations

import ipaddress
import re
from pathlib import Path

import pytest
import yaml
from fastapi.testclient import TestClient
from pydantic import ValidationError
from uvicorn.middleware.proxy_headers import ProxyHeadersMiddleware

from service.config import Settings
from service.http.app import create_app
from service.http.schemas import RANK_EXAMPLES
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


# ------------------------------------------------------------------ whose address counts

KEY = "proxy-test-key-0123456789"  # the deployed services need one


def forwarded_allow_ips() -> dict[str, str]:
    """FORWARDED_ALLOW_IPS as each deployment sets it."""
    compose = yaml.safe_load((DEPLOY / "compose.yaml").read_text())
    pod = yaml.safe_load((DEPLOY / "k8s" / "deployment.yaml").read_text())["spec"]["template"]
    (api,) = pod["spec"]["containers"]
    env = {e["name"]: e.get("value") for e in api["env"]}
    return {
        "compose": compose["services"]["api"]["environment"]["FORWARDED_ALLOW_IPS"],
        "k8s": env["FORWARDED_ALLOW_IPS"],
    }


def test_no_deployed_file_trusts_every_peer():
    for name in (
        *(str(p.relative_to(ROOT)) for p in DEPLOY.rglob("*") if p.is_file()),
        "Dockerfile",
    ):
        text = (ROOT / name).read_text()
        assert not re.search(r"FORWARDED_ALLOW_IPS\W+\*|forwarded-allow-ips\W+\*", text), name
    allowed = forwarded_allow_ips()
    for where, value in allowed.items():
        for entry in value.split(","):
            net = ipaddress.ip_network(entry.strip())
            assert net.is_private and net.num_addresses == 1, (where, entry)  # one host, ours
    # Compose: the address trusted is nginx's own, fixed on the network the services share.
    compose = yaml.safe_load((DEPLOY / "compose.yaml").read_text())
    services = compose["services"]
    lb = services["lb"]["networks"]
    ((network, settings),) = lb.items()
    assert allowed["compose"] == settings["ipv4_address"]
    (subnet,) = compose["networks"][network]["ipam"]["config"]
    assert ipaddress.ip_address(allowed["compose"]) in ipaddress.ip_network(subnet["subnet"])
    assert all(network in services[s]["networks"] for s in ("api", "redis"))


def test_nginx_overwrites_the_forwarded_address_rather_than_appending():
    conf = (DEPLOY / "nginx.conf").read_text()
    headers = dict(re.findall(r"^\s*proxy_set_header\s+(\S+)\s+([^;]+);", conf, re.M))
    assert headers["X-Forwarded-For"] == "$remote_addr"
    assert headers["X-Real-IP"] == "$remote_addr"
    assert "$proxy_add_x_forwarded_for" not in conf


@pytest.fixture(scope="module")
def capped():
    """The service with a per-client cap of 3, started once; ``behind`` puts uvicorn's proxy
    header handling (what ``python -m service`` runs it under) in front of it."""
    app = create_app(make_settings(api_key=KEY, max_sessions_per_client=3))
    with TestClient(app):  # runs the lifespan; the clients below share its state
        yield app


def behind(app, trusted: str, peer: str) -> TestClient:
    proxied = ProxyHeadersMiddleware(app, trusted_hosts=trusted)
    return TestClient(proxied, client=(peer, 40000), headers={"X-API-Key": KEY})


def spoofed_opens(client: TestClient, robot: str, n: int = 4) -> list[int]:
    """Statuses of ``n`` session opens by one robot naming a new address each time, as nginx
    appending to X-Forwarded-For passed them on (the robot's text, then its real address)."""
    cluster = RANK_EXAMPLES["xyxy"]["value"]
    return [
        client.post(
            "/sessions", json=cluster, headers={"X-Forwarded-For": f"66.6.6.{i}, {robot}"}
        ).status_code
        for i in range(n)
    ]


@pytest.mark.parametrize("deployment", ["compose", "k8s"])
def test_a_spoofed_forwarded_address_does_not_escape_the_session_cap(capped, deployment):
    trusted = forwarded_allow_ips()[deployment]
    proxy = trusted.split(",")[0].strip()
    robot = {"compose": "10.0.0.7", "k8s": "10.0.0.8"}[deployment]  # one count each
    # Through the trusted proxy: the robot's real address, which the proxy wrote, counts.
    assert spoofed_opens(behind(capped, trusted, proxy), robot) == [201, 201, 201, 429]
    # Straight from an untrusted peer: its header is ignored, the peer counts.
    stranger = {"compose": "10.0.9.1", "k8s": "10.0.9.2"}[deployment]
    assert spoofed_opens(behind(capped, trusted, stranger), robot) == [201, 201, 201, 429]


def test_trusting_every_peer_let_a_client_escape_the_session_cap(capped):
    """What FORWARDED_ALLOW_IPS="*" did: each open counted as a new client, none refused."""
    assert spoofed_opens(behind(capped, "*", "10.0.9.3"), "10.0.0.9") == [201] * 4
