"""The only frame type the live server can hold: :class:`AnonymizedFrame`, and its store.

Privacy by construction: an :class:`AnonymizedFrame` can be made in exactly one way,
:meth:`AnonymizedFrame.from_result`, which takes a :class:`faceanon.pipeline.FrameResult` (what
:meth:`faceanon.pipeline.Anonymizer.process` returns) and nothing else — not an array, not a
FrameResult look-alike. The :class:`FrameStore` that the HTTP layer and the recorder read from
accepts nothing but AnonymizedFrames, and the HTTP layer never sees the reader's raw frames (it
is handed a store, not the reader). So no code path can serve or record a frame that did not come
out of the anonymizer.
"""

from __future__ import annotations

import threading
import time
from dataclasses import dataclass

import cv2
import numpy as np

from faceanon.types import check_frame

# Module-private: only from_result() passes it, so AnonymizedFrame(...) from anywhere else fails.
_MINT = object()


@dataclass(frozen=True)
class Keypoint:
    """One ORB keypoint of an anonymized frame: pixel centre (x, y), diameter ``size`` (px),
    orientation ``angle`` (degrees, -1 if none) and detector ``response``."""

    x: float
    y: float
    size: float
    angle: float
    response: float


class AnonymizedFrame:
    """One anonymized frame, ready to serve.

    ``pixels``: read-only (H, W, 3) uint8 RGB copy of ``FrameResult.frame``; ``jpeg``: the same
    frame JPEG-encoded (bytes); ``seq``: worker sequence number (1, 2, ...; strictly increasing);
    ``faces``: faces detected in this frame; ``regions``: regions anonymized (detected + held);
    ``held``: tracker-held regions; ``t_read`` / ``t_read_wall``: when the raw frame was taken
    from the source (``time.monotonic()`` / ``time.time()``); ``t_done``: monotonic time the
    frame was anonymized and encoded; ``timings``: the pipeline's stage seconds.
    """

    __slots__ = (
        "seq",
        "pixels",
        "jpeg",
        "faces",
        "regions",
        "held",
        "t_read",
        "t_read_wall",
        "t_done",
        "timings",
        "_kp_lock",
        "_keypoints",
    )

    def __init__(self, _mint: object, **fields: object) -> None:
        if _mint is not _MINT:
            raise TypeError("AnonymizedFrame is made only by AnonymizedFrame.from_result(FrameResult)")
        for name, value in fields.items():
            object.__setattr__(self, name, value)
        object.__setattr__(self, "_kp_lock", threading.Lock())
        object.__setattr__(self, "_keypoints", None)

    def __setattr__(self, name: str, value: object) -> None:
        raise AttributeError("AnonymizedFrame is immutable")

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
        return cls(
            _MINT,
            seq=int(seq),
            pixels=pixels,
            jpeg=buf.tobytes(),
            faces=len(result.faces),
            regions=regions,
            held=int(result.held),
            t_read=float(t_read),
            t_read_wall=float(t_read_wall),
            t_done=time.monotonic(),
            timings=dict(result.timings),
        )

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
            if self._keypoints is None:
                gray = cv2.cvtColor(self.pixels, cv2.COLOR_RGB2GRAY)
                kps = cv2.ORB_create(nfeatures=int(n_features)).detect(gray, None)
                found = [Keypoint(k.pt[0], k.pt[1], k.size, k.angle, k.response) for k in kps]
                object.__setattr__(self, "_keypoints", found)
            return self._keypoints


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
