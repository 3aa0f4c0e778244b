"""The data engine behind ``faceanon data synth``: DCGAN identity -> FaceMesh -> part map.

Sample ``i`` of seed ``s`` uses latent ``z = N(0, 1)`` drawn from ``numpy.random.default_rng([s,
i])``, so a dataset is reproducible and resumable and disjoint from any other seed's. Samples
FaceMesh does not trust are dropped (face presence below ``min_score``, or a face oval that is too
small, too large or off centre); their indices are counted, not written.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass

import cv2
import numpy as np

from faceanon import registry
from faceanon.datagen import dcgan, parts
from faceanon.datagen.dataset import PartDatasetWriter
from faceanon.datagen.mediapipe_models import FaceMesh, SelfieSegmenter

KEYPOINTS = {"right_eye": parts.RIGHT_EYE, "left_eye": parts.LEFT_EYE, "nose": (4,), "mouth_right": (61,),
             "mouth_left": (291,)}


@dataclass
class SynthStats:
    written: int = 0
    dropped: int = 0
    skipped: int = 0  # already present (resumed run)
    seconds: float = 0.0

    @property
    def per_second(self) -> float:
        return (self.written + self.dropped) / self.seconds if self.seconds > 0 else 0.0


class Labeller:
    """FaceMesh + selfie segmentation + rasterization for one RGB face image."""

    def __init__(self, threads: int = 1, find_links: str | None = None) -> None:
        self.mesh = FaceMesh(registry.fetch("face_landmark", find_links), threads=threads)
        self.seg = SelfieSegmenter(registry.fetch("selfie_segmentation", find_links), threads=threads)

    def __call__(self, image: np.ndarray, size: int | None = None) -> tuple[np.ndarray, np.ndarray, float]:
        """image (H, W, 3) uint8 RGB, square -> (image at size, part map (size, size) uint8,
        landmarks (468, 3) in output pixels, FaceMesh presence score in [0, 1])."""
        size = size or image.shape[0]
        if image.shape[0] != size:
            image = cv2.resize(image, (size, size), interpolation=cv2.INTER_CUBIC if size > image.shape[0]
                               else cv2.INTER_AREA)
        lm, score = self.mesh(image)
        person = self.seg(image)
        return image, parts.part_map(image, lm, person), lm, score


def trusted(lm: np.ndarray, score: float, size: int, min_score: float) -> bool:
    """The quality filter: presence score and a plausible, centred face oval."""
    if score < min_score:
        return False
    oval = lm[list(parts.FACE_OVAL), :2] / size
    w, h = oval.max(0) - oval.min(0)
    cx, cy = oval.mean(0)
    return 0.4 <= w <= 1.15 and 0.5 <= h <= 1.3 and 0.25 <= cx <= 0.75 and 0.25 <= cy <= 0.8


def to_uint8(x) -> np.ndarray:
    """(N, 3, H, W) float in [-1, 1] tensor -> (N, H, W, 3) uint8 RGB."""
    return ((x.permute(0, 2, 3, 1).numpy() + 1.0) * 127.5).round().clip(0, 255).astype(np.uint8)


def synthesize(out: str, n: int, seed: int = 0, size: int = 64, batch: int = 64, min_score: float = 0.9,
               threads: int = 1, find_links: str | None = None, command: str = "",
               progress: Callable[[int], None] | None = None) -> tuple[dict, SynthStats]:
    """Write ``n`` trusted samples into ``out`` (resuming an unfinished run). Returns (dataset.json, stats).

    Indices are tried in order 0, 1, 2, ...; ``progress(k)`` is called with the number of samples
    newly written after each batch.
    """
    import torch

    if size not in (64, 128):
        raise ValueError("size must be 64 or 128")
    torch.set_num_threads(max(1, threads))
    G = dcgan.load_dcgan(registry.fetch("dcgan", find_links))
    label = Labeller(threads=threads, find_links=find_links)
    a = registry.ASSETS
    source = (f"DCGAN {a['dcgan'].package}=={a['dcgan'].version} (DigiFace-1M, research use) + MediaPipe "
              f"FaceMesh/selfie segmentation {a['face_landmark'].package}=={a['face_landmark'].version}")
    writer = PartDatasetWriter(out, size, source=source, command=command, seed=seed, min_score=min_score,
                               nz=G.nz, ngf=G.ngf)
    stats = SynthStats()
    have = set(writer.ids)
    stats.skipped = len(have)
    t0 = time.perf_counter()
    i = 0
    # indices are scanned in order, so every index below `scanned` is either kept or was dropped
    scanned = max((int(sid.rsplit("_", 1)[1]) + 1 for sid in have), default=0)
    with writer:
        while len(writer.ids) < n:
            idx = list(range(i, i + batch))
            i += batch
            todo = [j for j in idx if _sid(seed, j) not in have]
            if not todo:
                continue
            with torch.no_grad():
                imgs = to_uint8(G(dcgan.latents(seed, todo, G.nz)))
            before = len(writer.ids)
            for j, img in zip(todo, imgs, strict=True):
                if len(writer.ids) >= n:
                    break
                scanned = max(scanned, j + 1)
                img, pmap, lm, score = label(img, size)
                if not trusted(lm, score, size, min_score):
                    stats.dropped += 1
                    continue
                kp = {k: [round(float(v), 2) for v in lm[list(ids), :2].mean(0)] for k, ids in KEYPOINTS.items()}
                writer.write(_sid(seed, j), img, pmap, seed=seed, index=j, score=round(score, 4), keypoints=kp)
                stats.written += 1
            if progress:
                progress(len(writer.ids) - before)
        stats.seconds = time.perf_counter() - t0
        n_kept = len(writer.ids)
        head = writer.close(indices_scanned=scanned, dropped=scanned - n_kept,
                            kept_share=round(n_kept / scanned, 4) if scanned else None)
    return head, stats


def _sid(seed: int, index: int) -> str:
    return f"s{seed}_{index:07d}"
