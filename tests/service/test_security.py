"""API keys and CORS."""

from __future__ import annotations

from fastapi.testclient import TestClient

from service.app import create_app
from tests.live import make_settings

KEY = "k" * 32


def test_api_key_required_everywhere_but_the_probes():
    with TestClient(create_app(make_settings(api_key=KEY))) as c:
        assert c.get("/healthz").status_code == 200
        assert c.get("/readyz").status_code == 200  # what a Docker HEALTHCHECK polls
        for path in ("/model", "/metrics", "/sessions/x"):
            r = c.get(path)
            assert (r.status_code, r.json()["detail"]) == (401, "missing or invalid API key")
        assert c.get("/model", headers={"X-API-Key": "wrong" * 8}).status_code == 401
        assert c.get("/model", headers={"Authorization": f"Bearer {KEY}"}).status_code == 200
        assert c.get("/model", headers={"X-API-Key": KEY}).status_code == 200


def test_no_api_key_means_open():
    with TestClient(create_app(make_settings())) as c:
        assert c.get("/readyz").status_code == 200


def test_cors_off_unless_configured():
    headers = {"Origin": "http://greenhouse.example", "Access-Control-Request-Method": "POST"}
    with TestClient(create_app(make_settings())) as c:
        r = c.options("/rank", headers=headers)
        assert "access-control-allow-origin" not in r.headers
    with TestClient(create_app(make_settings(cors_origins=["http://greenhouse.example"]))) as c:
        r = c.options("/rank", headers=headers)
        assert r.headers["access-control-allow-origin"] == "http://greenhouse.example"
