"""Experiments on the synthetic benchmark: the paper's Tables 1 and 2, and past them.

    python -m export.experiments table1|table2|losses|ablation --budget smoke|full
    python -m export.experiments closedloop|robustness|inpainting|latency|cost --budget full
    python -m export.experiments report             # docs/results.md from the cached rows

Every trained row uses the same synthetic split (training clusters seed 1024, validation seed
1025), the same training code as the shipped model (``export.train``) and is scored on the
same held-out clusters (seed 4242) with the service's crop / normalize code. A row's result is
cached as ``<results>/<row>.json`` (``docs/results/`` for the full budget) and skipped when it
is already there, so a grid can be completed over several runs; each command then rewrites
``docs/results.md`` and the figures from whatever rows exist.

``closedloop`` lets each policy (the shipped model, the picking rule itself, every heuristic)
pick a whole cluster on its own, the scene re-rendered after every pick, right or wrong, and
counts picks of fruit that another fruit still blocks. ``robustness`` scores the shipped model
and the heuristics under box jitter and on a shifted test set (``export.synth.SHIFTED``).
``inpainting`` fine-tunes the shipped weights on exact and on inpainted post-harvest states and
scores both kinds of test state. ``latency`` re-times every row's model (run it on a quiet
machine; training rows do not time themselves, as the machine is busy training then).

Modules: ``grids`` (budgets, rows, datasets), ``rows`` (train, score, time a row),
``closedloop``, ``robustness``, ``inpainting``, ``report`` (fills ``report.md.tmpl``) and
``cli`` (the command line).
"""
