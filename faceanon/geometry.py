"""Pure box math. Boxes are float ``(x1, y1, x2, y2)`` arrays in pixels, shape (4,) or (N, 4),
with exclusive ``x2``/``y2`` (see ``faceanon.types``). No function here mutates its input.
"""

from __future__ import annotations

import numpy as np


def as_boxes(boxes) -> np.ndarray:
    """(N, 4) float32 copy of ``boxes`` (accepts a single box)."""
    return np.array(boxes, dtype=np.float32).reshape(-1, 4)


def area(boxes) -> np.ndarray:
    b = as_boxes(boxes)
    return np.clip(b[:, 2] - b[:, 0], 0, None) * np.clip(b[:, 3] - b[:, 1], 0, None)


def center_size(boxes) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Centre x, centre y, width, height of each box."""
    b = as_boxes(boxes)
    return (b[:, 0] + b[:, 2]) / 2, (b[:, 1] + b[:, 3]) / 2, b[:, 2] - b[:, 0], b[:, 3] - b[:, 1]


def from_center_size(cx, cy, w, h) -> np.ndarray:
    cx, cy, w, h = (np.asarray(v, np.float32) for v in (cx, cy, w, h))
    return np.stack([cx - w / 2, cy - h / 2, cx + w / 2, cy + h / 2], axis=-1).reshape(-1, 4)


def expand(boxes, scale: float) -> np.ndarray:
    """Grow each box about its centre by ``scale`` in width and height."""
    cx, cy, w, h = center_size(boxes)
    return from_center_size(cx, cy, w * scale, h * scale)


def square(boxes) -> np.ndarray:
    """Smallest square with the same centre that contains each box."""
    cx, cy, w, h = center_size(boxes)
    s = np.maximum(w, h)
    return from_center_size(cx, cy, s, s)


def clip(boxes, width: int, height: int) -> np.ndarray:
    """Clip boxes to the image ``[0, width) x [0, height)``."""
    b = as_boxes(boxes)
    b[:, [0, 2]] = np.clip(b[:, [0, 2]], 0, width)
    b[:, [1, 3]] = np.clip(b[:, [1, 3]], 0, height)
    return b


def to_int(box) -> tuple[int, int, int, int]:
    """Integer pixel box that covers the float box (floor of the start, ceil of the end).

    Rounding outward is deliberate: the anonymized region may only grow, never shrink.
    """
    b = as_boxes(box)[0]
    return int(np.floor(b[0])), int(np.floor(b[1])), int(np.ceil(b[2])), int(np.ceil(b[3]))


def _intersection(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """(N, M) intersection areas of (N, 4) boxes ``a`` with (M, 4) boxes ``b``."""
    x1 = np.maximum(a[:, None, 0], b[None, :, 0])
    y1 = np.maximum(a[:, None, 1], b[None, :, 1])
    x2 = np.minimum(a[:, None, 2], b[None, :, 2])
    y2 = np.minimum(a[:, None, 3], b[None, :, 3])
    return np.clip(x2 - x1, 0, None) * np.clip(y2 - y1, 0, None)


def iou(a, b) -> np.ndarray:
    """(N, M) intersection over union of boxes ``a`` (N) against ``b`` (M)."""
    a, b = as_boxes(a), as_boxes(b)
    inter = _intersection(a, b)
    union = area(a)[:, None] + area(b)[None, :] - inter
    return np.where(union > 0, inter / np.maximum(union, 1e-9), 0.0).astype(np.float32)


def intersection_over_first(a, b) -> np.ndarray:
    """(N, M) share of each box of ``a`` covered by each box of ``b``."""
    a, b = as_boxes(a), as_boxes(b)
    return (_intersection(a, b) / np.maximum(area(a)[:, None], 1e-9)).astype(np.float32)


def nms(boxes, scores, iou_threshold: float) -> np.ndarray:
    """Indices kept by greedy non-maximum suppression, highest score first.

    One pass per kept box over the boxes still left, with the corners and areas taken apart once
    (a crowded frame's whole-frame pass gives up to ~1200 candidates and keeps a few dozen). The
    IoUs are computed with :func:`iou`'s operations in its order, so the same boxes are kept."""
    b = as_boxes(boxes)
    order = np.argsort(-np.asarray(scores, np.float32), kind="stable")
    x1, y1, x2, y2 = b[:, 0], b[:, 1], b[:, 2], b[:, 3]
    areas = area(b)
    keep: list[int] = []
    while len(order):
        i = int(order[0])
        keep.append(i)
        rest = order[1:]
        if not len(rest):
            break
        w = np.clip(np.minimum(x2[i], x2[rest]) - np.maximum(x1[i], x1[rest]), 0, None)
        h = np.clip(np.minimum(y2[i], y2[rest]) - np.maximum(y1[i], y1[rest]), 0, None)
        inter = w * h
        union = areas[i] + areas[rest] - inter
        overlap = np.where(union > 0, inter / np.maximum(union, 1e-9), 0.0).astype(np.float32)
        order = rest[overlap <= iou_threshold]
    return np.array(keep, dtype=np.int64)


def crop_to_frame(boxes, crop_box, crop_size: tuple[int, int]) -> np.ndarray:
    """Map boxes given in a resized crop's pixels back to frame pixels.

    ``crop_box`` is the (x1, y1, x2, y2) region of the frame that was cut out (it may extend past
    the frame: out-of-frame pixels were padded) and resized to ``crop_size = (width, height)``.
    """
    cb = as_boxes(crop_box)[0]
    sx = (cb[2] - cb[0]) / crop_size[0]
    sy = (cb[3] - cb[1]) / crop_size[1]
    b = as_boxes(boxes)
    return b * np.array([sx, sy, sx, sy], np.float32) + np.array([cb[0], cb[1], cb[0], cb[1]], np.float32)


def frame_to_crop(boxes, crop_box, crop_size: tuple[int, int]) -> np.ndarray:
    """Inverse of :func:`crop_to_frame`."""
    cb = as_boxes(crop_box)[0]
    sx = crop_size[0] / (cb[2] - cb[0])
    sy = crop_size[1] / (cb[3] - cb[1])
    b = as_boxes(boxes) - np.array([cb[0], cb[1], cb[0], cb[1]], np.float32)
    return b * np.array([sx, sy, sx, sy], np.float32)


def eye_roll(landmarks) -> float:
    """Degrees the eye line of five-point ``landmarks`` ((5, 2): image-left eye, image-right eye,
    ...) is turned clockwise on the screen (the image-right eye lower); 0 for a level face."""
    (lx, ly), (rx, ry) = np.asarray(landmarks, np.float64)[:2]
    return float(np.degrees(np.arctan2(ry - ly, rx - lx)))


def tiles(width: int, height: int, tile: int, overlap: float) -> list[tuple[int, int, int, int]]:
    """Overlapping square tiles (x1, y1, x2, y2) that cover a ``width`` x ``height`` image.

    Tiles are ``tile`` pixels (or the image size where it is smaller); neighbours overlap by at
    least ``overlap * tile`` so a face cut by one tile's edge lies whole inside another.
    """

    def starts(n: int) -> list[int]:
        if n <= tile:
            return [0]
        step = max(1, int(tile * (1 - overlap)))
        s = list(range(0, n - tile, step))
        s.append(n - tile)
        return s

    tw, th = min(tile, width), min(tile, height)
    return [(x, y, x + tw, y + th) for y in starts(height) for x in starts(width)]
