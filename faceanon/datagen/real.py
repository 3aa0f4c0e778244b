"""The data engine behind ``faceanon data real``: real (and photoreal synthetic) photos -> the
pipeline's own face crops -> FaceMesh part maps.

Each photo is run through the pipeline's detector and repeated tight detection (blur mode, no
tracking); every face at least ``min_face`` px tall is cut exactly as the pipeline cuts it
(:func:`faceanon.compositing.face_region`, square, ``mask_scale``), resized to S, and labelled by
FaceMesh + selfie segmentation. So G and G^s are trained on the crops they will see. The detected
box in crop pixels is kept in ``meta.jsonl`` (``box``): the synthesis mask is built from it.

Sources are registry collections (:data:`faceanon.registry.COLLECTIONS`), fetched at run time and
never committed. ``split`` chooses the CelebA photos by number: ``train`` is 000001-000899,
``heldout`` 000900-000999 (never trained or tuned on); openpeople's portraits (invented people)
are training data only.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from pathlib import Path

import cv2
import numpy as np

from faceanon import compositing, registry
from faceanon.datagen.dataset import PartDatasetWriter
from faceanon.datagen.synth import KEYPOINTS, Labeller, SynthStats, trusted

SPLITS = ("train", "heldout")
HELDOUT_FROM = 900  # CelebA photo numbers >= this are held out


def photos(split: str, find_links: str | None = None) -> list[tuple[str, Path]]:
    """(sample-id prefix, path) of the photos of ``split``, in a fixed order."""
    if split not in SPLITS:
        raise ValueError(f"split must be one of {SPLITS}")
    out = []
    celeba = registry.fetch_collection("celeba_999", find_links)
    for p in sorted(celeba.glob("*.jpg")):
        if (int(p.stem) >= HELDOUT_FROM) == (split == "heldout"):
            out.append((f"celeba_{p.stem}", p))
    if split == "train":
        people = registry.fetch_collection("openpeople", find_links)
        for p in sorted(people.glob("P*/assets/*.jpg")):
            out.append((f"openpeople_{p.parent.parent.name}_{p.stem}", p))
    return out


def crop_sample(frame: np.ndarray, box: np.ndarray, size: int, mask_scale: float) -> tuple[np.ndarray, list[float]]:
    """The pipeline's crop of one face at S = ``size`` and the face box in crop pixels."""
    region = compositing.face_region(box, mask_scale)
    crop = compositing.cut(frame, region)
    f = size / (region[2] - region[0])
    interp = cv2.INTER_AREA if crop.shape[0] > size else cv2.INTER_CUBIC
    crop = cv2.resize(crop, (size, size), interpolation=interp)
    b = [round(float((box[k] - region[k % 2]) * f), 2) for k in range(4)]
    return crop, b


def build(out: str, split: str, size: int = 128, min_face: int = 64, mask_scale: float = 1.3,
          min_score: float = 0.9, max_side: int = 1280, threads: int = 1, find_links: str | None = None,
          command: str = "", progress: Callable[[int], None] | None = None) -> tuple[dict, SynthStats]:
    """Write the labelled face crops of ``split`` into ``out`` (resuming an unfinished run)."""
    from faceanon.pipeline import load_anonymizer

    items = photos(split, find_links)
    finder = load_anonymizer("blur", tracking=False, device="cpu")
    label = Labeller(threads=threads, find_links=find_links)
    c, p = registry.COLLECTIONS["celeba_999"], registry.COLLECTIONS["openpeople"]
    source = (f"{c.package}=={c.version} CelebA photos ({c.licence})"
              + (f" + {p.package}=={p.version} ({p.licence})" if split == "train" else "")
              + "; MediaPipe FaceMesh/selfie segmentation labels")
    writer = PartDatasetWriter(out, size, source=source, command=command, split=split, mask_scale=mask_scale,
                               min_face=min_face, min_score=min_score)
    have = set(writer.ids)
    stats = SynthStats(skipped=len(have))
    t0 = time.perf_counter()
    with writer:
        for prefix, path in items:
            if any(i.startswith(prefix + "_f") for i in have):
                continue
            img = cv2.imread(str(path), cv2.IMREAD_COLOR)
            if img is None:
                stats.dropped += 1
                continue
            frame = cv2.cvtColor(img, cv2.COLOR_BGR2RGB)
            scale = min(1.0, max_side / max(frame.shape[:2]))
            if scale < 1.0:
                frame = cv2.resize(frame, None, fx=scale, fy=scale, interpolation=cv2.INTER_AREA)
            faces = finder.process(frame).faces
            before = len(writer.ids)
            for k, (box, score) in enumerate(zip(faces.boxes, faces.scores)):
                if box[3] - box[1] < min_face:
                    continue
                crop, b = crop_sample(frame, box, size, mask_scale)
                crop, pmap, lm, fm_score = label(crop, size)
                if not trusted(lm, fm_score, size, min_score):
                    stats.dropped += 1
                    continue
                kp = {n: [round(float(v), 2) for v in lm[list(ids), :2].mean(0)] for n, ids in KEYPOINTS.items()}
                writer.write(f"{prefix}_f{k}", crop, pmap, photo=path.name, box=b, det_score=round(float(score), 4),
                             score=round(fm_score, 4), keypoints=kp, face_px=round(float(box[3] - box[1]), 1))
                stats.written += 1
            if progress:
                progress(len(writer.ids) - before)
        stats.seconds = time.perf_counter() - t0
        head = writer.close(photos=len(items))
    return head, stats
