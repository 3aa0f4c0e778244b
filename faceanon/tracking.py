"""Temporal consistency: associate faces across frames, smooth their boxes, and keep anonymizing a
face for a few frames after the detector loses it (fail-closed hold).

Boxes are float (x1, y1, x2, y2) frame px. The box a track reports always *contains* the current
detection (the smoothed box is unioned with the raw one), so smoothing can steady the replaced face
but never uncover part of it when the face moves.

The hold is bounded: a held box moves with the face's last centre velocity (at most
``hold_speed`` x its size per frame) and grows by ``hold_grow`` of the face's size per held frame up
to ``hold_grow_max``, so it neither runs away nor swells; a frame's cost stays within a fixed factor
of what the faces in it cost when detected.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from faceanon import geometry
from faceanon.config import TrackingConfig
from faceanon.types import Detections


@dataclass
class Track:
    id: int
    box: np.ndarray  # (4,) smoothed box
    velocity: np.ndarray  # (4,) per-frame change of the raw detection
    score: float
    raw: np.ndarray  # (4,) last raw detection
    misses: int = 0  # frames since the last detection
    hits: int = 1


@dataclass(frozen=True)
class Tracked:
    """One region to anonymize in the current frame."""

    box: np.ndarray  # (4,) float32 frame px
    track_id: int
    score: float
    held: bool  # True when the detector did not see this face in this frame


def _union(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    return np.array([min(a[0], b[0]), min(a[1], b[1]), max(a[2], b[2]), max(a[3], b[3])], np.float32)


def _hold_shift(velocity: np.ndarray, raw: np.ndarray, max_speed: float) -> np.ndarray:
    """(4,) per-frame translation of a held box: the centre's last velocity, each axis limited to
    ``max_speed`` x the box's size on that axis (no size change)."""
    v = np.array([velocity[0] + velocity[2], velocity[1] + velocity[3]], np.float32) / 2
    size = np.array([raw[2] - raw[0], raw[3] - raw[1]], np.float32)
    v = np.clip(v, -max_speed * size, max_speed * size)
    return np.concatenate([v, v]).astype(np.float32)


class Tracker:
    """Greedy IoU tracker with exponential box smoothing and a hold of ``hold_frames``."""

    def __init__(self, config: TrackingConfig = TrackingConfig()):
        self.config = config
        self.tracks: list[Track] = []
        self._next_id = 0

    def reset(self) -> None:
        self.tracks = []
        self._next_id = 0

    def update(self, detections: Detections, frame_size: tuple[int, int] | None = None) -> list[Tracked]:
        """Feed this frame's detections; returns every region to anonymize now (detected + held).

        ``frame_size = (width, height)`` clips held boxes to the frame when given.
        """
        cfg = self.config
        boxes = detections.boxes
        matched_det: set[int] = set()
        out: list[Tracked] = []
        if self.tracks and len(boxes):
            # Match on where the face should be now (last detection + its motion), not on the
            # smoothed box, which lags behind a moving face.
            predicted = np.stack([t.raw + t.velocity for t in self.tracks])
            overlap = geometry.iou(predicted, boxes)
            pairs = sorted(
                ((overlap[i, j], i, j) for i in range(overlap.shape[0]) for j in range(overlap.shape[1])),
                reverse=True,
            )
            used_t: set[int] = set()
            for value, i, j in pairs:
                if value < cfg.iou_match or i in used_t or j in matched_det:
                    continue
                used_t.add(i)
                matched_det.add(j)
                t = self.tracks[i]
                raw = boxes[j]
                t.velocity = (raw - t.raw).astype(np.float32)
                t.raw = raw.copy()
                t.box = (cfg.smoothing * (t.box + t.velocity) + (1 - cfg.smoothing) * raw).astype(np.float32)
                t.score = float(detections.scores[j])
                t.misses = 0
                t.hits += 1
                out.append(Tracked(_union(t.box, raw), t.id, t.score, held=False))
        alive: list[Track] = []
        for t in self.tracks:
            if any(o.track_id == t.id for o in out):
                alive.append(t)
                continue
            t.misses += 1
            if t.misses > cfg.hold_frames:
                continue
            # Lost this frame: move on with the face and grow (bounded), so a face that keeps
            # moving stays covered while the box's size stays that of the face.
            shift = _hold_shift(t.velocity, t.raw, cfg.hold_speed)
            t.raw = (t.raw + shift).astype(np.float32)
            t.box = (t.box + shift).astype(np.float32)
            grow = 1.0 + min(cfg.hold_grow * t.misses, cfg.hold_grow_max)
            held_box = geometry.expand(_union(t.box, t.raw), grow)[0]
            if frame_size is not None:
                held_box = geometry.clip(held_box, *frame_size)[0]
                if geometry.area(held_box)[0] <= 0:
                    continue
            alive.append(t)
            out.append(Tracked(held_box, t.id, t.score, held=True))
        for j in range(len(boxes)):
            if j in matched_det:
                continue
            box = boxes[j].copy()
            t = Track(self._next_id, box, np.zeros(4, np.float32), float(detections.scores[j]), box.copy())
            self._next_id += 1
            alive.append(t)
            out.append(Tracked(t.box.copy(), t.id, t.score, held=False))
        self.tracks = alive
        return out
