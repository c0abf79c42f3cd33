"""ZenohSkillClient: the skill protocol over Zenoh, for behaviours that must never wait.

A call is a Zenoh ``get`` on ``world/skill/<skill>`` with the
:class:`~decomplex_bt.contract.skills.SkillRequest` JSON as payload; the reply
waits in the query's Zenoh channel until :meth:`ZenohSkillCall.poll` reads
it. A cancel is a ``put`` of the :class:`~decomplex_bt.contract.skills.SkillCancel`
JSON on ``world/cancel``.
The payloads are described in docs/skills.md.
"""

from __future__ import annotations

import json
import threading

import zenoh

from decomplex_bt.contract.errors import TransportError
from decomplex_bt.contract.keys import RobotKeys
from decomplex_bt.contract.skills import SkillCancel, SkillProgress, SkillReply, SkillRequest


class ZenohSkillCall:
    """One request in flight: its replies wait in Zenoh's own channel and :meth:`poll` reads them, never waiting.

    No Python callback runs on Zenoh's side (a callback handler would start
    a Python thread for every request, which the request itself waits for);
    the ticking thread decodes the reply when it polls.
    """

    def __init__(self, request_id: str, replies: zenoh.handlers.Handler[zenoh.Reply]) -> None:
        self._request_id = request_id
        self._replies = replies
        self._lock = threading.Lock()
        self._reply: SkillReply | None = None
        self._error: str | None = None
        self._ended = False

    @property
    def request_id(self) -> str:
        """The id the request was sent with."""
        return self._request_id

    def _take(self, reply: zenoh.Reply) -> None:
        """Decode one reply; keep it (or its error) unless it answers someone else's request."""
        if reply.ok is not None:
            try:
                data = json.loads(reply.ok.payload.to_bytes())
            except ValueError as exc:
                self._error = f"the world sent a reply that is not JSON ({exc})"
                return
            if not isinstance(data, dict):
                self._error = "the world sent a reply that is not a JSON object"
            elif data.get("request_id") not in (None, self._request_id):
                return  # an answer to someone else's request
            else:
                self._reply = SkillReply.from_dict(data)
        else:
            err = reply.err
            self._error = f"the world answered with an error: {err.payload.to_string() if err else 'none given'}"

    def poll(self) -> SkillProgress:
        """The reply, the error or the end of the query, as far as they came (the first reply or error is kept)."""
        with self._lock:
            while self._reply is None and self._error is None and not self._ended:
                try:
                    reply = self._replies.try_recv()
                except zenoh.ZError:  # the channel is empty and closed: the query ended (answered or timed out)
                    self._ended = True
                    break
                if reply is None:
                    break
                self._take(reply)
            return SkillProgress(self._reply, self._error, self._ended)


class ZenohSkillClient:
    """Skill calls over one Zenoh session, under one robot's keys."""

    def __init__(self, session: zenoh.Session, keys: RobotKeys | None = None) -> None:
        self.session = session
        self._keys = keys or RobotKeys()

    @property
    def keys(self) -> RobotKeys:
        """The robot's key space."""
        return self._keys

    def call(self, skill: str, request: SkillRequest) -> ZenohSkillCall:
        """Send the request; Zenoh's query times out with the request's own ``timeout_s`` (if any)."""
        try:
            replies = self.session.get(self._keys.skill(skill), payload=json.dumps(request.to_dict()),
                                       timeout=request.timeout_s)
        except Exception as exc:  # zenoh raises ZError when the session is closed
            raise TransportError(str(exc)) from exc
        return ZenohSkillCall(request.request_id, replies)

    def cancel(self, cancel: SkillCancel) -> None:
        """Put the cancel on ``world/cancel`` (a closed session is ignored: the world is gone)."""
        try:
            self.session.put(self._keys.skill_cancel, json.dumps(cancel.to_dict()))
        except Exception:
            pass
