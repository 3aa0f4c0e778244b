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
from faceanon.detection.base import Detector, cut, detect_many, from_crop
from faceanon.detection.centerface import empty, resize
from faceanon.types import Detections, Frame, check_frame

MAX_PASS_PIXELS = 2560 * 1440
"""The largest image the whole-frame pass runs on in one network call. A larger one (4K, a
12-Mpixel drone still) runs at the same scale in tiles of ``PASS_TILE`` px plus one downscaled
pass, so the same faces are found with the memory of a ~1.6-Mpixel pass (a 4000x3000 frame in
one pass peaked at 3 GB, benchmarks/bench_memory.py)."""
PASS_TILE = 1280

EXPECTED_THRESHOLD = 0.3
"""The score a face found on the recheck crop of an *expected* box (a tracked face the whole-frame
pass missed) needs, instead of ``threshold``: the tracker already says a face is there, and a small
one scores near the threshold. Faces left outside the anonymized boxes at 0.5 / 0.3 / 0.2
(``bench_misses.py --every 2``, in-process, one run each): 300-frame crowd clip 30 / 7 / 8 of 3600;
held-out seeds 1 and 2 of the crowd and shake clips 26 / 7 / 8, 57 / 50 / 43, 36 / 34 / 34,
36 / 38 / 37 of 1440; the blurred area per frame the same to 0.1 %, so no false faces were kept.
0.3: the higher of the two that measured alike."""

COVERED = 0.7
"""A weak candidate with this share of its area inside a strong detection is not rechecked: all it
could find lies in a region that is anonymized anyway."""


class TiledDetector:
    """Wrap a detector: downscale to ``detect_size``, recheck weak small candidates, add tiles.

    ``inner``: the detector run on the whole (detect-size) frame, on tiles and on recheck crops.
    Its own score threshold is the *candidate* threshold: it must be at most ``threshold`` (the
    factory builds it with ``CANDIDATE_THRESHOLD``), since only candidates it returns can be rechecked.

    ``threshold``: final minimum score. ``detect_size``: the longer frame side is downscaled to this
    many pixels before anything runs (None = native); boxes come back in frame pixels.
    ``tiles``: also detect on square tiles of ``tile_size`` detect-frame pixels overlapping by
    ``tile_overlap`` (``geometry.tiles``), each upscaled by ``tile_scale`` (costs ``tile_scale``\\
    :sup:`2` times a full pass). Tile detections touching an inner tile edge are dropped (the face
    lies whole in a neighbour).

    ``expected_threshold``: what a face found where the tracker expects one needs on its recheck crop
    (at most ``threshold``; :data:`EXPECTED_THRESHOLD`).

    Recheck: candidates from the whole-frame pass with score in [candidate threshold,
    ``threshold``), height <= ``recheck_below`` px and less than ``COVERED`` of their area inside a
    face already found, the ``recheck_max`` best, are each re-detected on a square crop
    ``recheck_context`` x their size, resized to ``recheck_size`` px (so the face is
    ~recheck_size/recheck_context px there); a candidate is kept when the crop gives a box with
    score >= ``threshold`` overlapping it (IoU >= 0.3), and that box replaces it. Images whose
    longer side is < 2 x ``recheck_size`` (e.g. the crops of :func:`~faceanon.detection.refine`) are
    not rechecked; :meth:`detect_batch` runs a batch of them in one network call.

    ``fine``: the detector for the recheck and refine crops (default ``inner``): the factory passes
    the fp32 network here when ``inner`` runs int8, since the crops are small (cheap) and carry the
    faces int8 scores too low (benchmarks/bench_small_faces.py).

    Everything found is merged with NMS at ``nms_iou``.
    """

    takes_expected = True  # detect(frame, expected): the Anonymizer passes its tracker's prediction

    def __init__(self, inner: Detector, *, threshold: float = 0.5, nms_iou: float = 0.4,
                 detect_size: int | None = None, tiles: bool = False, tile_size: int = 640,
                 tile_overlap: float = 0.25, tile_scale: float = 2.0, recheck_below: float = 48.0,
                 recheck_max: int = 48, recheck_context: float = 3.0, recheck_size: int = 128,
                 fine: Detector | None = None, max_pass_pixels: int = MAX_PASS_PIXELS,
                 pass_tile: int = PASS_TILE, expected_threshold: float = EXPECTED_THRESHOLD) -> None:
        self.inner = inner
        self.max_pass_pixels = int(max_pass_pixels)
        self.pass_tile = int(pass_tile)
        self.fine = inner if fine is None else fine
        self.threshold = float(threshold)
        self.expected_threshold = min(float(expected_threshold), self.threshold)
        self.nms_iou = float(nms_iou)
        self.detect_size = detect_size
        self.tiles = tiles
        self.tile_size = int(tile_size)
        self.tile_overlap = float(tile_overlap)
        self.tile_scale = float(tile_scale)
        self.recheck_below = recheck_below
        self.recheck_max = recheck_max
        self.recheck_context = recheck_context
        self.recheck_size = recheck_size

    @property
    def name(self) -> str:
        return f"tiled({getattr(self.inner, 'name', type(self.inner).__name__)})"

    def _small(self, frame: Frame) -> bool:
        return max(frame.shape[:2]) < 2 * self.recheck_size and (
            self.detect_size is None or max(frame.shape[:2]) <= self.detect_size)

    def detect_batch(self, frames: list[Frame]) -> list[Detections]:
        """:meth:`detect` for same-size frames; small ones (refine crops) share one network run."""
        if frames and self._small(frames[0]) and not self.tiles:
            return [d.select(d.scores >= self.threshold) for d in detect_many(self.fine, frames)]
        return [self.detect(f) for f in frames]

    def detect(self, frame: Frame, expected=None) -> Detections:
        """Faces in ``frame``. ``expected``: (N, 4) frame-pixel boxes where faces are known to be
        (a tracker's prediction, :meth:`faceanon.tracking.Tracker.expected`); each one the whole-frame
        pass did not find is rechecked like a weak candidate (:meth:`_recheck_expected`)."""
        check_frame(frame)
        fh, fw = frame.shape[:2]
        s = 1.0
        if self.detect_size is not None and max(fh, fw) > self.detect_size:
            s = self.detect_size / max(fh, fw)
        iw, ih = max(1, round(fw * s)), max(1, round(fh * s))
        image = resize(frame, iw, ih)

        found = self._whole(image)
        merged = found.select(found.scores >= self.threshold)
        # Small images (e.g. refine()'s crops) hold no face small enough to need the recheck.
        if max(iw, ih) >= 2 * self.recheck_size:
            merged = merged.concat(self._recheck(image, found.select(found.scores < self.threshold), merged.boxes))
            if expected is not None and len(expected):
                merged = merged.concat(self._recheck_expected(image, geometry.as_boxes(expected) * s, merged.boxes))
        if self.tiles:
            merged = merged.concat(self._tiles(image))
        if len(merged) > 1:
            merged = merged.select(geometry.nms(merged.boxes, merged.scores, self.nms_iou))
        if s != 1.0:
            merged = merged.transformed(fw / iw, fh / ih)
            merged = Detections(geometry.clip(merged.boxes, fw, fh), merged.scores, merged.landmarks)
        return merged

    def _whole(self, image: Frame) -> Detections:
        """The whole-frame pass, weak candidates included. Above ``max_pass_pixels`` it runs as
        native-scale tiles of ``pass_tile`` px overlapping by ``o`` = a quarter, plus one pass
        downscaled to ``pass_tile`` on its longer side. A face up to 0.8 ``o`` tall lies whole, and
        clear of the inner edges by 0.1 ``o``, in some tile; boxes within that margin of an inner
        edge (cut faces) are dropped, and the coarse pass gives only the faces above 0.5 ``o`` (tile
        boxes mostly inside one of those are pieces of it)."""
        h, w = image.shape[:2]
        if h * w <= self.max_pass_pixels:
            return self.inner.detect(image)
        t = self.pass_tile
        o = 0.25 * t
        s = t / max(h, w)
        sw, sh = max(1, round(w * s)), max(1, round(h * s))
        coarse = self.inner.detect(resize(image, sw, sh)).transformed(w / sw, h / sh)
        big = coarse.select(coarse.boxes[:, 3] - coarse.boxes[:, 1] > 0.5 * o)
        out, strong = big, big.boxes[big.scores >= self.threshold]
        for b in geometry.tiles(w, h, t, 0.25):
            tile = np.ascontiguousarray(image[b[1]:b[3], b[0]:b[2]])
            d = from_crop(self.inner.detect(tile), b, (b[2] - b[0], b[3] - b[1]))
            drop = _on_inner_edge(d.boxes, b, w, h, tol=0.1 * o)
            if len(strong) and len(d):  # a piece of a large face (anonymized with it anyway)
                drop |= _inside(d.boxes, strong) >= COVERED
            out = out.concat(d.select(~drop))
        if len(out) > 1:
            out = out.select(geometry.nms(out.boxes, out.scores, self.nms_iou))
        return Detections(geometry.clip(out.boxes, w, h), out.scores, out.landmarks)

    def _redetect(self, image: Frame, boxes: np.ndarray, threshold: float) -> list[tuple[Detections, tuple]]:
        """For each box: the faces at ``threshold`` (image px) on a square crop ``recheck_context``
        x its size resized to ``recheck_size`` px, one network call for all, with the crop box."""
        size = (self.recheck_size, self.recheck_size)
        cuts = [cut(image, c, size) for c in geometry.square(geometry.expand(boxes, self.recheck_context))]
        found = detect_many(self.fine, [p for p, _ in cuts])
        return [(from_crop(d.select(d.scores >= threshold), crop, size), crop)
                for d, (_, crop) in zip(found, cuts, strict=True)]

    def _recheck(self, image: Frame, weak: Detections, strong: np.ndarray) -> Detections:
        _, _, _, bh = geometry.center_size(weak.boxes)
        keep = bh <= self.recheck_below
        if len(strong) and keep.any():
            keep &= _inside(weak.boxes, strong) < COVERED
        weak = weak.select(keep)
        if len(weak) == 0:
            return empty()
        weak = weak.select(np.argsort(-weak.scores, kind="stable")[: self.recheck_max])
        out = empty()
        for i, (d, _) in enumerate(self._redetect(image, weak.boxes, self.threshold)):
            if len(d) == 0:
                continue
            overlap = geometry.iou(weak.boxes[i], d.boxes)[0]
            j = int(np.argmax(overlap + 1e-3 * d.scores))  # best overlap, then score
            if overlap[j] >= 0.3:
                out = out.concat(d.select([j]))
        h, w = image.shape[:2]
        return Detections(geometry.clip(out.boxes, w, h), out.scores, out.landmarks)

    def _recheck_expected(self, image: Frame, expected: np.ndarray, found: np.ndarray) -> Detections:
        """Re-detect each ``expected`` box (image px) that no face ``found`` already matches, on a
        crop ``recheck_context`` x its size resized to ``recheck_size`` px, as :meth:`_recheck`
        does for weak candidates. A face of 0.5-2x the expected height found there at
        ``expected_threshold`` (:data:`EXPECTED_THRESHOLD`) is kept wherever in the crop (the
        expected box is a prediction: the face may be off it), except a piece, cut by the crop's
        edge, of a face found already (it could win the NMS over that face's whole box; a piece of
        a face not found otherwise is kept: it covers part of it). Why: a small face scores near
        the threshold, so the whole-frame pass finds it in some frames only (a 20-px face of the
        crowded benchmark clip in 55 % of them), and a face the tracker knows is worth a second
        look where it should be."""
        h, w = image.shape[:2]
        expected = geometry.clip(expected, w, h)
        ex, ey, _, eh = geometry.center_size(expected)
        # small faces only (the whole-frame pass finds larger ones in nearly every frame), each once
        todo = (eh >= 1.0) & (eh <= self.recheck_below)
        for i in np.flatnonzero(todo):
            dup = (np.abs(ex[:i] - ex[i]) <= 0.5 * eh[i]) & (np.abs(ey[:i] - ey[i]) <= 0.5 * eh[i]) & todo[:i]
            todo[i] = not dup.any()
        if len(found) and todo.any():
            # matched: a found face of similar height centred within one expected height (the
            # prediction lags a face that turns or speeds up)
            fx, fy, _, fh = geometry.center_size(found)
            near = ((np.abs(fx[None] - ex[:, None]) <= eh[:, None]) & (np.abs(fy[None] - ey[:, None]) <= eh[:, None])
                    & (fh[None] >= 0.5 * eh[:, None]) & (fh[None] <= 2.0 * eh[:, None]))
            todo &= ~near.any(axis=1)
        expected, eh = expected[todo][: self.recheck_max], eh[todo][: self.recheck_max]
        if len(expected) == 0:
            return empty()
        out = empty()
        for i, (d, crop) in enumerate(self._redetect(image, expected, self.expected_threshold)):
            if len(d):
                dh = d.boxes[:, 3] - d.boxes[:, 1]
                keep = (dh >= 0.5 * eh[i]) & (dh <= 2.0 * eh[i])
                if len(found):  # drop the pieces of faces found already
                    keep &= ~(_on_inner_edge(d.boxes, crop, w, h) & (_inside(d.boxes, found) >= 0.5))
                out = out.concat(d.select(keep))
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
            d = from_crop(d.select(d.scores >= self.threshold), np.asarray(b, np.float32), size)
            if len(d) == 0:
                continue
            out = out.concat(d.select(~_on_inner_edge(d.boxes, b, w, h)))
        return out


def _on_inner_edge(fb: np.ndarray, b, w: int, h: int, tol: float = 1.0) -> np.ndarray:
    """(N,) boxes ``fb`` found in tile ``b`` of a ``w`` x ``h`` image that come within ``tol`` px of
    one of the tile's inner edges. Such a face is whole in the neighbouring tile (overlap), and its partial box here
    would survive NMS beside the whole one: callers drop it."""
    return (((fb[:, 0] <= b[0] + tol) & (b[0] > 0)) | ((fb[:, 1] <= b[1] + tol) & (b[1] > 0))
            | ((fb[:, 2] >= b[2] - tol) & (b[2] < w)) | ((fb[:, 3] >= b[3] - tol) & (b[3] < h)))


def _inside(boxes: np.ndarray, others: np.ndarray) -> np.ndarray:
    """(N,) the largest share of each box's area that lies inside one of ``others``."""
    x1 = np.maximum(boxes[:, None, 0], others[None, :, 0])
    y1 = np.maximum(boxes[:, None, 1], others[None, :, 1])
    x2 = np.minimum(boxes[:, None, 2], others[None, :, 2])
    y2 = np.minimum(boxes[:, None, 3], others[None, :, 3])
    inter = np.clip(x2 - x1, 0, None) * np.clip(y2 - y1, 0, None)
    return (inter / np.maximum(geometry.area(boxes), 1e-6)[:, None]).max(axis=1)
