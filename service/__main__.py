"""python -m service --host 127.0.0.1 --port 8000: the ranking service under uvicorn."""

from __future__ import annotations

import argparse
import logging
import logging.config
import os
import re
import shutil
import sys
import tempfile
from pathlib import Path

from pydantic import ValidationError

from service.http.logs import capture_native_stderr, log_config

# Workers are started afresh (spawned): importing prometheus_client here, before the
# variable is set, leaves theirs to read it.
from service.http.metrics import MULTIPROC_ENV


def config_error(exc: Exception) -> str:
    """The settings' complaint, each naming the environment variable it is about."""
    if not isinstance(exc, ValidationError):  # a value that is not JSON, for a list setting
        field = re.search(r'field "(\w+)"', str(exc))
        return f"GLSEQ_{field.group(1).upper()}: not valid JSON" if field else str(exc)
    msgs = []
    for e in exc.errors():
        msg = e["msg"].removeprefix("Value error, ")
        msgs.append(f"GLSEQ_{str(e['loc'][0]).upper()}: {msg}" if e["loc"] else msg)
    return "; ".join(msgs)


def card_error(settings) -> str | None:
    """The model card's complaint, naming its variable; None when it loads."""
    from service.runtime.card import ModelCard, ModelCardError

    try:
        ModelCard.load(settings.card_path)
    except ModelCardError as exc:
        return f"GLSEQ_MODEL_CARD: {exc}"
    return None


def metrics_dir(workers: int) -> str | None:
    """Readies PROMETHEUS_MULTIPROC_DIR for the workers: with several, each writes its
    metrics there and a scrape sums them (service.http.metrics). Set before any worker imports
    prometheus_client, which reads it on import. Returns the folder made here, for the
    caller to remove; None when the environment named one or one worker needs none."""
    given = os.environ.get(MULTIPROC_ENV)
    if given:
        for stale in Path(given).glob("*.db"):  # a previous run's values would add up too
            stale.unlink()
        return None
    if workers == 1:
        return None
    path = tempfile.mkdtemp(prefix="glseq-metrics-")
    os.environ[MULTIPROC_ENV] = path
    return path


def pin_auto_backend(settings, workers: int) -> str | None:
    """With several workers and ``GLSEQ_BACKEND=auto``, the backend is chosen once, here, and
    named to every worker (``GLSEQ_BACKEND``), so that all of them serve the same one: timing
    their candidates side by side at start-up, two workers chose OpenVINO bf16 and OpenVINO
    int8 (2.4 and 3.1 ms). Returns the name, or None where each worker decides alone."""
    if workers == 1 or settings.backend != "auto":
        return None
    from service.runtime.card import ModelCard
    from service.runtime.selection import open_backend

    card = ModelCard.load(settings.card_path)
    backend = open_backend(card, settings.model_path, "auto", settings.intra_threads, settings.spin)
    os.environ["GLSEQ_BACKEND"] = backend.name
    return backend.name


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--host", default="127.0.0.1")
    ap.add_argument("--port", type=int, default=8000)
    ap.add_argument(
        "--workers", type=int, default=1, help="worker processes sharing the session store"
    )
    ap.add_argument("--log-level", default="info")
    args = ap.parse_args(argv)

    from pydantic_settings import SettingsError

    from service.config import get_settings

    try:
        settings = get_settings()
    except (ValidationError, SettingsError) as exc:
        print(f"glseqnet: configuration error: {config_error(exc)}", file=sys.stderr)
        return 2
    problem = card_error(settings)
    if problem is not None:
        print(f"glseqnet: configuration error: {problem}", file=sys.stderr)
        return 2
    if args.workers < 1:
        print("glseqnet: --workers must be at least 1", file=sys.stderr)
        return 2
    if settings.log_format == "json":
        capture_native_stderr()  # libjpeg's and libpng's own lines as JSON too (service.http.logs)
    logs = log_config(args.log_level, settings.log_format)
    logging.config.dictConfig(logs)
    from service.runtime.backends import BackendError

    try:
        pinned = pin_auto_backend(settings, args.workers)
    except BackendError as exc:
        print(f"glseqnet: configuration error: GLSEQ_MODEL_PATH: {exc}", file=sys.stderr)
        return 2
    if pinned is not None:
        logging.getLogger("service").info("auto chose %s for all %d workers", pinned, args.workers)

    import uvicorn

    ours = metrics_dir(args.workers)
    try:
        uvicorn.run(
            "service.http.app:create_app",
            factory=True,
            host=args.host,
            port=args.port,
            workers=args.workers,
            log_level=args.log_level,
            log_config=logs,  # applied in every worker process too
            access_log=False,  # GLSEQ_ACCESS_LOG logs each request, with its request id
            # Header size, request deadline and connection limit (service/http/server.py).
            http="service.http.server:LimitedHttpToolsProtocol",
            # uvicorn annotates int, but uses it as call_later's delay: seconds, a float.
            timeout_keep_alive=settings.keep_alive_s,  # type: ignore[arg-type]
        )
    finally:
        if ours is not None:
            shutil.rmtree(ours, ignore_errors=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
