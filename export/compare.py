r"""Two scored runs on the real clusters, pair by pair: what one gets right and the other wrong,
and by how much each decides it.

    python -m export.compare runs/weights-cv/scores.json runs/other-cv/scores.json
    python -m export.compare runs/a/real.json runs/b/real.json --clusters annotations/*.json \
        [--method "model (onnxruntime)"] [--near 0.1] [--json runs/compare.json]
    python -m export.compare docs/results/real.json docs/results/real.json \
        --clusters annotations/*.json --method "model (onnxruntime)" "model (cross-validated)"

Each file is a cross-validated run's ``scores.json`` (``make cv``, ``export.realtune --folds
K``: it names its cluster files) or ``export.real``'s ``--json`` (``--clusters`` then names
them, and ``--method`` which of its models, one for both or one for each; default its
first). Both must score the same
clusters in the same order.

A decision's margin is the score of the fruit that should go first less the other's: for a
pair of ``before`` or ``ripe_before``, its first fruit's score less its second's; for the
first pick, the best free fruit's score less the best blocked one's. Positive is right.
Every decision the two runs answer differently is printed with both margins, then each
run's near ties: decisions right or wrong by less than ``--near``. Cross-validated runs of
the same folds often differ by one pair; where that pair is a near tie in both, the
difference says little about either.
"""

from __future__ import annotations

import argparse
import json
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from export.data.realdata import RealCluster, load_clusters

NEAR = 0.1
KINDS = ("first", "occlusion", "ripeness")


@dataclass(frozen=True)
class Decision:
    """One scored question of a cluster: its first pick, or one annotated pair."""

    cluster: str
    kind: str  # one of KINDS
    pair: tuple[str, str]  # (should go first, should go after); for "first": best of each side
    margin: float  # score of the first less the second's: > 0 right, 0 a tie

    @property
    def label(self) -> str:
        if self.kind == "first":
            return f"{self.pair[0]} (free) over {self.pair[1]}"
        return f"{self.pair[0]} before {self.pair[1]}"


def decisions(cluster: RealCluster, scores: np.ndarray) -> list[Decision]:
    """The cluster's first pick (where it has a blocked candidate) and every annotated pair."""
    s = np.asarray(scores, np.float64)
    out = []
    free = [i for i, fid in enumerate(cluster.ids) if fid in cluster.first_in]
    blocked = [i for i in range(len(cluster.ids)) if i not in free]
    if free and blocked:
        top_free = max(free, key=lambda i: s[i])
        top_blocked = max(blocked, key=lambda i: s[i])
        pair = (cluster.ids[top_free], cluster.ids[top_blocked])
        out.append(Decision(cluster.name, "first", pair, float(s[top_free] - s[top_blocked])))
    for kind, pairs in (("occlusion", cluster.before), ("ripeness", cluster.ripe_before)):
        for a, b in pairs:
            margin = float(s[cluster.index(a)] - s[cluster.index(b)])
            out.append(Decision(cluster.name, kind, (a, b), margin))
    return out


def counted(margin: float) -> float:
    """1 right, 0 wrong, 0.5 a tie (as ``export.real`` counts them)."""
    return 0.5 if margin == 0 else float(margin > 0)


def read_scores(
    path: Path, clusters: list[Path] | None, method: str | None
) -> tuple[list[Path], list[np.ndarray]]:
    """(the cluster files, each cluster's scores) of a ``scores.json`` or a ``real.json``."""
    try:
        doc = json.loads(path.read_text())
    except (OSError, ValueError) as e:
        raise SystemExit(f"{path}: not a readable JSON file ({e})") from None
    scores = doc.get("scores")
    if isinstance(scores, dict):  # export.real --json: one list per model
        if not scores:
            raise SystemExit(f"{path}: scores no model (export.real ran without --model)")
        name = method or next(iter(scores))
        if name not in scores:
            raise SystemExit(f"{path}: no model {name!r}; it has {', '.join(scores)}")
        scores = scores[name]
    if not isinstance(scores, list):
        raise SystemExit(f"{path}: neither a scores.json nor an export.real --json file")
    named = doc.get("clusters")
    files = clusters or ([Path(p) for p in named] if isinstance(named, list) else None)
    if not files:
        raise SystemExit(f"{path} does not name its cluster files: give --clusters")
    return files, [np.asarray(x, np.float64) for x in scores]


def compare(clusters: list[RealCluster], a: list[np.ndarray], b: list[np.ndarray]) -> dict:
    """Per kind, each run's right count; every decision answered differently, both margins."""
    if not len(clusters) == len(a) == len(b):
        raise SystemExit(
            f"the runs score {len(a)} and {len(b)} clusters, the cluster files hold "
            f"{len(clusters)}: they did not score the same clusters"
        )
    da = [d for c, s in zip(clusters, a, strict=True) for d in decisions(c, s)]
    db = [d for c, s in zip(clusters, b, strict=True) for d in decisions(c, s)]
    totals = {
        kind: [sum(counted(d.margin) for d in ds if d.kind == kind) for ds in (da, db)]
        for kind in KINDS
    }
    differ = [
        {
            "cluster": x.cluster,
            "kind": x.kind,
            "pair": x.label if x.pair == y.pair else f"{x.label} | {y.label}",  # first picks
            "margins": [x.margin, y.margin],
        }
        for x, y in zip(da, db, strict=True)
        if counted(x.margin) != counted(y.margin)
    ]
    return {"decisions": len(da), "right": totals, "differ": differ, "all": [da, db]}


def near_ties(ds: list[Decision], near: float) -> list[Decision]:
    """The decisions right or wrong by less than ``near``, the closest first."""
    return sorted((d for d in ds if abs(d.margin) < near), key=lambda d: abs(d.margin))


def report(result: dict, names: tuple[str, str], near: float) -> str:
    lines = [f"A: {names[0]}", f"B: {names[1]}", ""]
    lines.append("| decisions right | A | B |")
    lines.append("| --- | --- | --- |")
    for kind, (x, y) in result["right"].items():
        of = sum(1 for d in result["all"][0] if d.kind == kind)
        what = "first pick free, clusters with a blocked fruit" if kind == "first" else kind
        lines.append(f"| {what} (of {of}) | {x:g} | {y:g} |")
    lines += ["", f"answered differently: {len(result['differ'])}"]
    for d in result["differ"]:
        ma, mb = d["margins"]
        lines.append(f"  {d['cluster']} {d['kind']} {d['pair']}: A {ma:+.3f}, B {mb:+.3f}")
    for tag, ds in zip("AB", result["all"], strict=True):
        ties = near_ties(ds, near)
        lines += ["", f"{tag}: {len(ties)} decisions by less than {near:g}"]
        lines += [f"  {d.cluster} {d.kind} {d.label}: {d.margin:+.3f}" for d in ties]
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> None:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("a", type=Path, help="scores.json or real.json")
    p.add_argument("b", type=Path, help="scores.json or real.json")
    p.add_argument("--clusters", type=Path, nargs="+", help="default: the files scores.json names")
    p.add_argument(
        "--method", nargs="+", default=[], help="real.json: the model's row, or A's and B's"
    )
    p.add_argument("--near", type=float, default=NEAR, help="a near tie's margin, at most")
    p.add_argument("--json", type=Path, help="write the comparison here")
    args = p.parse_args(argv)
    if len(args.method) > 2:
        p.error("--method: one model's row for both files, or one for each")
    methods = args.method or [None]
    files_a, a = read_scores(args.a, args.clusters, methods[0])
    files_b, b = read_scores(args.b, args.clusters, methods[-1])
    if [f.name for f in files_a] != [f.name for f in files_b]:
        raise SystemExit(f"{args.a} and {args.b} name other cluster files: {files_a} {files_b}")
    clusters = [c for path in files_a for c in load_clusters(path)]
    result = compare(clusters, a, b)
    print(report(result, (str(args.a), str(args.b)), args.near))
    if args.json:
        doc = {k: v for k, v in result.items() if k != "all"}
        doc["near_ties"] = [
            [
                {"cluster": d.cluster, "kind": d.kind, "pair": d.label, "margin": d.margin}
                for d in near_ties(ds, args.near)
            ]
            for ds in result["all"]
        ]
        args.json.parent.mkdir(parents=True, exist_ok=True)
        args.json.write_text(json.dumps({"a": str(args.a), "b": str(args.b), **doc}, indent=1))


if __name__ == "__main__":
    main()
