"""A live session: source -> latest-frame reader -> anonymizer worker -> store -> HTTP (+ recording).

Raw frames flow reader -> worker only. The worker is the only producer of AnonymizedFrames; the
server and the recorder are consumers of the store. :meth:`LiveSession.stop` shuts down in the
order that loses nothing: stop reading (closes the source, reaping its ffmpeg), let the worker
finish, finalize the recording, then disconnect clients and join the HTTP threads.
"""

from __future__ import annotations

import time
from collections.abc import Callable

from faceanon.live.frames import FrameStore
from faceanon.live.reader import Backoff, LatestFrameReader, is_live_spec
from faceanon.live.recorder import Recorder
from faceanon.live.server import LiveServer
from faceanon.live.worker import AnonymizerWorker


def _default_open_source(spec: str):
    from faceanon.media import open_source

    return open_source(spec)


def _default_open_sink(target: str, info):
    from faceanon.media import open_sink

    return open_sink(target, info)


class LiveSession:
    """Everything ``faceanon live`` runs, as one object (also usable from Python and tests).

    ``anonymizer``: a :class:`faceanon.pipeline.Anonymizer` (anything with ``process(frame) ->
    FrameResult``, optional ``reset()`` and ``mode``). ``spec``: the source (file, ``cam:0``,
    ``/dev/video0``, URL, ``-``). Files are paced to their fps unless ``pace=False``; ``loop``
    replays a file. ``open_source(spec)`` / ``open_sink(target, info)`` default to
    :mod:`faceanon.media`. ``record`` writes the anonymized stream at ``record_fps`` (default: the
    source's fps; the newest frame is repeated while the anonymizer is slower). ``port=0`` picks a
    free port (see ``.port``/``.url`` after start).
    """

    def __init__(
        self,
        spec: str,
        anonymizer,
        *,
        host: str = "127.0.0.1",
        port: int = 8080,
        token: str | None = None,
        record: str | None = None,
        record_fps: float | None = None,
        loop: bool = False,
        pace: bool | None = None,
        open_source: Callable[[str], object] | None = None,
        open_sink: Callable[..., object] | None = None,
        jpeg_quality: int = 80,
        backoff: Backoff = Backoff(),
        send_timeout: float = 10.0,
    ) -> None:
        self.spec = str(spec)
        self.anonymizer = anonymizer
        live = is_live_spec(self.spec)
        self.store = FrameStore()
        self.reader = LatestFrameReader(
            self.spec,
            open_source or _default_open_source,
            pace=(not live) if pace is None else pace,
            loop=loop,
            reconnect=live and self.spec != "-",  # stdin cannot be reopened
            backoff=backoff,
        )
        self.worker = AnonymizerWorker(
            self.reader,
            anonymizer.process,
            self.store,
            reset=getattr(anonymizer, "reset", None),
            jpeg_quality=jpeg_quality,
        )
        self._server_args = {"host": host, "port": port, "token": token, "send_timeout": send_timeout}
        self._record = record
        self._record_fps = record_fps
        self._open_sink = open_sink or _default_open_sink
        self.server: LiveServer | None = None
        self.recorder: Recorder | None = None
        self._t0 = time.monotonic()
        self._started = False
        self._stopped = False

    # -- lifecycle --------------------------------------------------------------------------
    def start(self) -> LiveSession:
        """Bind the server, open the source (errors raise here), start all threads."""
        self.server = LiveServer(self.store, self.stats, **self._server_args)
        try:
            info = self.reader.open()
        except BaseException:
            self.server.stop()
            raise
        self._t0 = time.monotonic()
        self.server.start()
        self.worker.start()
        if self._record:
            fps = self._record_fps or getattr(info, "fps", None) or 25.0
            self.recorder = Recorder(self.store, self._record, fps, self._open_sink)
            self.recorder.start()
        self.reader.start()
        self._started = True
        return self

    def stop(self) -> None:
        """Clean shutdown; safe to call twice and from ``finally``."""
        if self._stopped:
            return
        self._stopped = True
        self.reader.stop()
        self.worker.stop()
        if self.recorder is not None:
            self.recorder.stop()
        if self.server is not None:
            self.server.stop()

    def __enter__(self) -> LiveSession:
        return self.start()

    def __exit__(self, *exc) -> None:
        self.stop()

    def wait_finished(self, timeout: float | None = None) -> bool:
        """Block until the source has ended for good and its last frame is out (True), or
        ``timeout`` s passed (False). A live source with reconnect never finishes by itself."""
        return self.worker.done.wait(timeout)

    # -- info -------------------------------------------------------------------------------
    @property
    def url(self) -> str:
        return self.server.url if self.server is not None else ""

    @property
    def port(self) -> int:
        return self.server.port if self.server is not None else 0

    def stats(self) -> dict:
        """Everything the page shows (also ``/stats``)."""
        source = self.reader.stats()
        anon = self.worker.stats()
        recording = self.recorder.stats() if self.recorder is not None else None
        ok = self.worker.alive or (self.reader.finished and source["status"] == "ended")
        return {
            "ok": bool(ok),
            "mode": getattr(self.anonymizer, "mode", "?"),
            "uptime_s": round(time.monotonic() - self._t0, 1),
            "status": source["status"],
            "fps": anon["fps"],
            "latency_ms": anon["latency_ms"],
            "faces": anon["faces"],
            "source": source,
            "anonymizer": anon,
            "recording": recording,
        }
