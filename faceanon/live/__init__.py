"""Live mode: anonymize a camera / stream / file as it plays and serve it to a ground station.

``LiveSession(spec, anonymizer, host=..., port=..., token=..., record=...)`` wires a
latest-frame reader (:mod:`.reader`), the anonymizer worker (:mod:`.worker`), the store of
:class:`~.frames.AnonymizedFrame` (the only frame type the server can hold, :mod:`.frames`), the
HTTP server (:mod:`.server`, page in ``static/index.html``) and an optional recorder
(:mod:`.recorder`). The CLI is ``faceanon live`` (:mod:`faceanon.cli.live`).
"""

from faceanon.live.frames import AnonymizedFrame, FrameStore
from faceanon.live.reader import Backoff, LatestFrameReader, is_live_spec
from faceanon.live.server import LiveServer, parse_address
from faceanon.live.session import LiveSession

__all__ = [
    "AnonymizedFrame",
    "Backoff",
    "FrameStore",
    "LatestFrameReader",
    "LiveServer",
    "LiveSession",
    "is_live_spec",
    "parse_address",
]
