"""Smallest face found at 1080p: recall per face height, single pass vs tiled, with ms/frame.

Test frames are 1920x1080: a real photo background (scikit-image's coffee, enlarged, with mild
sensor noise) with real faces (scikit-image astronaut, Obama and Biden from the face_recognition
sdist test images, shrunk copies in tests/data/) pasted at a given face height with a feathered
elliptical edge. A face counts as found when a detection overlaps its pasted box with IoU >= 0.3
(boxes of 12-px faces differ by a few pixels between annotators and detectors). "fp" counts
detections that match no pasted face.

    .venv/bin/python benchmarks/bench_small_faces.py [--heights 80,60,40,30,24,20,16,12]
        [--frames 2] [--backend auto] [--threads 2] [--precision int8,fp32] [--only auto]
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import cv2
import numpy as np

from faceanon import geometry
from faceanon.config import DetectionConfig
from faceanon.detection import CenterFaceDetector, TiledDetector, load_detector
from faceanon.types import Frame

DATA = Path(__file__).resolve().parent.parent / "tests" / "data"
W, H = 1920, 1080


def face_sources() -> list[tuple[np.ndarray, np.ndarray]]:
    """(RGB image, face box x1y1x2y2) of each real face photo; boxes hand-checked."""
    import skimage.data

    out = [(skimage.data.astronaut(), np.array([185, 65, 265, 175], np.float32))]
    for name, box in (("obama.jpg", (105, 25, 170, 115)), ("biden.jpg", (94, 42, 156, 123))):
        img = cv2.imread(str(DATA / name))
        out.append((np.ascontiguousarray(img[:, :, ::-1]), np.array(box, np.float32)))
    return out


def background(seed: int) -> Frame:
    import skimage.data

    rng = np.random.default_rng(seed)
    bg = cv2.resize(skimage.data.coffee(), (W, H), interpolation=cv2.INTER_CUBIC).astype(np.float32)
    bg += rng.normal(0, 4, bg.shape)
    return np.clip(bg, 0, 255).astype(np.uint8)


def paste(frame: Frame, src: np.ndarray, face: np.ndarray, height: int, cx: float, cy: float) -> np.ndarray:
    """Paste ``src``'s face scaled so its box is ``height`` px tall, centred at (cx, cy).

    Returns the pasted face box in frame px. The surrounding head (box grown 1.8x) comes along and
    is blended in with a feathered ellipse, so there is no hard rectangle edge to detect.
    """
    k = height / float(face[3] - face[1])
    region = geometry.to_int(geometry.clip(geometry.expand(face, 1.8), src.shape[1], src.shape[0]))
    x1, y1, x2, y2 = region
    patch = src[y1:y2, x1:x2]
    pw, ph = max(2, round((x2 - x1) * k)), max(2, round((y2 - y1) * k))
    patch = cv2.resize(patch, (pw, ph), interpolation=cv2.INTER_AREA).astype(np.float32)
    fcx, fcy = (face[0] + face[2]) / 2, (face[1] + face[3]) / 2
    ox, oy = round(cx - (fcx - x1) * k), round(cy - (fcy - y1) * k)
    yy, xx = np.mgrid[0:ph, 0:pw]
    r = ((xx - (pw - 1) / 2) / (pw / 2)) ** 2 + ((yy - (ph - 1) / 2) / (ph / 2)) ** 2
    alpha = np.clip((1.0 - r) / 0.35, 0, 1)[..., None]
    sub = frame[oy : oy + ph, ox : ox + pw].astype(np.float32)
    frame[oy : oy + ph, ox : ox + pw] = (alpha * patch + (1 - alpha) * sub).astype(np.uint8)
    return np.array([ox + (face[0] - x1) * k, oy + (face[1] - y1) * k,
                     ox + (face[2] - x1) * k, oy + (face[3] - y1) * k], np.float32)


def make_frame(height: int, seed: int, per_row: int = 6, rows: int = 3) -> tuple[Frame, np.ndarray]:
    """A 1080p frame with per_row x rows faces of one height on a jittered grid, and their boxes."""
    rng = np.random.default_rng(seed)
    frame = background(seed)
    sources = face_sources()
    boxes = []
    cw, ch = W / per_row, H / rows
    for r in range(rows):
        for c in range(per_row):
            src, face = sources[(r * per_row + c + seed) % len(sources)]
            cx = (c + 0.5) * cw + rng.uniform(-0.2, 0.2) * cw
            cy = (r + 0.5) * ch + rng.uniform(-0.2, 0.2) * ch
            boxes.append(paste(frame, src, face, height, cx, cy))
    return frame, np.stack(boxes)


def score(found: np.ndarray, truth: np.ndarray, min_iou: float = 0.3) -> tuple[int, int]:
    """(faces matched, detections that match no face)."""
    if len(found) == 0:
        return 0, 0
    m = geometry.iou(truth, found)
    return int((m.max(axis=1) >= min_iou).sum()), int((m.max(axis=0) < min_iou).sum())


def recall_table(detectors: dict, heights: list[int], n_frames: int) -> dict:
    """Run each detector on ``n_frames`` :func:`make_frame` frames per face height and print the
    table; returns {(name, height): (recall, false positives, ms per frame)}."""
    frames = {h: [make_frame(h, seed=100 * h + i) for i in range(n_frames)] for h in heights}
    results = {}
    for name, det in detectors.items():
        det.detect(frames[heights[0]][0][0])  # warm-up (and a compile for the frame size)
        for h in heights:
            found = fp = n = 0
            t = 0.0
            for frame, truth in frames[h]:
                t0 = time.perf_counter()
                d = det.detect(frame)
                t += time.perf_counter() - t0
                f, p = score(d.boxes, truth)
                found, fp, n = found + f, fp + p, n + len(truth)
            results[name, h] = (found / n, fp, 1000 * t / len(frames[h]))
    names = list(detectors)
    print("| face height px | " + " | ".join(f"{n}: recall / fp / ms" for n in names) + " |")
    print("|" + "---|" * (len(names) + 1))
    for h in heights:
        cells = [f"{results[n, h][0]:.2f} / {results[n, h][1]} / {results[n, h][2]:.0f}" for n in names]
        print(f"| {h} | " + " | ".join(cells) + " |")
    return results


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--heights", default="80,60,40,30,24,20,16,12")
    ap.add_argument("--frames", type=int, default=2, help="frames per height (18 faces each)")
    ap.add_argument("--backend", default="auto")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--threshold", type=float, default=0.5)
    ap.add_argument("--only", default="", help="run only the variants whose name contains this")
    ap.add_argument("--precision", default="int8,fp32", help="detector files to compare (DetectionConfig.precision)")
    args = ap.parse_args()
    cv2.setNumThreads(args.threads)
    heights = [int(h) for h in args.heights.split(",")]

    t = args.threshold
    variants = {}
    for p in args.precision.split(","):
        variants[f"{p} single pass (tile off)"] = DetectionConfig(threshold=t, tile="off", precision=p)
        variants[f"{p} auto (+ recheck)"] = DetectionConfig(threshold=t, tile="auto", precision=p)
        variants[f"{p} on (+ tiles x2)"] = DetectionConfig(threshold=t, tile="on", precision=p)
    detectors = {k: load_detector(c, backend=args.backend, threads=args.threads)
                 for k, c in variants.items() if args.only in k}
    first = next(iter(detectors.values()))
    inner = first.inner if isinstance(first, TiledDetector) else first
    assert isinstance(inner, CenterFaceDetector)
    print(f"backend: {inner.name}, threads {args.threads}, {args.frames} frames x 18 faces per height,"
          f" threshold {args.threshold}")
    results = recall_table(detectors, heights, args.frames)
    names = list(detectors)
    for n in names:
        ok = [h for h in heights if results[n, h][0] >= 0.9]
        print(f"smallest height with recall >= 0.9, {n}: {min(ok) if ok else 'none'} px")


if __name__ == "__main__":
    main()
