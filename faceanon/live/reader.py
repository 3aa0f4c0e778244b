"""Latest-frame reader: a thread that reads a source as fast as it delivers and keeps only the
newest raw frame, so the anonymizer always works on the present and latency never builds up.

Raw frames live only here and in the worker that takes them; nothing in :mod:`faceanon.live.server`
can reach this module's objects (the server is handed a :class:`~faceanon.live.frames.FrameStore`).

Files are played at their own frame rate (``pace=True``), optionally looped. Live sources
(cameras, URLs) are read unpaced; when one fails or ends the reader reconnects with exponential
backoff and reports its status (``connecting``, ``live``, ``reconnecting``, ``ended``, ``stopped``).
"""

from __future__ import annotations

import threading
import time
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from faceanon.types import StreamInfo


def is_live_spec(spec: str) -> bool:
    """True for camera devices (``cam:0``, ``/dev/video0``), URLs (``rtsp://``, ``http://``...) and
    stdin (``-``): sources that deliver in real time. False for files (played at their fps)."""
    from faceanon.media.paths import classify

    return classify(spec) in ("camera", "url", "stdin")


@dataclass(frozen=True)
class Backoff:
    """Reconnect delays: ``initial`` s, times ``factor`` per failed try, at most ``maximum`` s."""

    initial: float = 0.5
    factor: float = 2.0
    maximum: float = 10.0

    def delay(self, attempt: int) -> float:
        """Delay before reconnect attempt ``attempt`` (1, 2, ...)."""
        return min(self.maximum, self.initial * self.factor ** max(0, attempt - 1))


@dataclass(frozen=True)
class RawFrame:
    """A frame as read: ``pixels`` (H, W, 3) uint8 RGB, NOT anonymized; ``seq`` increasing;
    ``t_read`` monotonic / ``t_read_wall`` wall-clock time it was taken; ``generation`` counts
    (re)opens of the source (the worker resets the tracker when it changes)."""

    seq: int
    pixels: np.ndarray
    t_read: float
    t_read_wall: float
    generation: int


class LatestFrameReader:
    """Reads ``opener(spec)`` in a thread; :meth:`get_newer` hands out the newest frame only.

    ``opener(spec)`` returns a FrameSource (iterable of RGB frames, ``.info``, ``.close()``).
    ``pace``: sleep to the source's fps (files); ``loop``: reopen a file when it ends;
    ``reconnect``: reopen a live source after it fails or ends, with ``backoff``.
    Call :meth:`open` first (synchronous; raises what the opener raises), then :meth:`start`.
    """

    def __init__(
        self,
        spec: str,
        opener: Callable[[str], object],
        *,
        pace: bool,
        loop: bool = False,
        reconnect: bool = True,
        backoff: Backoff = Backoff(),
        default_fps: float = 25.0,
    ) -> None:
        self.spec = spec
        self._opener = opener
        self.pace = pace
        self.loop = loop
        self.reconnect = reconnect
        self.backoff = backoff
        self.default_fps = default_fps
        self._cond = threading.Condition()
        self._latest: RawFrame | None = None
        self._stop = threading.Event()
        self._thread: threading.Thread | None = None
        self._source = None
        self._source_lock = threading.Lock()
        self.info: StreamInfo | None = None
        self.status = "connecting"
        self.message = ""
        self.generation = 0
        self.retries = 0  # reconnect attempts (each waits its backoff delay first)
        self.reconnects = 0  # successful reopens after the source was lost
        self.losses = 0  # times the live source failed or ended
        self._lost = False
        self.frames_read = 0
        self.frames_dropped = 0  # read but replaced by a newer one before the worker took them
        self.next_retry_s: float | None = None
        self.finished = False  # no more frames will come (ended, stopped, or gave up)

    # -- lifecycle --------------------------------------------------------------------------
    def open(self) -> StreamInfo:
        """Open the source now, in the caller's thread, so a bad SOURCE fails at start-up."""
        self._open_source()
        return self.info

    def start(self) -> None:
        if self._thread is not None:
            raise RuntimeError("reader already started")
        self._thread = threading.Thread(target=self._run, name="faceanon-live-reader", daemon=True)
        self._thread.start()

    def stop(self, timeout: float = 5.0) -> None:
        """Stop reading: close the source (which also unblocks a read in progress) and join."""
        self._stop.set()
        self._close_source()
        with self._cond:
            self._cond.notify_all()
        if self._thread is not None:
            self._thread.join(timeout)

    @property
    def alive(self) -> bool:
        return self._thread is not None and self._thread.is_alive()

    # -- consumer side ----------------------------------------------------------------------
    def get_newer(self, seq: int, timeout: float) -> RawFrame | None:
        """The newest frame with ``.seq > seq`` (waiting up to ``timeout`` s), or None. Taking a
        frame marks it taken; frames replaced before anyone took them count as dropped."""
        deadline = time.monotonic() + timeout
        with self._cond:
            while (self._latest is None or self._latest.seq <= seq) and not self._stop.is_set():
                left = deadline - time.monotonic()
                if left <= 0 or self.finished:
                    return None
                self._cond.wait(left)
            if self._latest is None or self._latest.seq <= seq:
                return None
            frame = self._latest
            self._taken = frame.seq
            return frame

    def stats(self) -> dict:
        info = self.info
        return {
            "spec": self.spec,
            "status": self.status,
            "message": self.message,
            "retries": self.retries,
            "reconnects": self.reconnects,
            "losses": self.losses,
            "next_retry_s": self.next_retry_s,
            "frames_read": self.frames_read,
            "frames_dropped": self.frames_dropped,
            "width": info.width if info else None,
            "height": info.height if info else None,
            "fps": info.fps if info else None,
            "kind": info.kind if info else None,
        }

    # -- reader thread ----------------------------------------------------------------------
    _taken = 0

    def _open_source(self) -> None:
        source = self._opener(self.spec)
        with self._source_lock:
            if self._stop.is_set():
                _close_quietly(source)
                return
            self._source = source
        self.info = getattr(source, "info", None)
        self.generation += 1

    def _close_source(self) -> None:
        with self._source_lock:
            source, self._source = self._source, None
        if source is not None:
            _close_quietly(source)

    def _run(self) -> None:
        attempt = 0
        try:
            while not self._stop.is_set():
                if self._source is None:
                    try:
                        self.status = "connecting" if attempt == 0 else "reconnecting"
                        self._open_source()
                    except Exception as e:  # noqa: BLE001 - any failure to open is retried
                        if not self._wait_retry(attempt := attempt + 1, f"cannot open source: {e}"):
                            return
                        continue
                    if self._source is None:  # stopped while opening
                        return
                    if self._lost:
                        self.reconnects += 1
                        self._lost = False
                n = self._read_all()
                if n > 0:
                    attempt = 0  # it delivered: start backing off from the beginning again
                self._close_source()
                if self._stop.is_set():
                    return
                if self._error is None and not is_live_spec(self.spec):
                    if self.loop and n > 0:
                        continue  # reopen the file at once (a file with no frames would spin)
                    self.status, self.message = "ended", "end of file"
                    return
                if not self.reconnect:
                    self.status = "ended"
                    self.message = str(self._error or "end of stream")
                    return
                self.losses += 1
                self._lost = True
                why = f"source lost: {self._error}" if self._error else "source ended"
                if not self._wait_retry(attempt := attempt + 1, why):
                    return
        finally:
            self._close_source()
            if self._stop.is_set():
                self.status = "stopped"
            self.finished = True
            with self._cond:
                self._cond.notify_all()

    _error: Exception | None = None

    def _read_all(self) -> int:
        """Read the open source until it ends, fails or we stop; returns frames read."""
        self._error = None
        source = self._source
        info = self.info
        fps = float(info.fps) if info is not None and info.fps and info.fps > 0 else self.default_fps
        n = 0
        t0 = time.monotonic()
        try:
            for pixels in source:
                if self._stop.is_set():
                    break
                if self.pace:
                    # Play at the file's own rate; when decoding is slower we don't sleep (and the
                    # worker still only ever sees the newest frame).
                    delay = t0 + n / fps - time.monotonic()
                    if delay > 0 and self._stop.wait(delay):
                        break
                n += 1
                self._put(pixels)
                if n == 1:
                    self.status, self.message, self.next_retry_s = "live", "", None
        except Exception as e:  # noqa: BLE001 - a lost source is reported and retried, not fatal
            if not self._stop.is_set():
                self._error = e
        return n

    def _put(self, pixels: np.ndarray) -> None:
        with self._cond:
            seq = self._latest.seq + 1 if self._latest is not None else 1
            if self._latest is not None and self._latest.seq > self._taken:
                self.frames_dropped += 1
            self._latest = RawFrame(seq, pixels, time.monotonic(), time.time(), self.generation)
            self.frames_read += 1
            self._cond.notify_all()

    def _wait_retry(self, attempt: int, why: str) -> bool:
        """Report the loss, wait the backoff delay; False when stopped meanwhile."""
        delay = self.backoff.delay(attempt)
        self.retries += 1
        self.status = "reconnecting"
        self.message = f"{why}; retry {attempt} in {delay:.1f} s"
        self.next_retry_s = delay
        return not self._stop.wait(delay)


def _close_quietly(source: object) -> None:
    close = getattr(source, "close", None)
    if close is not None:
        try:
            close()
        except Exception:  # noqa: BLE001 - closing a broken source must not mask the real state
            pass
