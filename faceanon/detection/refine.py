"""Repeated tight detection (paper Algorithm 2, step 2: "while ratio < R_thr do D(f_D) -> f_D").

The paper re-runs the face detector on the detected face's image f_D until the face occupies at
least R_thr of f_D, because its generators work best on an image "full of one face". Here:

* f_D of round k is a **square crop** of the frame (padded black where it leaves the frame),
  resized to ``crop_size`` x ``crop_size`` before the detector runs on it.
* **ratio** = (area of the face box found in f_D) / (area of f_D), both in frame pixels; the face
  box is the detection in the crop that best matches the current box (highest IoU, then score).
* Round 1's crop is the current box made square and grown by ``crop_scale`` (context for a coarse
  or shifted box). Each later crop is centred on the newest box and sized so that box would fill
  ``R_thr * _SLACK`` of it (never less than ``_MIN_FIT`` x the box's longer side, so the face fits).
  Hence the loop zooms in on the face round by round, and stops once the detector's box no longer
  shrinks by more than ~1 - 1/_SLACK between rounds: then ratio >= R_thr (or ``max_rounds`` ends).
* No round for a face at least ``RefineConfig.tight`` px tall: round 1's crop would show it at no
  more pixels than the frame does, so re-detecting adds no detail to tighten its box with; nor for
  one shorter than ``RefineConfig.min_px`` (the pipeline blurs those over the detector's box).
* Never lose a face: a round in which the detector finds nothing matching (IoU < ``_MIN_IOU``) ends
  the loop and the last box found (the coarse one if no round succeeded) is kept.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from faceanon import geometry
from faceanon.config import RefineConfig
from faceanon.detection.base import Detector, cut, detect_many, from_crop
from faceanon.types import Detections, Frame, check_frame

_SLACK = 1.1
"""Next crop sized for ratio R_thr * _SLACK: a round that shrinks the box < ~9% ends the loop."""
_MIN_FIT = 1.1
"""A crop side is at least this times the face box's longer side (elongated or cut boxes fit)."""
_MIN_IOU = 0.2
"""A detection in the crop is the same face only if its IoU with the current box is at least this."""


@dataclass(frozen=True)
class Refined:
    """Result of :func:`refine` for one face.

    box: (4,) float32 x1, y1, x2, y2 in frame px, clipped to the frame. score: the detector's score
    of the last successful round (the input score when none succeeded). rounds: number of rounds in
    which the face was re-detected (0 = the coarse box was kept). ratio: face area / crop area of
    the last successful round (0.0 when rounds == 0). crop: (4,) float32 the square f_D of that
    round in frame px (it may extend past the frame; round 1's planned crop when rounds == 0).
    landmarks: (5, 2) float32 frame px, or None when no round succeeded or the detector gives none.
    """

    box: np.ndarray
    score: float
    rounds: int
    ratio: float = 0.0
    crop: np.ndarray | None = None
    landmarks: np.ndarray | None = None


def first_crop(box, config: RefineConfig) -> np.ndarray:
    """Round 1's f_D: the box made square and grown by ``crop_scale`` (frame px, (4,))."""
    return geometry.square(geometry.expand(box, config.crop_scale))[0]


def next_crop(box, r_thr: float) -> np.ndarray:
    """A later round's f_D: centred on ``box``, the box fills ``r_thr * _SLACK`` of it."""
    cx, cy, w, h = (float(v[0]) for v in geometry.center_size(box))
    side = max(math.sqrt(max(w * h, 1e-6) / (r_thr * _SLACK)), _MIN_FIT * max(w, h), 1.0)
    return geometry.from_center_size(cx, cy, side, side)[0]


def refine(detector: Detector, frame: Frame, box, config: RefineConfig, *, score: float = 0.0) -> Refined:
    """Repeated tight detection of one face (see the module docstring for ratio and crops).

    ``frame``: (H, W, 3) uint8 RGB. ``box``: the coarse face box (x1, y1, x2, y2) in frame px.
    ``score``: the coarse box's score, returned when no round re-detects the face.
    """
    return _refine_many(detector, frame, geometry.as_boxes(box), np.array([score], np.float32), None, config)[0]


def refine_all(detector: Detector, frame: Frame, detections: Detections, config: RefineConfig, *,
               nms_iou: float = 0.4) -> Detections:
    """:func:`refine` every detection (crops of one round run as one batch), then NMS at ``nms_iou``.

    Faces whose refinement failed keep their coarse box, score and landmarks; no face is dropped
    except as a duplicate of another refined face (two coarse boxes that converge on one face).
    """
    if len(detections) == 0:
        return detections
    res = _refine_many(detector, frame, detections.boxes, detections.scores, detections.landmarks, config)
    boxes = np.stack([r.box for r in res])
    scores = np.array([r.score for r in res], np.float32)
    lms = None
    if all(r.landmarks is not None for r in res):
        lms = np.stack([r.landmarks for r in res])
    out = Detections(boxes, scores, lms)
    return out.select(geometry.nms(out.boxes, out.scores, nms_iou)) if len(out) > 1 else out


def _refine_many(detector: Detector, frame: Frame, boxes: np.ndarray, scores: np.ndarray,
                 landmarks: np.ndarray | None, config: RefineConfig) -> list[Refined]:
    check_frame(frame)
    fh, fw = frame.shape[:2]
    size = (int(config.crop_size), int(config.crop_size))
    n = len(boxes)
    cur = [np.asarray(b, np.float32) for b in boxes]  # unclipped: the loop follows the whole face
    score = [float(s) for s in scores]
    lms = [None if landmarks is None else landmarks[i] for i in range(n)]
    rounds = [0] * n
    ratio = [0.0] * n
    crop = [first_crop(b, config) for b in cur]
    planned = list(crop)
    # A face already as tall as round 1 would show it gets no round (RefineConfig.tight_px), nor
    # one too small to be synthesized (RefineConfig.min_px).
    active = [i for i in range(n) if config.max_rounds > 0 and config.min_px <= cur[i][3] - cur[i][1] < config.tight]
    for _ in range(max(0, int(config.max_rounds))):
        if not active:
            break
        cuts = [cut(frame, planned[i], size) for i in active]
        found = detect_many(detector, [p for p, _ in cuts])
        still = []
        for i, (_, cb), d in zip(active, cuts, found, strict=True):
            if len(d) == 0:
                continue  # lost on the crop: keep the last box
            in_crop = geometry.frame_to_crop(cur[i], cb, size)
            overlap = geometry.iou(in_crop, d.boxes)[0]
            j = int(np.lexsort((-d.scores, -overlap))[0])  # highest IoU, then highest score
            if overlap[j] < _MIN_IOU:
                continue  # what was found is not this face
            best = from_crop(d.select([j]), cb, size)
            cur[i], score[i] = best.boxes[0], float(best.scores[0])
            if best.landmarks is not None:
                lms[i] = best.landmarks[0]
            rounds[i] += 1
            crop[i] = cb
            ratio[i] = float(geometry.area(cur[i])[0] / geometry.area(cb)[0])
            if ratio[i] < config.r_thr:
                planned[i] = next_crop(cur[i], config.r_thr)
                still.append(i)
        active = still
    out = []
    for i in range(n):
        b = geometry.clip(cur[i], fw, fh)[0]
        if not (b[2] > b[0] and b[3] > b[1]):  # degenerate after clipping: keep the input box
            b = geometry.clip(boxes[i], fw, fh)[0]
        out.append(Refined(b, score[i], rounds[i], ratio[i], np.asarray(crop[i], np.float32), lms[i]))
    return out
