"""schemathesis against the live /openapi.json: no 5xx, and every answer matches the schema."""

from __future__ import annotations

import schemathesis
from hypothesis import HealthCheck, given, settings
from schemathesis.checks import not_a_server_error
from schemathesis.specs.openapi.checks import (
    response_schema_conformance,
    status_code_conformance,
)

from tests.test_live_server import free_port, start_server

CHECKS = [not_a_server_error, status_code_conformance, response_schema_conformance]


def test_api_never_fails_and_keeps_its_schema(tmp_path):
    port = free_port()
    server = start_server(port, tmp_path / "s.db")
    try:
        schema = schemathesis.openapi.from_url(f"http://127.0.0.1:{port}/openapi.json")
        tested = []
        for result in schema.get_all_operations():
            operation = result.ok()

            @given(case=operation.as_strategy())
            @settings(
                max_examples=25,
                deadline=None,
                database=None,
                suppress_health_check=list(HealthCheck),
            )
            def fuzz(case):
                case.call_and_validate(checks=CHECKS, timeout=30)

            fuzz()
            tested.append(operation.label)
        assert len(tested) >= 8, tested
    finally:
        server.kill()
        server.wait(timeout=10)
