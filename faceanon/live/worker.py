"""The anonymizer worker: newest raw frame -> ``Anonymizer.process`` -> AnonymizedFrame -> store.

This is the one place raw frames turn into servable ones. A frame on which ``process`` raises (or
returns anything but a FrameResult) is dropped and counted; the raw frame is never published.
"""

from __future__ import annotations

import threading
import time
from collections import deque
from collections.abc import Callable

from faceanon.live.frames import AnonymizedFrame, FrameStore
from faceanon.live.reader import LatestFrameReader


class AnonymizerWorker:
    """Thread: takes the reader's newest frame, anonymizes it with ``process`` and publishes it.

    ``process(frame) -> FrameResult`` is normally ``Anonymizer.process``; ``reset()`` (optional)
    is called when the reader reopened its source (a new video: forget tracks).
    """

    def __init__(
        self,
        reader: LatestFrameReader,
        process: Callable[[object], object],
        store: FrameStore,
        *,
        reset: Callable[[], None] | None = None,
        jpeg_quality: int = 80,
        window_s: float = 2.0,
    ) -> None:
        self._reader = reader
        self._process = process
        self._reset = reset
        self._store = store
        self.jpeg_quality = jpeg_quality
        self.window_s = window_s
        self._stop = threading.Event()
        self._thread: threading.Thread | None = None
        self._lock = threading.Lock()
        self._recent: deque[tuple[float, float, int]] = deque()  # (t_done, latency, faces)
        self.frames = 0
        self.errors = 0
        self.last_error = ""
        self.last_faces = 0
        self.last_held = 0
        self.last_latency_s: float | None = None
        self.last_timings: dict[str, float] = {}
        self.done = threading.Event()  # set when the reader has finished and the last frame is out

    def start(self) -> None:
        self._thread = threading.Thread(target=self._run, name="faceanon-live-worker", daemon=True)
        self._thread.start()

    def stop(self, timeout: float = 10.0) -> None:
        self._stop.set()
        if self._thread is not None:
            self._thread.join(timeout)

    @property
    def alive(self) -> bool:
        return self._thread is not None and self._thread.is_alive()

    def _run(self) -> None:
        seq = 0
        generation = None
        try:
            while not self._stop.is_set():
                raw = self._reader.get_newer(seq, timeout=0.2)
                if raw is None:
                    if self._reader.finished:
                        return
                    continue
                seq = raw.seq
                if generation is not None and raw.generation != generation and self._reset is not None:
                    self._reset()
                generation = raw.generation
                self._handle(raw)
        finally:
            self.done.set()

    def _handle(self, raw) -> None:
        try:
            result = self._process(raw.pixels)
            frame = AnonymizedFrame.from_result(
                result,
                seq=raw.seq,
                t_read=raw.t_read,
                t_read_wall=raw.t_read_wall,
                jpeg_quality=self.jpeg_quality,
            )
        except Exception as e:  # noqa: BLE001 - fail closed: the frame is dropped, never served raw
            with self._lock:
                self.errors += 1
                self.last_error = f"{type(e).__name__}: {e}"
            return
        self._store.publish(frame)
        latency = frame.t_done - frame.t_read
        with self._lock:
            self.frames += 1
            self.last_faces = frame.faces
            self.last_held = frame.held
            self.last_latency_s = latency
            self.last_timings = frame.timings
            self._recent.append((frame.t_done, latency, frame.faces))
            self._trim(frame.t_done)

    def _trim(self, now: float) -> None:
        while self._recent and self._recent[0][0] < now - self.window_s:
            self._recent.popleft()

    def stats(self) -> dict:
        """fps over the last ``window_s`` seconds, latency (read -> anonymized+encoded) and faces."""
        now = time.monotonic()
        with self._lock:
            self._trim(now)
            recent = list(self._recent)
            out = {
                "frames": self.frames,
                "errors": self.errors,
                "last_error": self.last_error,
                "faces": self.last_faces,
                "held": self.last_held,
                "latency_ms": None if self.last_latency_s is None else round(self.last_latency_s * 1000, 1),
                "timings_ms": {k: round(v * 1000, 1) for k, v in self.last_timings.items()},
            }
        if len(recent) >= 2:
            span = recent[-1][0] - recent[0][0]
            out["fps"] = round((len(recent) - 1) / span, 2) if span > 0 else None
        else:
            out["fps"] = 0.0
        out["latency_avg_ms"] = round(1000 * sum(r[1] for r in recent) / len(recent), 1) if recent else None
        out["faces_avg"] = round(sum(r[2] for r in recent) / len(recent), 2) if recent else None
        return out
