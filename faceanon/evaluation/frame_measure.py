"""One frame's measurements (paper §IV): :func:`measure` compares an original frame with its
anonymized version and returns a :class:`FrameMeasure`; no files are written here.

The original's faces are found by the pipeline's detector (or taken from the pipeline's own
result) and dlib's HOG detector and merged (:func:`merge_faces`); then per face the dlib distance
original <-> anonymized at the same box and whether the anonymized frame still shows that person
(a leak); ORB keypoints inside / outside the face regions; the pixels outside them.
:data:`DEFINITIONS` (written into every report) says exactly what each number is.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from faceanon import geometry
from faceanon.evaluation import identity, perception
from faceanon.types import Detections

DEFINITIONS = {
    "distance": identity.DISTANCE_DEFINITION,
    "reid_threshold": identity.REID_THRESHOLD,
    "reidentified": "an original face whose anonymized version (same box, same frame) is at distance "
                    "< reid_threshold from it",
    "leak": "A face found in the anonymized frame (by the pipeline's detector or by dlib's HOG detector) "
            "that overlaps an original face (intersection >= leak_overlap of the smaller box) and is at "
            "distance < reid_threshold from that original face",
    "original_faces": "faces of the original frame found by the pipeline's detector and dlib's HOG "
                      "detector, merged (--run: the pipeline's own refined detections + HOG); a face only "
                      "HOG finds needs an SVM margin >= hog_alone_min_margin",
    "face_regions": "--run: the pixels the pipeline's mattes touched (alpha > 0); compare mode: the "
                    "square of each original face box grown by region_scale",
    "orb_matched": "an original ORB keypoint (ORB-SLAM2 settings: 2000 features, scale 1.2, 8 levels, "
                   "whole frame) with an anonymized-frame keypoint within 3 px whose descriptor is "
                   "within 50 bits (ORB-SLAM2 TH_LOW); outside_far = outside keypoints whose 31x31 "
                   "descriptor patch (scaled to their pyramid level) cannot reach a face region",
    "background_exact": "share of pixels outside the face regions where any channel differs at all, "
                        "and the largest absolute difference (0..255)",
    "background_beyond_noise": "share of pixels outside the face regions differing by more than the "
                               "tolerance after a 3x3 opening; tolerance = 99.9th percentile of "
                               "|codec reference - original| (the original through the same "
                               "encoder/crf) or --noise-tolerance",
    "vo": "monocular visual odometry on each video: ORB matches (ratio 0.8) between frames k and "
          "k+vo_stride, refined by Lucas-Kanade, essential matrix (RANSAC 0.5 px), recoverPose; "
          "pinhole K with f = longer frame side unless --focal; per-step rotation error = angle of "
          "R_orig^T R_anon, translation error = angle between the unit translations, over the steps "
          "a homography does not explain (>= 90 % of the essential matrix's inliers: planar scene or "
          "pure rotation, where the translation direction is undetermined)",
}


@dataclass(frozen=True)
class EvalOptions:
    """What to measure and how. Plain values (see the CLI for their flags)."""

    reid_threshold: float = identity.REID_THRESHOLD
    region_scale: float = 1.6
    leak_overlap: float = 0.3
    hog_upsample: int = 1
    hog_alone_min_margin: float = 0.3
    orb_features: int = perception.ORB_FEATURES
    every: int = 1
    max_frames: int | None = None
    vo: bool = True
    vo_stride: int = 3
    focal: float | None = None
    noise_tolerance: float = 0.0
    codec_reference: str = "auto"  # auto | on | off
    crf: int = 18
    crops_per_item: int = 12
    changed_threshold: float = 3.0


@dataclass
class Face:
    """One original face: the box used for the recognizer (dlib-style), the union of every
    detector's box for it (used for regions and overlaps), which detectors found it and the best
    score each gave."""

    box: np.ndarray
    extent: np.ndarray
    found_by: list[str]
    scores: dict[str, float] = field(default_factory=dict)


# CenterFace box -> the box dlib's HOG detector gives the same face. Measured on the 7 real faces
# of tests/data/eval, skimage's astronaut and the sdist's two partial Obama faces: the HOG box is
# 0.68-0.72x the CenterFace box's longer side and sits 0.02 of it lower. Descriptors from the
# mapped box are 0.00-0.12 (mean 0.05) from those of the HOG box; from the raw box 0.05-0.20.
DLIB_BOX_SCALE = (0.72, 0.72)
DLIB_BOX_SHIFT = (0.0, 0.02)


def to_dlib_box(box) -> np.ndarray:
    """Map a pipeline (CenterFace) face box to the framing dlib's shape predictor was trained on."""
    cx, cy, w, h = (float(v[0]) for v in geometry.center_size(box))
    s = max(w, h)
    nw, nh = s * DLIB_BOX_SCALE[0], s * DLIB_BOX_SCALE[1]
    cx, cy = cx + DLIB_BOX_SHIFT[0] * s, cy + DLIB_BOX_SHIFT[1] * s
    return np.array([cx - nw / 2, cy - nh / 2, cx + nw / 2, cy + nh / 2], np.float32)


def overlap(a, b) -> np.ndarray:
    """(N, M) intersection over the smaller of the two boxes."""
    a, b = geometry.as_boxes(a), geometry.as_boxes(b)
    inter = geometry.intersection_over_first(a, b) * geometry.area(a)[:, None]
    smaller = np.minimum(geometry.area(a)[:, None], geometry.area(b)[None, :])
    return np.where(smaller > 0, inter / np.maximum(smaller, 1e-9), 0.0)


def merge_faces(found: dict[str, Detections], min_overlap: float = 0.5,
                hog_alone_min_margin: float = 0.0) -> tuple[list[Face], int]:
    """Merge the boxes several detectors found into one :class:`Face` each (greedy, by overlap).

    The recognizer box is the ``dlib_hog`` box when HOG found the face (the framing dlib's shape
    predictor expects), else :func:`to_dlib_box` of the first other detector's box. A face that
    only HOG found is kept only if its SVM margin is >= ``hog_alone_min_margin`` (HOG alone fires
    on face-like patterns, e.g. the astronaut's mission patch at margin 0.12; real faces missed by
    the pipeline score like the others, 0.6-2.0 on the test faces). Returns (faces, number of
    HOG-only boxes dropped).
    """
    faces: list[Face] = []
    order = sorted(found, key=lambda k: k != "dlib_hog")
    for name in order:
        for box, score in zip(found[name].boxes, found[name].scores, strict=True):
            for f in faces:
                if overlap(box, f.extent)[0, 0] >= min_overlap:
                    f.extent = np.array([min(f.extent[0], box[0]), min(f.extent[1], box[1]),
                                         max(f.extent[2], box[2]), max(f.extent[3], box[3])], np.float32)
                    if name not in f.found_by:
                        f.found_by.append(name)
                    f.scores[name] = max(f.scores.get(name, 0.0), float(score))
                    break
            else:
                rbox = np.asarray(box, np.float32) if name == "dlib_hog" else to_dlib_box(box)
                faces.append(Face(rbox, np.asarray(box, np.float32).copy(), [name], {name: float(score)}))
    min_score = 1.0 / (1.0 + np.exp(-hog_alone_min_margin))  # HOG scores are sigmoid(margin)
    kept = [f for f in faces if f.found_by != ["dlib_hog"] or f.scores["dlib_hog"] >= min_score]
    return kept, len(faces) - len(kept)


@dataclass
class Leak:
    item: str
    frame: int
    face: int
    detectors: list[str]
    box: list[float]
    distance: float
    crop: str | None = None


@dataclass
class FrameMeasure:
    """What :func:`measure` found in one frame. ``faces``: the original's merged faces;
    ``found_by``: boxes per detector on the original; ``output_faces``: faces per detector on the
    anonymized frame (HOG counted above ``hog_alone_min_margin`` only); ``regions`` / ``held``:
    the pipeline's (``--run``) or None; ``changed``: faces whose box changed by more than
    ``changed_threshold`` on average; ``distances``: dlib distance per face (empty without a
    recognizer); ``embeddings``: (N, 128) original descriptors or None; ``leaks``: None when not
    checked; ``orb``: :func:`perception.orb_compare`; ``background``: :func:`perception.pixel_change`."""

    frame: int
    faces: list[Face]
    found_by: dict[str, int]
    hog_alone_dropped: int
    output_faces: dict[str, int]
    regions: int | None
    held: int | None
    changed: int
    distances: list[float]
    reidentified: int
    embeddings: np.ndarray | None
    leaks: list[Leak] | None
    orb: dict
    background: dict

    def record(self) -> dict:
        """The per-frame entry of the report (JSON-ready)."""
        rec: dict = {"frame": self.frame, "faces": len(self.faces), "found_by": self.found_by,
                     "hog_alone_dropped": self.hog_alone_dropped, "output_faces": self.output_faces}
        if self.regions is not None:
            rec.update(regions=self.regions, held=self.held)
        rec["changed"] = self.changed
        if self.leaks is not None:
            rec["leaks"] = len(self.leaks)
        rec.update(distances=[round(d, 4) for d in self.distances], reidentified=self.reidentified,
                   orb={r: self.orb[r]["matched_fraction"] for r in ("inside", "outside", "outside_far")},
                   background={k: self.background[k] for k in ("changed_fraction", "max_abs_diff",
                                                               "beyond_noise_fraction")})
        return rec


def _detect_all(frame, detector, recognizer, hog_upsample: int, pipeline_faces=None) -> dict[str, Detections]:
    found: dict[str, Detections] = {}
    if pipeline_faces is not None:
        found["pipeline"] = pipeline_faces
    elif detector is not None:
        found["pipeline"] = detector.detect(frame)
    if recognizer is not None:
        found["dlib_hog"] = recognizer.detect(frame, hog_upsample)
    return found


def measure(k: int, original: np.ndarray, anonymized: np.ndarray, *, detector, recognizer, options: EvalOptions,
            item: str = "", result=None, reference: np.ndarray | None = None, features=None) -> FrameMeasure:
    """Measure frame ``k`` (same-shape (H, W, 3) uint8 RGB frames).

    ``detector``: the pipeline's (``detect(frame) -> Detections``) or None; ``recognizer``: a
    :class:`~faceanon.evaluation.identity.FaceRecognizer` or None (identity and leaks then not
    measured); ``result``: the pipeline's FrameResult (``--run``: its faces and exact mattes are
    used); ``reference``: the codec-reference frame; ``features``: the two frames' ORB features
    when already computed; ``item``: the file's name, recorded in its leaks.
    """
    opt = options
    h, w = original.shape[:2]
    # a frame between detected ones carries bridged regions, not faces: the detector looks itself
    found = _detect_all(original, detector, recognizer, opt.hog_upsample,
                        None if result is None or getattr(result, "between", False) else result.faces)
    faces, dropped = merge_faces(found, hog_alone_min_margin=opt.hog_alone_min_margin)
    hog_min = 1.0 / (1.0 + np.exp(-opt.hog_alone_min_margin))
    out_found = _detect_all(anonymized, detector, recognizer, opt.hog_upsample)
    # Face regions the anonymizer may change.
    if result is not None:
        mask = perception.mask_from_mattes((h, w), result.masks)
    else:
        mask = perception.face_mask((h, w), np.array([f.extent for f in faces], np.float32).reshape(-1, 4),
                                    opt.region_scale)
    changed = 0
    for f in faces:
        x1, y1, x2, y2 = geometry.to_int(geometry.clip(f.extent, w, h)[0])
        if x2 > x1 and y2 > y1:
            diff = np.abs(original[y1:y2, x1:x2].astype(np.int16) - anonymized[y1:y2, x1:x2]).mean()
            changed += int(diff > opt.changed_threshold)
    # Identity: each original face against the anonymized frame at the same box.
    dists: list[float] = []
    e_o = leaks = None
    if recognizer is not None and faces:
        rboxes = np.array([f.box for f in faces], np.float32)
        e_o = recognizer.embed(original, rboxes)
        e_a = recognizer.embed(anonymized, rboxes)
        dists = [float(np.linalg.norm(a - b)) for a, b in zip(e_o, e_a, strict=True)]
        leaks = find_leaks(item, k, anonymized, faces, e_o, out_found, recognizer, opt)
    return FrameMeasure(
        frame=k, faces=faces, found_by={name: len(d) for name, d in found.items()}, hog_alone_dropped=dropped,
        # HOG boxes count here as faces only above hog_alone_min_margin (its weak hits are
        # face-like patterns); the leak check uses them all.
        output_faces={name: int((d.scores >= hog_min).sum()) if name == "dlib_hog" else len(d)
                      for name, d in out_found.items()},
        regions=None if result is None else int(len(result.regions)),
        held=None if result is None else int(getattr(result, "held", 0)),
        changed=changed, distances=dists, reidentified=int(sum(d < opt.reid_threshold for d in dists)),
        embeddings=e_o, leaks=leaks,
        orb=perception.orb_compare(original, anonymized, mask, features=features),
        background=perception.pixel_change(original, anonymized, ~mask, tolerance=opt.noise_tolerance,
                                           reference=reference))


def find_leaks(item: str, k: int, anonymized, faces: list[Face], e_o, out_found: dict[str, Detections],
               recognizer, opt: EvalOptions) -> list[Leak]:
    """The leaks of frame ``k`` (see :data:`DEFINITIONS`), at most one per original face (the
    detectors that found it, the smallest distance), in face order; ``crop`` is left None."""
    extents = np.array([f.extent for f in faces], np.float32)
    per_face: dict[int, Leak] = {}
    for name, dets in out_found.items():
        if len(dets) == 0:
            continue
        ov = overlap(dets.boxes, extents)
        rboxes = np.array([b if name == "dlib_hog" else to_dlib_box(b) for b in dets.boxes], np.float32)
        e_out = recognizer.embed(anonymized, rboxes)
        for j in range(len(dets)):
            for i in np.nonzero(ov[j] >= opt.leak_overlap)[0]:
                d = float(np.linalg.norm(e_out[j] - e_o[i]))
                if d >= opt.reid_threshold:
                    continue
                lk = per_face.get(int(i))
                if lk is None:
                    per_face[int(i)] = Leak(item, k, int(i), [name], [round(float(v), 1) for v in dets.boxes[j]],
                                            round(d, 4))
                else:
                    if name not in lk.detectors:
                        lk.detectors.append(name)
                    if d < lk.distance:
                        lk.distance = round(d, 4)
    return [lk for _, lk in sorted(per_face.items())]
