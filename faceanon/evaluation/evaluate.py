"""Evaluate anonymized media against the originals, frame by frame, as the paper's §IV measures it.

Two entry points (both stream: no video is held in memory):

* :func:`evaluate_pairs` -- ORIGINAL and ANONYMIZED files already on disk (matched by
  :func:`match_inputs`). The face regions are found again on the original (pipeline detector +
  dlib HOG) and grown by ``region_scale``; a lossy output is compared also against a
  decode + re-encode of the original (``codec reference``) to separate edits from codec noise.
* :func:`evaluate_run` -- anonymize the input with an :class:`~faceanon.pipeline.Anonymizer` and
  evaluate the frames it returns (lossless, before any encoding); the face regions are the exact
  mattes the pipeline pasted, and per-stage timings give the speed.

Per frame: the original's faces and the anonymized frame's faces (two detectors), dlib ResNet
distance original <-> anonymized at each original face, leaks, ORB keypoints inside / outside the
face regions, the pixels outside them; per video: monocular VO on both and the difference.

Definitions (also written into every report, :data:`DEFINITIONS`) say exactly what each number is.
"""

from __future__ import annotations

import os
import re
import tempfile
import time
from collections.abc import Callable
from dataclasses import asdict, dataclass, field
from pathlib import Path

import cv2
import numpy as np

from faceanon import geometry
from faceanon.errors import InputError
from faceanon.evaluation import identity, perception, plots
from faceanon.types import Detections

LOSSLESS_EXTS = frozenset({".png", ".bmp", ".tif", ".tiff", ".ppm", ".pnm", ".pgm", ".pbm", ".y4m", ".exr"})
ANON_SUFFIXES = ("_anonymized", ".anonymized", "-anonymized", "_anon", ".anon", "-anon")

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
class Pair:
    """One original file and its anonymized counterpart; ``name`` is the relative path shown in
    reports; ``label`` the identity (top folder) when the inputs are one folder per person."""

    original: Path
    anonymized: Path | None
    name: str
    label: str | None = None


# ------------------------------------------------------------------------------------ matching


def _slug(name: str) -> str:
    return re.sub(r"[^A-Za-z0-9._-]+", "_", name).strip("_") or "item"


def _strip_anon(stem: str) -> str:
    for suffix in ANON_SUFFIXES:
        if stem.endswith(suffix) and len(stem) > len(suffix):
            return stem[: -len(suffix)]
    return stem


def match_inputs(original: str | os.PathLike, anonymized: str | os.PathLike) -> list[Pair]:
    """Pair ORIGINAL with ANONYMIZED: two files, or two folders whose media files are matched by
    relative path, then by relative path without extension (``a/b.mov`` <-> ``a/b.mp4``), then
    with an ``_anonymized``-style suffix dropped. Every original needs a counterpart; extra
    anonymized files are ignored. Raises :class:`InputError` (one line) otherwise.
    """
    from faceanon.media import classify, list_media

    o, a = Path(original), Path(anonymized)
    for p, what in ((o, "original"), (a, "anonymized")):
        if not p.exists():
            raise InputError(f"{what} {p}: no such file or folder")
    ko, ka = classify(o), classify(a)
    if (ko == "dir") != (ka == "dir"):
        raise InputError(f"original {o} is {'a folder' if ko == 'dir' else 'a file'} but anonymized {a} is "
                         f"{'a folder' if ka == 'dir' else 'a file'}: give two files or two folders")
    if ko != "dir":
        return [Pair(o, a, o.name)]
    files_o = list_media(o)
    if not files_o:
        raise InputError(f"original folder {o}: no images or videos in it")
    files_a = list_media(a)
    by_rel = {p.relative_to(a).as_posix(): p for p in files_a}
    by_stem: dict[str, Path] = {}
    for p in files_a:
        rel = p.relative_to(a).with_suffix("")
        by_stem.setdefault(rel.as_posix(), p)
        by_stem.setdefault(rel.with_name(_strip_anon(rel.name)).as_posix(), p)
    pairs = []
    for p in files_o:
        rel = p.relative_to(o)
        stem = rel.with_suffix("").as_posix()
        match = by_rel.get(rel.as_posix()) or by_stem.get(stem)
        if match is None:
            raise InputError(f"no anonymized file for {rel.as_posix()} in {a} (files are matched by "
                             "relative path and name)")
        label = rel.parts[0] if len(rel.parts) >= 2 else None
        pairs.append(Pair(p, match, rel.as_posix(), label))
    return pairs


def list_inputs(path: str | os.PathLike) -> list[Pair]:
    """The files ``--run`` anonymizes: one file, or every media file of a folder."""
    from faceanon.media import classify, list_media

    p = Path(path)
    if not p.exists():
        raise InputError(f"input {p}: no such file or folder")
    if classify(p) != "dir":
        return [Pair(p, None, p.name)]
    files = list_media(p)
    if not files:
        raise InputError(f"input folder {p}: no images or videos in it")
    return [Pair(f, None, f.relative_to(p).as_posix(),
                 f.relative_to(p).parts[0] if len(f.relative_to(p).parts) >= 2 else None) for f in files]


# -------------------------------------------------------------------------------- face merging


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


# ---------------------------------------------------------------------------------- evaluator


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
class _Stats:
    faces: int = 0
    distances: list = field(default_factory=list)
    orb: dict = field(default_factory=dict)
    bg_pixels: int = 0
    bg_changed: int = 0
    bg_beyond: float = 0.0
    bg_ref_beyond: float = 0.0
    bg_max: int = 0
    bg_tol: list = field(default_factory=list)
    psnr: list = field(default_factory=list)
    ref_psnr: list = field(default_factory=list)


class ItemEvaluator:
    """Accumulates the measurements of one original/anonymized pair, frame by frame.

    ``detector``: the pipeline's detector (``detect(frame) -> Detections``) or None;
    ``recognizer``: a :class:`~faceanon.evaluation.identity.FaceRecognizer` or None (identity and
    leaks are then reported as not measured). ``out_dir``: where crops are written.
    """

    def __init__(self, pair: Pair, *, detector, recognizer, options: EvalOptions, out_dir: Path,
                 n_frames: int | None = None):
        self.pair, self.detector, self.rec, self.opt = pair, detector, recognizer, options
        self.out_dir = out_dir
        self.slug = _slug(pair.name)
        self.frames: list[dict] = []
        self.leaks: list[Leak] = []
        self.crops: list[dict] = []
        self.label_embeddings: list[np.ndarray] = []
        self.stats = _Stats()
        self.n = 0
        self.orb = perception.make_orb(options.orb_features)
        self.vo_o: perception.VisualOdometry | None = None
        self.vo_a: perception.VisualOdometry | None = None
        # Crops are taken on evenly spaced evaluated frames: about crops_per_item of them per file.
        n_eval = -(-(n_frames or 30 * options.crops_per_item) // max(1, options.every))
        self.crop_every = max(1, -(-n_eval // max(1, options.crops_per_item)))
        self.timings: dict[str, float] = {}
        self.regions_total = 0
        self.process_seconds = 0.0
        self.mode: str | None = None

    # ---------------------------------------------------------------------------- per frame

    def add(self, original: np.ndarray, anonymized: np.ndarray, result=None,
            reference: np.ndarray | None = None) -> None:
        """Measure frame ``self.n``. ``result``: the pipeline's FrameResult (``--run``), giving the
        exact mattes and timings; ``reference``: the codec-reference frame (compare mode)."""
        k = self.n
        self.n += 1
        if original.shape != anonymized.shape:
            raise InputError(f"{self.pair.name}: frame {k} is {original.shape[1]}x{original.shape[0]} in the "
                             f"original but {anonymized.shape[1]}x{anonymized.shape[0]} in the anonymized")
        if result is not None:
            for stage, sec in getattr(result, "timings", {}).items():
                self.timings[stage] = self.timings.get(stage, 0.0) + float(sec)
            self.regions_total += len(getattr(result, "regions", ()))
        if self.opt.vo and self.vo_o is None:
            K = perception.intrinsics(original.shape[1], original.shape[0], self.opt.focal)
            self.vo_o = perception.VisualOdometry(K, self.opt.vo_stride, self.orb)
            self.vo_a = perception.VisualOdometry(K, self.opt.vo_stride, self.orb)
        evaluate_now = k % max(1, self.opt.every) == 0
        need_vo = self.opt.vo and k % self.vo_o.stride == 0
        fo = fa = None
        if evaluate_now or need_vo:
            fo = perception.orb_features(original, self.orb)
            fa = perception.orb_features(anonymized, self.orb)
        if self.opt.vo:
            # add() counts every frame but computes features only on its stride, given here.
            self.vo_o.add(features=fo)
            self.vo_a.add(features=fa)
        if evaluate_now:
            self._measure(k, original, anonymized, result, reference, fo, fa)

    def _detect_all(self, frame: np.ndarray) -> dict[str, Detections]:
        found: dict[str, Detections] = {}
        if self.detector is not None:
            found["pipeline"] = self.detector.detect(frame)
        if self.rec is not None:
            found["dlib_hog"] = self.rec.detect(frame, self.opt.hog_upsample)
        return found

    def _measure(self, k, original, anonymized, result, reference, fo, fa) -> None:
        opt = self.opt
        h, w = original.shape[:2]
        if result is not None:
            found = {"pipeline": result.faces}
            if self.rec is not None:
                found["dlib_hog"] = self.rec.detect(original, opt.hog_upsample)
        else:
            found = self._detect_all(original)
        faces, dropped = merge_faces(found, hog_alone_min_margin=opt.hog_alone_min_margin)
        hog_min = 1.0 / (1.0 + np.exp(-opt.hog_alone_min_margin))
        out_found = self._detect_all(anonymized)

        # Face regions the anonymizer may change.
        if result is not None:
            mask = perception.mask_from_mattes((h, w), result.masks)
        else:
            boxes = np.array([f.extent for f in faces], np.float32).reshape(-1, 4)
            mask = perception.face_mask((h, w), boxes, opt.region_scale)

        rec: dict = {"frame": k, "faces": len(faces),
                     "found_by": {name: len(d) for name, d in found.items()},
                     "hog_alone_dropped": dropped,
                     # HOG boxes counted here as faces only above hog_alone_min_margin (its weak
                     # hits are face-like patterns); the leak check uses them all.
                     "output_faces": {name: int((d.scores >= hog_min).sum()) if name == "dlib_hog" else len(d)
                                      for name, d in out_found.items()}}
        if result is not None:
            rec["regions"] = int(len(result.regions))
            rec["held"] = int(getattr(result, "held", 0))

        # Identity: each original face against the anonymized frame at the same box.
        changed = 0
        for f in faces:
            x1, y1, x2, y2 = geometry.to_int(geometry.clip(f.extent, w, h)[0])
            if x2 > x1 and y2 > y1:
                diff = np.abs(original[y1:y2, x1:x2].astype(np.int16) - anonymized[y1:y2, x1:x2]).mean()
                changed += int(diff > opt.changed_threshold)
        rec["changed"] = changed
        dists: list[float] = []
        if self.rec is not None and faces:
            rboxes = np.array([f.box for f in faces], np.float32)
            e_o = self.rec.embed(original, rboxes)
            e_a = self.rec.embed(anonymized, rboxes)
            dists = [float(np.linalg.norm(a - b)) for a, b in zip(e_o, e_a, strict=True)]
            largest = int(np.argmax(geometry.area(rboxes)))
            self.label_embeddings.append(e_o[largest])
            rec["leaks"] = self._leaks(k, original, anonymized, faces, e_o, out_found)
            for i, f in enumerate(faces):
                if len(self.frames) % self.crop_every == 0 and len(self.crops) < opt.crops_per_item * 4:
                    self._save_crop(k, i, f, original, anonymized, dists[i])
        elif faces and len(self.frames) % self.crop_every == 0 and len(self.crops) < opt.crops_per_item * 4:
            for i, f in enumerate(faces):
                self._save_crop(k, i, f, original, anonymized, None)
        rec["distances"] = [round(d, 4) for d in dists]
        rec["reidentified"] = int(sum(d < opt.reid_threshold for d in dists))
        self.stats.faces += len(faces)
        self.stats.distances.extend(dists)

        # ORB inside / outside.
        orb = perception.orb_compare(original, anonymized, mask, features=(fo, fa))
        for region in ("inside", "outside", "outside_far"):
            acc = self.stats.orb.setdefault(region, {"keypoints_original": 0, "keypoints_anonymized": 0,
                                                     "matched": 0, "hamming_sum": 0.0})
            r = orb[region]
            acc["keypoints_original"] += r["keypoints_original"]
            acc["keypoints_anonymized"] += r["keypoints_anonymized"]
            acc["matched"] += r["matched"]
            acc["hamming_sum"] += (r["mean_hamming"] or 0.0) * r["matched"]
        rec["orb"] = {r: orb[r]["matched_fraction"] for r in ("inside", "outside", "outside_far")}

        # Pixels outside the face regions.
        px = perception.pixel_change(original, anonymized, ~mask, tolerance=opt.noise_tolerance,
                                     reference=reference)
        s = self.stats
        s.bg_pixels += px["pixels"]
        s.bg_changed += int(round(px["changed_fraction"] * px["pixels"]))
        s.bg_beyond += px["beyond_noise_fraction"] * px["pixels"]
        s.bg_ref_beyond += px.get("reference_beyond_noise_fraction", 0.0) * px["pixels"]
        s.bg_max = max(s.bg_max, px["max_abs_diff"])
        s.bg_tol.append(px["tolerance"])
        if px["psnr"] is not None:
            s.psnr.append(px["psnr"])
        if px.get("reference_psnr") is not None:
            s.ref_psnr.append(px["reference_psnr"])
        rec["background"] = {"changed_fraction": px["changed_fraction"], "max_abs_diff": px["max_abs_diff"],
                             "beyond_noise_fraction": px["beyond_noise_fraction"]}
        self.frames.append(rec)

    def _leaks(self, k, original, anonymized, faces: list[Face], e_o, out_found) -> int:
        """Record the leaks of frame ``k``; returns how many original faces leaked."""
        opt = self.opt
        extents = np.array([f.extent for f in faces], np.float32)
        per_face: dict[int, Leak] = {}
        for name, dets in out_found.items():
            if len(dets) == 0:
                continue
            ov = overlap(dets.boxes, extents)
            rboxes = np.array([b if name == "dlib_hog" else to_dlib_box(b) for b in dets.boxes], np.float32)
            e_out = self.rec.embed(anonymized, rboxes)
            for j in range(len(dets)):
                for i in np.nonzero(ov[j] >= opt.leak_overlap)[0]:
                    d = float(np.linalg.norm(e_out[j] - e_o[i]))
                    if d >= opt.reid_threshold:
                        continue
                    lk = per_face.get(int(i))
                    if lk is None:
                        per_face[int(i)] = Leak(self.pair.name, k, int(i), [name],
                                                [round(float(v), 1) for v in dets.boxes[j]], round(d, 4))
                    else:
                        if name not in lk.detectors:
                            lk.detectors.append(name)
                        if d < lk.distance:
                            lk.distance = round(d, 4)
        for i, lk in sorted(per_face.items()):
            img = plots.side_by_side(
                [plots.crop_with_margin(original, faces[i].extent), plots.crop_with_margin(anonymized, lk.box)],
                ["original", "anonymized"], caption=f"LEAK frame {k} d={lk.distance:.3f}")
            rel = Path("leaks") / f"{self.slug}_f{k:06d}_{i}.png"
            _write_png(self.out_dir / rel, img)
            lk.crop = rel.as_posix()
            self.leaks.append(lk)
        return len(per_face)

    def _save_crop(self, k, i, face: Face, original, anonymized, d) -> None:
        cap = f"frame {k}" + ("" if d is None else f"  d={d:.3f}")
        img = plots.side_by_side([plots.crop_with_margin(original, face.extent),
                                  plots.crop_with_margin(anonymized, face.extent)],
                                 ["original", "anonymized"], caption=cap)
        rel = Path("crops") / f"{self.slug}_f{k:06d}_{i}.png"
        _write_png(self.out_dir / rel, img)
        self.crops.append({"frame": k, "face": i, "distance": d, "png": rel.as_posix()})

    # ------------------------------------------------------------------------------- summary

    def summary(self) -> dict:
        s, opt = self.stats, self.opt
        orb = {}
        for region, acc in s.orb.items():
            n = acc["keypoints_original"]
            orb[region] = {"keypoints_original": n, "keypoints_anonymized": acc["keypoints_anonymized"],
                           "matched": acc["matched"], "matched_fraction": acc["matched"] / n if n else None,
                           "mean_hamming": acc["hamming_sum"] / acc["matched"] if acc["matched"] else None}
        bg = None
        if s.bg_pixels:
            beyond = s.bg_beyond / s.bg_pixels
            ref_beyond = s.bg_ref_beyond / s.bg_pixels
            exact = s.bg_changed / s.bg_pixels
            has_ref = bool(s.ref_psnr) or any(t > opt.noise_tolerance for t in s.bg_tol)
            if s.bg_changed == 0:
                verdict = "identical"
            elif beyond <= max(2.0 * ref_beyond, 1e-4) and (has_ref or opt.noise_tolerance > 0):
                verdict = "within codec noise"
            else:
                verdict = "changed"
            bg = {"pixels": s.bg_pixels, "changed_fraction": exact, "max_abs_diff": s.bg_max,
                  "beyond_noise_fraction": beyond,
                  "reference_beyond_noise_fraction": ref_beyond if has_ref else None,
                  "tolerance_mean": float(np.mean(s.bg_tol)) if s.bg_tol else 0.0,
                  "psnr_mean": float(np.mean(s.psnr)) if s.psnr else None,
                  "reference_psnr_mean": float(np.mean(s.ref_psnr)) if s.ref_psnr else None,
                  "verdict": verdict}
        vo = None
        if self.opt.vo and self.vo_o is not None and len(self.vo_o.trajectory.steps) >= 2:
            vo = perception.compare_trajectories(self.vo_o.trajectory, self.vo_a.trajectory)
            vo["positions_original"] = np.round(self.vo_o.trajectory.positions(), 4).tolist()
            vo["positions_anonymized"] = np.round(self.vo_a.trajectory.positions(), 4).tolist()
        measured = self.rec is not None
        out = {
            "name": self.pair.name,
            "original": str(self.pair.original),
            "anonymized": None if self.pair.anonymized is None else str(self.pair.anonymized),
            "label": self.pair.label,
            "mode": self.mode,
            "frames": self.n,
            "frames_evaluated": len(self.frames),
            "faces": s.faces,
            "identity": {
                "measured": measured,
                "original_vs_anonymized": identity.summarize(s.distances),
                "reid_rate": identity.reid_rate(s.distances, opt.reid_threshold),
            },
            "leaks": len(self.leaks) if measured else None,
            "orb": orb,
            "background": bg,
            "vo": vo,
            "crops": self.crops,
            "per_frame": self.frames,
        }
        if self.timings or self.process_seconds:
            out["speed"] = self._speed()
        return out

    def _speed(self) -> dict:
        n = max(self.n, 1)
        stages = {k: 1000.0 * v / n for k, v in self.timings.items()}
        return {
            "frames": self.n,
            "seconds": self.process_seconds,
            "fps": self.n / self.process_seconds if self.process_seconds > 0 else None,
            "ms_per_frame": {"total": 1000.0 * self.process_seconds / n, **stages},
            "regions": self.regions_total,
            "replace_ms_per_face": (1000.0 * self.timings.get("replace", 0.0) / self.regions_total)
            if self.regions_total else None,
            "stage_seconds": dict(self.timings),
        }


def _write_png(path: Path, rgb: np.ndarray) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    if not cv2.imwrite(str(path), cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR)):
        from faceanon.errors import OutputError

        raise OutputError(f"cannot write {path}")


# ------------------------------------------------------------------------------- the two runs


ProgressFn = Callable[[str, int, int | None], None]


def _is_lossy(path: Path) -> bool:
    return path.suffix.lower() not in LOSSLESS_EXTS


def _codec_reference(pair: Pair, opt: EvalOptions, tmp: Path) -> Path | None:
    """The original encoded like the anonymized file (same extension, crf) into ``tmp``."""
    from faceanon.media import open_sink, open_source

    want = opt.codec_reference == "on" or (opt.codec_reference == "auto" and _is_lossy(pair.anonymized))
    if not want:
        return None
    target = tmp / ("reference" + pair.anonymized.suffix.lower())
    with open_source(pair.original) as src:
        with open_sink(target, src.info, crf=opt.crf) as sink:
            for i, frame in enumerate(src):
                if opt.max_frames is not None and i >= opt.max_frames:
                    break
                sink.write(frame)
    return target


def evaluate_pairs(pairs: list[Pair], *, detector, recognizer, options: EvalOptions, out_dir: Path,
                   progress: ProgressFn | None = None) -> list[ItemEvaluator]:
    """Evaluate each pair of files (see module doc); returns one finished evaluator per pair
    (``.summary()``; :func:`build_report` turns them into the report)."""
    from faceanon.media import open_source

    items = []
    for pair in pairs:
        with tempfile.TemporaryDirectory(prefix="faceanon-eval-") as tmp:
            ref_path = _codec_reference(pair, options, Path(tmp))
            with open_source(pair.original) as so, open_source(pair.anonymized) as sa:
                no, na = so.info.n_frames, sa.info.n_frames
                if no is not None and na is not None and no != na:
                    raise InputError(f"{pair.name}: the original has {no} frames but the anonymized "
                                     f"{pair.anonymized} has {na}")
                if (so.info.width, so.info.height) != (sa.info.width, sa.info.height):
                    raise InputError(f"{pair.name}: the original is {so.info.width}x{so.info.height} but the "
                                     f"anonymized is {sa.info.width}x{sa.info.height}")
                ev = ItemEvaluator(pair, detector=detector, recognizer=recognizer, options=options,
                                   out_dir=out_dir, n_frames=_limit(no, options))
                sr = open_source(ref_path) if ref_path is not None else None
                try:
                    it_o, it_a = iter(so), iter(sa)
                    it_r = iter(sr) if sr is not None else None
                    total = _limit(no, options)
                    while options.max_frames is None or ev.n < options.max_frames:
                        fo = next(it_o, None)
                        fa = next(it_a, None)
                        if fo is None and fa is None:
                            break
                        if fo is None or fa is None:
                            longer, shorter = ("anonymized", "original") if fo is None else ("original", "anonymized")
                            raise InputError(f"{pair.name}: the {shorter} ends after {ev.n} frames but the "
                                             f"{longer} has more")
                        fr = next(it_r, None) if it_r is not None else None
                        ev.add(fo, fa, reference=fr)
                        if progress:
                            progress(pair.name, ev.n, total)
                finally:
                    if sr is not None:
                        sr.close()
            items.append(ev)
    return items


def _limit(n: int | None, opt: EvalOptions) -> int | None:
    if opt.max_frames is None:
        return n
    return opt.max_frames if n is None else min(n, opt.max_frames)


def evaluate_run(pairs: list[Pair], anonymizer, *, recognizer, options: EvalOptions, out_dir: Path,
                 output_for: Callable[[Pair], Path | None] | None = None,
                 progress: ProgressFn | None = None) -> list[ItemEvaluator]:
    """Anonymize each input with ``anonymizer`` and evaluate the returned frames (lossless).

    The leak check's pipeline detector is the anonymizer's own (``anonymizer.detector``).
    ``output_for(pair)``: where to also write the anonymized file (None = not written).
    """
    from faceanon.media import open_sink, open_source

    items = []
    for pair in pairs:
        with open_source(pair.original) as src:
            anonymizer.reset()
            n_total = _limit(src.info.n_frames, options)
            ev = ItemEvaluator(pair, detector=anonymizer.detector, recognizer=recognizer, options=options,
                               out_dir=out_dir, n_frames=n_total)
            target = output_for(pair) if output_for else None
            sink = open_sink(target, src.info, audio_from=None, crf=options.crf) if target else None
            try:
                for frame in src:
                    if options.max_frames is not None and ev.n >= options.max_frames:
                        break
                    t = time.perf_counter()
                    res = anonymizer.process(frame)
                    ev.process_seconds += time.perf_counter() - t
                    if sink is not None:
                        sink.write(res.frame)
                    ev.add(frame, res.frame, result=res)
                    if progress:
                        progress(pair.name, ev.n, n_total)
                if sink is not None:
                    sink.close()
                    pair.anonymized = sink.path
            except BaseException:
                if sink is not None:
                    sink.abort()
                raise
            ev.mode = getattr(anonymizer, "mode", None)
            items.append(ev)
    return items


# ------------------------------------------------------------------------------------ report


def build_report(evaluators: list[ItemEvaluator], options: EvalOptions, *, meta: dict | None = None,
                 criterion_per_item: int = 5) -> dict:
    """The whole report (JSON-ready dict) from finished evaluators.

    ``identity`` is the paper's Table 1 in form: ``criterion`` (mean distance same person /
    different people, from the data when the inputs are one folder per person: up to
    ``criterion_per_item`` evenly spaced largest-face embeddings per file), ``original_vs_anonymized``
    over every original face, per identity group, and the re-identification rate.
    """
    items = [ev.summary() for ev in evaluators]
    measured = any(ev.rec is not None for ev in evaluators)
    dists = [d for ev in evaluators for d in ev.stats.distances]
    labels, embs = [], []
    for ev in evaluators:
        e = ev.label_embeddings
        if ev.pair.label is None or not e:
            continue
        idx = np.unique(np.linspace(0, len(e) - 1, min(criterion_per_item, len(e))).round().astype(int))
        for i in idx:
            labels.append(ev.pair.label)
            embs.append(e[i])
    if len(embs) >= 2:
        crit = identity.criterion(np.asarray(embs), labels)
        crit["identities"] = sorted(set(labels))
        crit["faces"] = len(embs)
    else:
        crit = {"same_person": identity.summarize([]), "different_people": identity.summarize([]),
                "identities": None, "faces": len(embs),
                "note": "identities unknown: put the originals in one folder per person"}
    groups: dict[str, list[float]] = {}
    for ev in evaluators:
        groups.setdefault(ev.pair.label or "(all)", []).extend(ev.stats.distances)
    ident = {
        "measured": measured,
        "criterion": crit,
        "original_vs_anonymized": identity.summarize(dists),
        "per_group": {g: identity.summarize(v) for g, v in sorted(groups.items())},
        "reid_rate": identity.reid_rate(dists, options.reid_threshold),
        "reid_threshold": options.reid_threshold,
    }
    leaks = [asdict(lk) for ev in evaluators for lk in ev.leaks]
    orb: dict = {}
    for it in items:
        for region, r in it["orb"].items():
            acc = orb.setdefault(region, {"keypoints_original": 0, "keypoints_anonymized": 0, "matched": 0})
            for key in acc:
                acc[key] += r[key]
    for acc in orb.values():
        n = acc["keypoints_original"]
        acc["matched_fraction"] = acc["matched"] / n if n else None
    bgs = [it["background"] for it in items if it["background"]]
    background = None
    if bgs:
        pix = sum(b["pixels"] for b in bgs)
        verdicts = {b["verdict"] for b in bgs}
        background = {
            "pixels": pix,
            "changed_fraction": sum(b["changed_fraction"] * b["pixels"] for b in bgs) / pix,
            "beyond_noise_fraction": sum(b["beyond_noise_fraction"] * b["pixels"] for b in bgs) / pix,
            "max_abs_diff": max(b["max_abs_diff"] for b in bgs),
            "verdict": "changed" if "changed" in verdicts else
                       ("within codec noise" if "within codec noise" in verdicts else "identical"),
            "items_changed": [it["name"] for it in items
                              if it["background"] and it["background"]["verdict"] == "changed"],
        }
    vos = [it["vo"] for it in items if it["vo"] and it["vo"]["compared"]]
    vo = None
    if vos:
        def mean_of(key, stat):
            v = [x[key][stat] for x in vos if x[key][stat] is not None]
            return float(np.mean(v)) if v else None

        vo = {"videos": len(vos), "steps_compared": sum(x["compared"] for x in vos),
              "rotation_error_deg_mean": mean_of("rotation_error_deg", "mean"),
              "rotation_error_deg_max": max((x["rotation_error_deg"]["max"] or 0.0) for x in vos),
              "translation_error_deg_mean": mean_of("translation_error_deg", "mean"),
              "translation_error_deg_median": mean_of("translation_error_deg", "median"),
              "steps_degenerate": sum(x.get("degenerate", 0) for x in vos),
              "lost_original": sum(x["lost_original"] for x in vos),
              "lost_anonymized": sum(x["lost_anonymized"] for x in vos)}
    speeds = [it["speed"] for it in items if it.get("speed")]
    speed = None
    if speeds:
        frames = sum(s["frames"] for s in speeds)
        secs = sum(s["seconds"] for s in speeds)
        regions = sum(s["regions"] for s in speeds)
        stage: dict[str, float] = {}
        for s in speeds:
            for k, v in s["stage_seconds"].items():
                stage[k] = stage.get(k, 0.0) + v
        speed = {"frames": frames, "seconds": secs, "fps": frames / secs if secs > 0 else None,
                 "ms_per_frame": {"total": 1000 * secs / max(frames, 1),
                                  **{k: 1000 * v / max(frames, 1) for k, v in stage.items()}},
                 "regions": regions,
                 "replace_ms_per_face": 1000 * stage.get("replace", 0.0) / regions if regions else None}
    return {
        "format": "faceanon.eval/1",
        **(meta or {}),
        "options": asdict(options),
        "definitions": DEFINITIONS,
        "summary": {
            "items": len(items),
            "frames": sum(it["frames"] for it in items),
            "frames_evaluated": sum(it["frames_evaluated"] for it in items),
            "faces": sum(it["faces"] for it in items),
            "leaks": len(leaks) if measured else None,
            "reid_rate": ident["reid_rate"],
            "mean_distance": ident["original_vs_anonymized"]["mean"],
            "orb_outside_matched": (orb.get("outside") or {}).get("matched_fraction"),
            "orb_inside_matched": (orb.get("inside") or {}).get("matched_fraction"),
            "orb_outside_far_matched": (orb.get("outside_far") or {}).get("matched_fraction"),
            "background": None if background is None else background["verdict"],
        },
        "identity": ident,
        "leaks": leaks,
        "orb": orb,
        "background": background,
        "vo": vo,
        "speed": speed,
        "items": items,
    }
