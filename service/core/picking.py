"""The service's use cases, without HTTP: rank a cluster, open a session, read it, report a
harvest (with its retries), close it. The routes call these; the harvest step itself is
``service.core.harvest.apply_step``."""

from __future__ import annotations

from typing import TYPE_CHECKING

from service.core.domain import (
    Cluster,
    KeptAnswer,
    Limits,
    Ranking,
    Report,
    Session,
    SessionView,
    StepAnswer,
    ms_since,
)
from service.core.harvest import answer_of, apply_step, check_retry, first_state
from service.core.ranking import rank
from service.core.sessions import SessionStore, fingerprint

if TYPE_CHECKING:
    from service.runtime.ranker import Ranker


class Picker:
    """The ranker, the session store and the limits they run under."""

    def __init__(self, ranker: Ranker, store: SessionStore, limits: Limits):
        self.ranker = ranker  # the core's tests pass a fake with what ranking.Scorer lists
        self.store = store
        self.limits = limits

    def rank(self, cluster: Cluster, t_start: float) -> Ranking:
        return rank(self.ranker, self.limits, cluster, t_start)

    def open(
        self, cluster: Cluster, t_start: float, client: str, key: str | None = None
    ) -> tuple[SessionView, bool]:
        """(first answer, True) of a new session; (the first answer of the session this
        client opened with ``key``, False) for the same key and body again. Room is checked
        before the inference, and again as the session is written."""
        fp = None
        if key is not None:
            fp = fingerprint(cluster.image, cluster.fruits, cluster.cluster_box)
            sid = self.store.find_key(client, key, fp)
            if sid is not None:
                return self._view(self.store.get(sid), 0), False
        self.store.check_room(client)
        r = self.rank(cluster, t_start)
        state, image = first_state(self.ranker, r, self.limits)

        def first(s: Session) -> StepAnswer:
            r.timing["total"] = ms_since(t_start)  # stops before the session write
            return answer_of(state, round(s.expires, 3), r.timing)

        s, created = self.store.insert(state, image, first, client, key, fp)
        return self._view(s, 0), created

    def get(self, sid: str) -> SessionView:
        s = self.store.get(sid)
        answer = answer_of(s.state, round(s.expires, 3), None)
        return SessionView(s.id, s.step, answer, s.state.history[: s.step], s.state.model)

    def delete(self, sid: str) -> None:
        self.store.delete(sid)

    def harvest(self, sid: str, report: Report, t_start: float) -> SessionView | KeptAnswer:
        """The answer to ``report``: applied at the session's step, or, at an earlier step,
        the answer that step was first given. The store is read once, at the start, and
        written once, at the end (``service.core.harvest.apply_step`` does the rest)."""
        s = self.store.get(sid)
        if report.step < s.step:
            return self._retry(s, report)
        step = apply_step(self.ranker, self.limits, s, report, t_start, self.store.ttl_s)
        if not self.store.advance(s, step.state, step.image, step.expires, step.answer):
            # Another request applied this step first.
            return self._retry(self.store.get(sid), report)
        # A retry rebuilds this answer from the stored one, byte for byte; its total timing
        # stops before the session write.
        history = step.state.history[: s.step + 1]
        return SessionView(sid, s.step + 1, step.answer, history, step.state.model)

    def _retry(self, s: Session, report: Report) -> SessionView | KeptAnswer:
        kept = check_retry(s, report).response
        if kept is not None:  # a store older than the answers table kept the whole answer
            return KeptAnswer(kept)
        return self._view(s, report.step + 1)

    def _view(self, s: Session, step: int) -> SessionView:
        """The session as answered at ``step``, from the answer stored then."""
        answer = self.store.answer(s.id, step)
        if answer is None:
            # Every step's answer is written with the step; a missing one is a broken store.
            raise RuntimeError(f"session {s.id} has no stored answer for step {step}")
        return SessionView(s.id, step, answer, s.state.history[:step], s.state.model)
