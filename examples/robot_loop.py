"""A robot controller's loop: open a picking session on a cluster, pick the fruit the service
names, report it, until none is left. With a service running (``make serve``):

    .venv/bin/pip install -e '.[client]'       # the client's one dependency, httpx
    .venv/bin/python examples/robot_loop.py --url http://127.0.0.1:8000

The cluster is ``examples/cluster.jpg`` with the boxes in ``examples/cluster.json`` (the
generator's, standing in for a detector's); ``--boxes`` reads another such file.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from service.client import Client

HERE = Path(__file__).resolve().parent


def pick(fruit_id: str) -> bool:
    """The robot's own code goes here: move, grip, cut. This stand-in always succeeds."""
    return True


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--url", default="http://127.0.0.1:8000")
    ap.add_argument("--boxes", type=Path, default=HERE / "cluster.json", help="image + fruits")
    ap.add_argument("--api-key", default=None, help="when the service sets GLSEQ_API_KEY")
    ap.add_argument("--max-steps", type=int, default=50, help="stop a loop that does not end")
    args = ap.parse_args(argv)

    sample = json.loads(args.boxes.read_text())
    image = (args.boxes.parent / sample["image"]).read_bytes()
    with Client(args.url, timeout=5.0, retries=3, api_key=args.api_key) as client:
        session = client.open_session(image, sample["fruits"])
        print(f"session {session.id}: order {' '.join(session.state['order'])}")
        for _ in range(args.max_steps):
            if session.next is None:
                print(f"done: harvested {' '.join(session.state['harvested'])}")
                return 0
            fruit = session.next
            outcome = "picked" if pick(fruit) else "failed"
            # No new photo: the service paints the fruit out of its copy and re-ranks.
            state = session.report(fruit, outcome)
            print(f"step {state['step']}: {fruit} {outcome}, next {state['next']}")
    print(f"stopped after {args.max_steps} steps with {session.state['remaining']} fruit left")
    return 1


if __name__ == "__main__":
    raise SystemExit(main())
