"""The only frame type the live server can hold: :class:`AnonymizedFrame`, and its store.

Privacy by construction: an :class:`AnonymizedFrame` is a frozen dataclass built in one place,
:meth:`AnonymizedFrame.from_result`, which takes a :class:`faceanon.pipeline.FrameResult` (what
:meth:`faceanon.pipeline.Anonymizer.process` returns) and nothing else -- not an array, not a
FrameResult look-alike -- and only the worker calls it (a test checks that no other module
builds one). The :class:`FrameStore` that the HTTP layer and the recorder read from accepts
nothing but AnonymizedFrames, and the HTTP layer never sees the reader's raw frames (it is handed
a store, not the reader). So no code path can serve or record a frame that did not come out of
the anonymizer.
"""

from __future__ import annotations

import threading
import time
from dataclasses import dataclass, field

import cv2
import numpy as np

from faceanon.types import check_frame


@dataclass(frozen=True)
class Keypoint:
    """One ORB keypoint of an anonymized frame: pixel centre (x, y), diameter ``size`` (px),
    orientation ``angle`` (degrees, -1 if none) and detector ``response``."""

    x: float
    y: float
    size: float
    angle: float
    response: float


@dataclass(frozen=True, eq=False)
class AnonymizedFrame:
    """One anonymized frame, ready to serve. Build it only with :meth:`from_result`.

    ``pixels``: read-only (H, W, 3) uint8 RGB copy of ``FrameResult.frame``; ``jpeg``: the same
    frame JPEG-encoded (bytes); ``seq``: worker sequence number (1, 2, ...; strictly increasing);
    ``faces``: faces detected in this frame; ``regions``: regions anonymized (detected + held);
    ``held``: tracker-held regions; ``t_read`` / ``t_read_wall``: when the raw frame was taken
    from the source (``time.monotonic()`` / ``time.time()``); ``t_done``: monotonic time the
    frame was anonymized and encoded; ``timings``: the pipeline's stage seconds.
    """

    seq: int
    pixels: np.ndarray
    jpeg: bytes
    faces: int
    regions: np.ndarray
    held: int
    t_read: float
    t_read_wall: float
    t_done: float
    timings: dict
    _kp_lock: threading.Lock = field(default_factory=threading.Lock, repr=False)
    _keypoints: dict = field(default_factory=dict, repr=False)  # n_features -> list[Keypoint]

    @classmethod
    def from_result(
        cls,
        result: object,
        *,
        seq: int,
        t_read: float,
        t_read_wall: float,
        jpeg_quality: int = 80,
    ) -> AnonymizedFrame:
        """Wrap what :meth:`Anonymizer.process` returned. ``result`` must be a
        :class:`faceanon.pipeline.FrameResult` (TypeError otherwise); its ``.frame`` must be an
        (H, W, 3) uint8 RGB frame (ValueError otherwise). The pixels are copied, made read-only
        and JPEG-encoded here, once, for every client."""
        from faceanon.pipeline import FrameResult

        if type(result) is not FrameResult:
            raise TypeError(f"expected a faceanon.pipeline.FrameResult, got {type(result).__name__}")
        pixels = np.array(check_frame(result.frame), dtype=np.uint8, copy=True, order="C")
        pixels.setflags(write=False)
        ok, buf = cv2.imencode(
            ".jpg", cv2.cvtColor(pixels, cv2.COLOR_RGB2BGR), [cv2.IMWRITE_JPEG_QUALITY, int(jpeg_quality)]
        )
        if not ok:  # pragma: no cover - cv2 fails only on absurd input
            raise ValueError("JPEG encoding of the anonymized frame failed")
        regions = np.asarray(result.regions, np.float32).reshape(-1, 4).copy()
        regions.setflags(write=False)
        return cls(int(seq), pixels, buf.tobytes(), len(result.faces), regions, int(result.held), float(t_read),
                   float(t_read_wall), time.monotonic(), dict(result.timings))

    @property
    def width(self) -> int:
        return int(self.pixels.shape[1])

    @property
    def height(self) -> int:
        return int(self.pixels.shape[0])

    def keypoints(self, n_features: int = 500) -> list[Keypoint]:
        """ORB keypoints (``cv2.ORB_create``) of THIS anonymized frame, computed once and cached
        (the ground-station's SLAM view: anonymization should leave them where they were)."""
        with self._kp_lock:
            if n_features not in self._keypoints:
                gray = cv2.cvtColor(self.pixels, cv2.COLOR_RGB2GRAY)
                kps = cv2.ORB_create(nfeatures=int(n_features)).detect(gray, None)
                self._keypoints[n_features] = [Keypoint(k.pt[0], k.pt[1], k.size, k.angle, k.response) for k in kps]
            return self._keypoints[n_features]


class FrameStore:
    """The newest :class:`AnonymizedFrame`, with a condition so each client waits for a frame
    newer than the one it last sent. A client that is slow simply finds a newer frame when it
    comes back (the ones in between are skipped for it only); nobody else waits for it.
    """

    def __init__(self) -> None:
        self._cond = threading.Condition()
        self._latest: AnonymizedFrame | None = None
        self._closed = False
        self.published = 0

    def publish(self, frame: AnonymizedFrame) -> None:
        """Make ``frame`` the newest. Anything but an AnonymizedFrame is refused (TypeError)."""
        if type(frame) is not AnonymizedFrame:
            raise TypeError(f"FrameStore holds only AnonymizedFrame, got {type(frame).__name__}")
        with self._cond:
            if self._latest is not None and frame.seq <= self._latest.seq:
                raise ValueError(f"frame seq {frame.seq} is not newer than {self._latest.seq}")
            self._latest = frame
            self.published += 1
            self._cond.notify_all()

    def latest(self) -> AnonymizedFrame | None:
        with self._cond:
            return self._latest

    def wait_newer(self, seq: int, timeout: float) -> AnonymizedFrame | None:
        """The newest frame with ``.seq > seq``, waiting up to ``timeout`` s; None on timeout or
        when the store is closed."""
        deadline = time.monotonic() + timeout
        with self._cond:
            while not self._closed and (self._latest is None or self._latest.seq <= seq):
                left = deadline - time.monotonic()
                if left <= 0:
                    return None
                self._cond.wait(left)
            if self._closed:
                return None
            return self._latest

    def close(self) -> None:
        """Wake every waiter; afterwards :meth:`wait_newer` returns None at once."""
        with self._cond:
            self._closed = True
            self._cond.notify_all()

    @property
    def closed(self) -> bool:
        return self._closed
