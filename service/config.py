"""Service settings: environment variables with the GLSEQ_ prefix, validated at start-up."""

from __future__ import annotations

import socket
from functools import lru_cache
from pathlib import Path
from typing import Literal

from pydantic import Field, model_validator
from pydantic_settings import BaseSettings, SettingsConfigDict

from service.core.domain import Limits

REPO_WEIGHTS = Path(__file__).resolve().parent.parent / "weights"


class Settings(BaseSettings):
    model_config = SettingsConfigDict(env_prefix="GLSEQ_", frozen=True)

    model_path: Path = Field(REPO_WEIGHTS / "glseqnet.onnx", description="ONNX or TorchScript file")
    model_card: Path | None = Field(None, description="model.json (default: beside the model)")
    backend: Literal[
        "onnxruntime",
        "onnxruntime-int8",
        "torchscript",
        "openvino",
        "openvino-bf16",
        "openvino-int8",
        "auto",
    ] = Field(
        "auto",
        description="auto: the fastest installed backend among fp32 onnxruntime and those "
        "that passed the export's parity gate (model.json)",
    )
    # Two threads for a lone request, one-thread lanes when requests overlap: on the 2-core
    # box this keeps the two-thread latency at concurrency 1 and serves more requests a
    # second at concurrency 2 and over than two-thread runs in turn. Three lanes beat two
    # at concurrency 4 (209 against 181 requests/s, OpenVINO bf16): while one request is
    # decoded and cropped, two others can infer (README, Latency).
    intra_threads: int = Field(
        2, ge=0, le=64, description="inference threads of a lone request (0: the runtime's)"
    )
    lanes: int = Field(
        3,
        ge=0,
        le=64,
        description="inferences that may run at once, on one thread each, while requests "
        "overlap (0 or 1: one at a time); about one per core, plus one",
    )
    # Requests that find every lane busy wait in a queue; when one frees, up to this many of
    # those queued are scored in one inference. Off (1) by default: on the 2-core machine
    # /rank at concurrency 8 served fewer requests/s with 8 than with 1 (docs/latency.md).
    max_batch: int = Field(1, ge=1, le=64, description="queued requests scored in one inference")
    batch_wait_ms: float = Field(
        1.0,
        ge=0.0,
        le=100.0,
        description="longest a queued request waits after its arrival for others to join its "
        "batch; a request that finds a lane free never waits",
    )
    spin: Literal["off", "run", "always"] = Field(
        "run",
        description="onnxruntime worker threads spin while they wait: during a run only "
        "(run), never (off), or between requests too (always)",
    )
    warmup_runs: int = Field(3, ge=1, le=100)

    max_fruits: int = Field(32, ge=1, le=1024, description="fruit boxes per request")
    max_image_bytes: int = Field(16 * 1024 * 1024, ge=1024, description="encoded image size")
    max_image_pixels: int = Field(4096 * 4096, ge=64 * 64, description="decoded width x height")
    max_image_aspect: float = Field(
        8.0, ge=1.0, description="longest image side over shortest; more gets 422 before decoding"
    )
    max_body_bytes: int = Field(24 * 1024 * 1024, ge=4096, description="whole request body")
    # Parsing JSON (and its base64 image) holds the GIL on the event loop, about 10 ms a MB, a
    # worker thread included: a JSON body is bounded so a /healthz beside it waits < 100 ms.
    max_json_bytes: int = Field(
        6 * 1024 * 1024, ge=4096, description="JSON request body; larger images go as multipart"
    )
    # Starlette gathers a multipart text field in memory and decodes it on the event loop: a
    # 13 MB fruits field cost the loop tens of ms. 1 MiB holds 1024 fruits with 64-char ids, and
    # a list of 10,000 short fruits still gets the fruit count's own message.
    max_field_bytes: int = Field(
        1024 * 1024,
        ge=1024,
        description="a multipart text field (fruits, cluster_box, ...); more gets 413 (raise "
        "it with GLSEQ_MAX_FRUITS: fruit with Detection2D headers take about 1 KB each)",
    )
    # A 4000 x 3000 camera frame drawn at full size was a 17 MB PNG; a browser shows less.
    render_max_side: int = Field(
        1600,
        ge=64,
        le=16384,
        description="longest side of the image ?render=png or ?render=jpeg answers, pixels",
    )
    body_timeout_s: float = Field(10.0, gt=0, description="longest wait for the next body chunk")
    # The per-chunk wait alone let a body trickled a byte every 8 s hold its socket forever.
    request_timeout_s: float = Field(
        30.0,
        gt=0,
        description="a whole request (headers and body) must arrive within this time of its "
        "first byte (of the connection's opening, for its first request), or it gets 408",
    )
    max_header_bytes: int = Field(
        32 * 1024, ge=1024, description="request line and headers together; more gets 431"
    )
    max_connections: int = Field(
        512, ge=1, description="open connections per worker; one more is answered 503 and closed"
    )
    keep_alive_s: float = Field(5.0, gt=0, description="idle keep-alive connections close after")

    session_db: str = Field("var/sessions.db", description="SQLite file, or ':memory:'")
    # Replicas on several machines share sessions through Redis (docs/deployment.md).
    session_store: str | None = Field(
        None,
        pattern=r"^(sqlite:///|rediss?://|unix://)",
        description="sqlite:///path or redis://host:6379/0; unset: SQLite at GLSEQ_SESSION_DB",
    )
    session_ttl_s: float = Field(15 * 60, gt=0, description="idle time before a session expires")
    max_sessions: int = Field(1000, ge=1, description="live sessions the store holds at most")
    max_sessions_per_client: int = Field(
        250, ge=1, description="live sessions one client (its address) may hold; more get 429"
    )
    session_steps_per_fruit: int = Field(
        4, ge=1, le=1000, description="harvest reports a session takes per fruit; more get 409"
    )
    max_failures_per_fruit: int = Field(
        3,
        ge=1,
        le=1000,
        description="failed picks of one fruit, after which it leaves the order and the "
        "session reports it as skipped (so a fruit the robot cannot pick ends the loop)",
    )
    session_image_max_side: int = Field(
        1024, ge=128, le=16384, description="longest side of a session's stored image, pixels"
    )
    session_image_format: Literal["auto", "png", "raw"] = Field(
        "auto",
        description="how a session's working image is stored: raw BGR takes no encoding "
        "(about 1.2 ms of a harvest step) at 2.5 times PNG's bytes; auto: raw up to 256x256 "
        "pixels in SQLite, else PNG (always PNG in Redis, whose bytes cross the network)",
    )
    session_sync: Literal["FULL", "NORMAL", "OFF"] = Field(
        "FULL", description="SQLite synchronous mode: FULL survives power loss at each step"
    )

    api_key: str | None = Field(
        None,
        min_length=16,
        description="required on every route but /healthz and /readyz when set "
        "(Authorization: Bearer or X-API-Key)",
    )
    cors_origins: list[str] = Field([], description="origins allowed by CORS; none: CORS off")

    log_format: Literal["text", "json"] = Field(
        "text", description="json: one JSON object a line, with the request id (X-Request-ID)"
    )
    access_log: bool = Field(False, description="log a line for every request answered")
    replica: str = Field(
        default_factory=socket.gethostname,
        min_length=1,
        max_length=64,
        pattern=r"^[A-Za-z0-9._:-]+$",
        description="this replica's name in glseq_model_info (default: the host name, a "
        "pod's name on Kubernetes)",
    )

    @property
    def store_url(self) -> str:
        return self.session_store or f"sqlite:///{self.session_db}"

    @property
    def card_path(self) -> Path:
        return self.model_card or self.model_path.parent / "model.json"

    def limits(self) -> Limits:
        """What one request may hold and how far a session may go, under these settings."""
        return Limits(
            self.max_fruits,
            self.max_image_bytes,
            self.max_image_pixels,
            self.session_steps_per_fruit,
            self.session_image_max_side,
            self.max_image_aspect,
            self.max_failures_per_fruit,
            self.max_field_bytes,
            self.render_max_side,
            self.session_image_format_used,
        )

    @property
    def session_image_format_used(self) -> str:
        """GLSEQ_SESSION_IMAGE_FORMAT for this store: ``auto`` is PNG in Redis."""
        if self.session_image_format == "auto" and not self.store_url.startswith("sqlite:"):
            return "png"
        return self.session_image_format

    @model_validator(mode="after")
    def _files_exist(self) -> Settings:
        for var, label, path in (
            ("GLSEQ_MODEL_PATH", "model", self.model_path),
            ("GLSEQ_MODEL_CARD", "model card", self.card_path),
        ):
            if not path.is_file():
                raise ValueError(f"{var}: {label} file {path} does not exist")
        return self


@lru_cache
def get_settings() -> Settings:
    return Settings()
