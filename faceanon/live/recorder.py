"""Recording of the anonymized stream, next to serving it.

The recorder reads the same :class:`~faceanon.live.frames.FrameStore` as the HTTP clients, so it
can only ever write AnonymizedFrames. It writes at a fixed rate (the source's fps): when the
anonymizer is slower than the source the newest anonymized frame is repeated, so the recording
plays in real time; while no new frame has come for ``stale_s`` (source lost) nothing is written.
"""

from __future__ import annotations

import threading
import time
from collections.abc import Callable

import cv2

from faceanon.live.frames import FrameStore
from faceanon.types import StreamInfo


class Recorder:
    """Thread writing the store's newest frame every ``1/fps`` s into ``open_sink(target, info)``.

    The sink is opened at the first frame (its size is the recording's size; later frames of
    another size are resized) and finalized by :meth:`stop` (``sink.close()``), or removed
    (``sink.abort()``) when writing failed.
    """

    def __init__(
        self,
        store: FrameStore,
        target: str,
        fps: float,
        opener: Callable[..., object],
        *,
        stale_s: float = 1.0,
    ) -> None:
        self._store = store
        self.target = target
        self.fps = float(fps) if fps and fps > 0 else 25.0
        self._opener = opener
        self.stale_s = stale_s
        self._stop = threading.Event()
        self._thread: threading.Thread | None = None
        self._sink = None
        self.frames_written = 0
        self.error = ""
        self.state = "waiting"  # waiting | recording | finalized | failed

    def start(self) -> None:
        self._thread = threading.Thread(target=self._run, name="faceanon-live-recorder", daemon=True)
        self._thread.start()

    def stop(self, timeout: float = 30.0) -> None:
        """Stop and finalize the file (joins the thread, which closes the sink)."""
        self._stop.set()
        if self._thread is not None:
            self._thread.join(timeout)

    def stats(self) -> dict:
        return {"target": self.target, "state": self.state, "frames": self.frames_written, "error": self.error}

    def _run(self) -> None:
        period = 1.0 / self.fps
        next_t = None
        size = None
        try:
            while not self._stop.is_set():
                frame = self._store.latest()
                now = time.monotonic()
                if frame is None or now - frame.t_done > self.stale_s:
                    next_t = None
                    if self._stop.wait(min(period, 0.1)):
                        break
                    continue
                if self._sink is None:
                    size = (frame.width, frame.height)
                    info = StreamInfo(width=size[0], height=size[1], fps=self.fps, source="faceanon live")
                    self._sink = self._opener(self.target, info)
                    self.state = "recording"
                pixels = frame.pixels
                if (frame.width, frame.height) != size:
                    pixels = cv2.resize(pixels, size, interpolation=cv2.INTER_AREA)
                self._sink.write(pixels)
                self.frames_written += 1
                next_t = (next_t or now) + period
                delay = next_t - time.monotonic()
                if delay < -period:  # fell behind (slow encoder): don't try to catch up
                    next_t = time.monotonic()
                elif delay > 0 and self._stop.wait(delay):
                    break
        except Exception as e:  # noqa: BLE001 - reported in /stats and by the CLI; serving goes on
            self.error = f"{type(e).__name__}: {e}"
            self.state = "failed"
            sink, self._sink = self._sink, None
            if sink is not None:
                abort = getattr(sink, "abort", None) or sink.close
                try:
                    abort()
                except Exception:  # noqa: BLE001
                    pass
            return
        sink, self._sink = self._sink, None
        if sink is not None:
            try:
                sink.close()
                self.state = "finalized"
            except Exception as e:  # noqa: BLE001
                self.error = f"{type(e).__name__}: {e}"
                self.state = "failed"
        else:
            self.state = "finalized" if self.frames_written else "empty"
