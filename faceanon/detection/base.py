"""The :class:`Detector` protocol and the crop helper every detector wrapper shares."""

from __future__ import annotations

from typing import Protocol, runtime_checkable

import cv2
import numpy as np

from faceanon import compositing
from faceanon.types import Detections, Frame


@runtime_checkable
class Detector(Protocol):
    """Anything that finds faces in one frame.

    ``detect(frame)``: ``frame`` is an (H, W, 3) uint8 RGB array (never modified); returns
    :class:`~faceanon.types.Detections` with boxes x1, y1, x2, y2 (exclusive) in that frame's
    pixels, clipped to the frame, scores in [0, 1], highest-scoring faces not duplicated (NMS done).
    A detector may also offer ``detect_batch(frames) -> list[Detections]`` for same-size frames.
    """

    def detect(self, frame: Frame) -> Detections: ...


BATCH_PIXELS = 1_000_000
"""At most this many input pixels per batched network run: the network's activations are ~100x the
input, so a batch of 1080p tiles at once would need gigabytes."""


def detect_many(detector: Detector, frames: list[Frame]) -> list[Detections]:
    """``detector.detect`` on each frame, batched when the detector can and the sizes agree."""
    batch = getattr(detector, "detect_batch", None)
    if batch is None or not frames or any(f.shape != frames[0].shape for f in frames):
        return [detector.detect(f) for f in frames]
    per_run = max(1, BATCH_PIXELS // (frames[0].shape[0] * frames[0].shape[1]))
    out: list[Detections] = []
    for i in range(0, len(frames), per_run):
        out.extend(batch(frames[i : i + per_run]))
    return out


def from_crop(found: Detections, cut_box, size: tuple[int, int]) -> Detections:
    """Detections made on a crop of ``cut_box`` (frame px, as :func:`cut` returns it) resized to
    ``size = (width, height)``, mapped back to frame pixels (boxes and landmarks)."""
    cb = np.asarray(cut_box, np.float32).reshape(4)
    return found.transformed((cb[2] - cb[0]) / size[0], (cb[3] - cb[1]) / size[1], float(cb[0]), float(cb[1]))


def cut(frame: Frame, box, size: tuple[int, int]) -> tuple[Frame, np.ndarray]:
    """Cut ``box`` out of ``frame`` and resize it to ``size = (width, height)``.

    The box is first rounded outward to whole pixels; parts outside the frame are filled black
    (as the detector's own input padding). Returns (patch (height, width, 3) uint8, the integer box
    actually cut, float32 (4,)) so that ``geometry.crop_to_frame(b, cut_box, size)`` maps a box
    ``b`` found in the patch back to frame pixels exactly.
    """
    h, w = frame.shape[:2]
    b = np.asarray(box, np.float64).reshape(4)
    x1, y1 = int(np.floor(b[0])), int(np.floor(b[1]))
    x2, y2 = max(int(np.ceil(b[2])), x1 + 1), max(int(np.ceil(b[3])), y1 + 1)
    inside = x1 >= 0 and y1 >= 0 and x2 <= w and y2 <= h
    region = frame[y1:y2, x1:x2] if inside else compositing.cut(frame, (x1, y1, x2, y2), cv2.BORDER_CONSTANT)
    rw, rh = x2 - x1, y2 - y1
    if (rw, rh) != tuple(size):
        interp = cv2.INTER_AREA if rw * rh > size[0] * size[1] else cv2.INTER_LINEAR
        region = cv2.resize(region, tuple(size), interpolation=interp)
    return np.ascontiguousarray(region), np.array([x1, y1, x2, y2], np.float32)
