"""Small faces: detect-size downscaling, upscaled tiles and an upscaled re-check of weak candidates,
all behind the one :class:`~faceanon.detection.base.Detector` protocol.

Why these three (``benchmarks/bench_small_faces.py``, 1080p, 36 real faces per height, threshold
0.5): CenterFace's single native pass finds faces >= 30 px (recall 0.94; 0.78 at 24 px, 0.39 at
20 px, 0 at 16 px). A smaller face needs more pixels per face, i.e. upscaling; upscaling the whole
frame, or tiles of it, costs the square of the factor (tiles x2: ~7x the single pass). But the
native pass already *sees* most small faces, only with a low heatmap score (0.02 to 0.5), and the
background gives few candidates that weak, so re-detecting just those candidates on small upscaled
crops ("recheck", the default) reaches recall 0.92 at 20 px (0.72 at 16 px) at about the cost of
the single pass. Tiles x2 ("on") reach 0.94 at 16 px, for GPUs or offline runs.
"""

from __future__ import annotations

import numpy as np

from faceanon import geometry
from faceanon.detection.base import Detector, cut, detect_many
from faceanon.detection.centerface import empty, resize
from faceanon.types import Detections, Frame, check_frame

TILE_MODES = ("auto", "on", "off")


class TiledDetector:
    """Wrap a detector: downscale to ``detect_size``, add upscaled tiles and a weak-candidate recheck.

    ``inner``: the detector run on the whole (detect-size) frame, on tiles and on recheck crops.
    Its own score threshold is the *candidate* threshold: it must be at most ``threshold`` (the
    factory builds it with ``recheck_threshold``), since only candidates it returns can be rechecked.

    ``threshold``: final minimum score. ``detect_size``: the longer frame side is downscaled to this
    many pixels before anything runs (None = native); boxes come back in frame pixels.
    ``tile``: "on" also runs the tiles; "auto" runs them only when the detect-size frame's longer
    side is > ``tile_auto_factor * tile_size`` *and* ``tile_auto`` is True (tiles are expensive:
    ``tile_scale``\\ :sup:`2` times a full pass); "off" runs neither tiles nor the recheck.
    ``tile_size``/``tile_overlap``: square tile edge in detect-frame pixels and the overlap
    fraction (``geometry.tiles``); each tile is upscaled by ``tile_scale`` before detection.
    Tile detections touching an inner tile edge are dropped (the face lies whole in a neighbour).

    Recheck (when ``tile`` is not "off" and ``recheck``): candidates from the whole-frame pass with
    score in [candidate threshold, ``threshold``) and height <= ``recheck_below`` px, the
    ``recheck_max`` best, are each re-detected on a square crop ``recheck_context`` x their size,
    resized to ``recheck_size`` px (so the face is ~recheck_size/recheck_context px there); a
    candidate is kept when the crop gives a box with score >= ``threshold`` overlapping it (IoU >=
    0.3), and that box replaces it. Images whose longer side is < 2 x ``recheck_size`` (e.g. the
    crops of :func:`~faceanon.detection.refine`) are not rechecked.

    Everything found is merged with NMS at ``nms_iou``.
    """

    def __init__(self, inner: Detector, *, threshold: float = 0.5, nms_iou: float = 0.4,
                 detect_size: int | None = None, tile: str = "auto", tile_size: int = 640,
                 tile_overlap: float = 0.25, tile_scale: float = 2.0, tile_auto: bool = False,
                 tile_auto_factor: float = 1.5, recheck: bool = True, recheck_below: float = 48.0,
                 recheck_max: int = 48, recheck_context: float = 3.0, recheck_size: int = 128) -> None:
        if tile not in TILE_MODES:
            raise ValueError(f"tile must be one of {TILE_MODES}, got {tile!r}")
        if not 0.0 <= tile_overlap < 1.0:
            raise ValueError(f"tile_overlap must be in [0, 1), got {tile_overlap}")
        if tile_size < 32 or tile_scale <= 0:
            raise ValueError("tile_size must be >= 32 and tile_scale > 0")
        self.inner = inner
        self.threshold = float(threshold)
        self.nms_iou = float(nms_iou)
        self.detect_size = detect_size
        self.tile = tile
        self.tile_size = int(tile_size)
        self.tile_overlap = float(tile_overlap)
        self.tile_scale = float(tile_scale)
        self.tile_auto = tile_auto
        self.tile_auto_factor = tile_auto_factor
        self.recheck = recheck
        self.recheck_below = recheck_below
        self.recheck_max = recheck_max
        self.recheck_context = recheck_context
        self.recheck_size = recheck_size

    @property
    def name(self) -> str:
        return f"tiled({getattr(self.inner, 'name', type(self.inner).__name__)})"

    def uses_tiles(self, width: int, height: int) -> bool:
        """Whether a detect-size frame of this size is tiled."""
        if self.tile == "on":
            return True
        return self.tile == "auto" and self.tile_auto and max(width, height) > self.tile_auto_factor * self.tile_size

    def detect(self, frame: Frame) -> Detections:
        check_frame(frame)
        fh, fw = frame.shape[:2]
        s = 1.0
        if self.detect_size is not None and max(fh, fw) > self.detect_size:
            s = self.detect_size / max(fh, fw)
        iw, ih = max(1, round(fw * s)), max(1, round(fh * s))
        image = resize(frame, iw, ih)

        found = self.inner.detect(image)
        strong = found.select(found.scores >= self.threshold)
        parts = [strong]
        # Small images (e.g. refine()'s crops) hold no face small enough to need the recheck.
        if self.tile != "off" and self.recheck and max(iw, ih) >= 2 * self.recheck_size:
            parts.append(self._recheck(image, found.select(found.scores < self.threshold)))
        if self.uses_tiles(iw, ih):
            parts.append(self._tiles(image))
        merged = parts[0]
        for p in parts[1:]:
            merged = merged.concat(p)
        if len(merged) > 1:
            merged = merged.select(geometry.nms(merged.boxes, merged.scores, self.nms_iou))
        if s != 1.0:
            merged = merged.transformed(fw / iw, fh / ih)
            merged = Detections(geometry.clip(merged.boxes, fw, fh), merged.scores, merged.landmarks)
        return merged

    def _recheck(self, image: Frame, weak: Detections) -> Detections:
        _, _, _, bh = geometry.center_size(weak.boxes)
        weak = weak.select(bh <= self.recheck_below)
        if len(weak) == 0:
            return weak
        weak = weak.select(np.argsort(-weak.scores, kind="stable")[: self.recheck_max])
        size = (self.recheck_size, self.recheck_size)
        crops = geometry.square(geometry.expand(weak.boxes, self.recheck_context))
        cut_boxes, patches = [], []
        for c in crops:
            patch, cb = cut(image, c, size)
            patches.append(patch)
            cut_boxes.append(cb)
        kept = []
        for i, d in enumerate(detect_many(self.inner, patches)):
            d = d.select(d.scores >= self.threshold)
            if len(d) == 0:
                continue
            boxes = geometry.crop_to_frame(d.boxes, cut_boxes[i], size)
            overlap = geometry.iou(weak.boxes[i], boxes)[0]
            j = int(np.argmax(overlap + 1e-3 * d.scores))  # best overlap, then score
            if overlap[j] < 0.3:
                continue
            lms = None
            if d.landmarks is not None:
                cb = cut_boxes[i]
                k = (cb[2] - cb[0]) / size[0]
                lms = d.landmarks[j : j + 1] * k + cb[:2]
            kept.append(Detections(boxes[j : j + 1], d.scores[j : j + 1], lms))
        out = empty()
        for k in kept:
            out = out.concat(k)
        h, w = image.shape[:2]
        return Detections(geometry.clip(out.boxes, w, h), out.scores, out.landmarks)

    def _tiles(self, image: Frame) -> Detections:
        h, w = image.shape[:2]
        boxes = geometry.tiles(w, h, self.tile_size, self.tile_overlap)
        if len(boxes) <= 1 and self.tile_scale == 1.0:
            return empty()
        out = empty()
        # Same-size tiles run as one batch; geometry.tiles makes all tiles one size.
        tw, th = boxes[0][2] - boxes[0][0], boxes[0][3] - boxes[0][1]
        size = (max(1, round(tw * self.tile_scale)), max(1, round(th * self.tile_scale)))
        patches = [cut(image, b, size)[0] for b in boxes]
        for b, d in zip(boxes, detect_many(self.inner, patches), strict=True):
            d = d.select(d.scores >= self.threshold)
            if len(d) == 0:
                continue
            fb = geometry.crop_to_frame(d.boxes, b, size)
            # A face cut by an inner tile edge is whole in the neighbouring tile (overlap), and its
            # partial box here would survive NMS beside the whole one: drop it.
            tol = 1.0
            inner_edge = (
                ((fb[:, 0] <= b[0] + tol) & (b[0] > 0))
                | ((fb[:, 1] <= b[1] + tol) & (b[1] > 0))
                | ((fb[:, 2] >= b[2] - tol) & (b[2] < w))
                | ((fb[:, 3] >= b[3] - tol) & (b[3] < h))
            )
            keep = ~inner_edge
            if not keep.any():
                continue
            lms = None
            if d.landmarks is not None:
                k = tw / size[0]
                lms = d.landmarks[keep] * k + np.array(b[:2], np.float32)
            out = out.concat(Detections(fb[keep], d.scores[keep], lms))
        return out

