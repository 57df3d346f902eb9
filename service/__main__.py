"""python -m service --host 127.0.0.1 --port 8000: the ranking service under uvicorn."""

from __future__ import annotations

import argparse
import logging
import re
import sys

from pydantic import ValidationError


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


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--host", default="127.0.0.1")
    ap.add_argument("--port", type=int, default=8000)
    ap.add_argument(
        "--workers", type=int, default=1, help="worker processes sharing the SQLite session store"
    )
    ap.add_argument("--log-level", default="info")
    args = ap.parse_args(argv)
    logging.basicConfig(level=args.log_level.upper(), format="%(asctime)s %(name)s %(message)s")

    from pydantic_settings import SettingsError

    from service.config import get_settings

    try:
        settings = get_settings()
    except (ValidationError, SettingsError) as exc:
        print(f"glseqnet: configuration error: {config_error(exc)}", file=sys.stderr)
        return 2

    import uvicorn

    if args.workers < 1:
        print("glseqnet: --workers must be at least 1", file=sys.stderr)
        return 2
    uvicorn.run(
        "service.app:create_app",
        factory=True,
        host=args.host,
        port=args.port,
        workers=args.workers,
        log_level=args.log_level,
        access_log=False,
        # Header size, request deadline and connection limit (service/server.py).
        http="service.server:LimitedHttpToolsProtocol",
        timeout_keep_alive=settings.keep_alive_s,
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
