"""Synthesized faces from 64 px to full-frame: does the new face carry the frame's own grain and
sharpness at every size, or does it look pasted (too smooth, or blotchy)?

    python benchmarks/bench_face_sizes.py [--heights 64,128,256,400,640] [--people 10] [--save DIR]

Photos: openpeople==0.1.2's studio portraits and selfies (2048², sharp, MIT; fetched at run time,
as the data engine does) and scikit-image's astronaut. Each is scaled so its detected face box is H
px tall and placed in a 1920×1080 grey frame, then anonymized by the default pipeline (no tracking).
Inside the pasted matte (alpha ≥ 0.99) each output is compared with the original there:

- noise: the robust fine-grain level (median absolute σ = 1 px high-pass / 0.6745, as
  ``compositing.match_grain`` reads it), output ÷ original; 1 = the frame's own grain;
- blotch: the standard deviation of the 1–3 px band (grey blurred at σ = 1 minus σ = 3), output ÷
  original; above 1 the face is grainier or blotchier than the photo it replaces;
- detail: variance of the Laplacian, output ÷ original (as ``bench_natural.py``'s detail);
- ms: the whole frame's anonymization (detection included), median over the photos.

Each cell is the mean over the photos (and the smallest/largest over them for blotch). The
openpeople people are in the natural recipe's training set: this measures compositing (grain,
sharpness), not how well G^s draws a stranger (``bench_natural.py`` does that, held out).
``--save DIR`` writes each height's original | output face crops at 100 % zoom.
"""

from __future__ import annotations

import argparse
import statistics
import time
from pathlib import Path

import cv2
import numpy as np
from skimage import data as skdata

from faceanon import compositing, registry
from faceanon.pipeline import load_anonymizer

FRAME = (1080, 1920)


def photos(people: int) -> list[tuple[str, np.ndarray]]:
    root = registry.fetch_collection("openpeople")
    out = [("astronaut", skdata.astronaut())]
    for person in sorted(p for p in root.rglob("P*") if (p / "assets").is_dir())[:people]:
        for name in ("studio_portrait", "amateur_selfie"):
            path = person / "assets" / f"{name}.jpg"
            if path.exists():
                out.append((f"{person.name}_{name}", cv2.cvtColor(cv2.imread(str(path)), cv2.COLOR_BGR2RGB)))
    return out


def place(img: np.ndarray, box: np.ndarray, height: int) -> np.ndarray:
    """``img`` scaled so ``box`` is ``height`` px tall, its centre at the frame's centre (grey pad)."""
    k = height / (box[3] - box[1])
    scaled = cv2.resize(img, None, fx=k, fy=k, interpolation=cv2.INTER_AREA if k < 1 else cv2.INTER_CUBIC)
    cx, cy = (box[0] + box[2]) / 2 * k, (box[1] + box[3]) / 2 * k
    frame = np.full((*FRAME, 3), 118, np.uint8)
    dx, dy = int(round(FRAME[1] / 2 - cx)), int(round(FRAME[0] / 2 - cy))
    sy1, sx1 = max(0, -dy), max(0, -dx)
    sy2, sx2 = min(scaled.shape[0], FRAME[0] - dy), min(scaled.shape[1], FRAME[1] - dx)
    frame[sy1 + dy:sy2 + dy, sx1 + dx:sx2 + dx] = scaled[sy1:sy2, sx1:sx2]
    return frame


def band(grey: np.ndarray) -> np.ndarray:
    return cv2.GaussianBlur(grey, (0, 0), 1.0) - cv2.GaussianBlur(grey, (0, 0), 3.0)


def measure(orig: np.ndarray, out: np.ndarray, region, alpha: np.ndarray) -> dict[str, float]:
    a, b = compositing.cut(orig, region), compositing.cut(out, region)
    inside = alpha >= 0.99
    ga, gb = (cv2.cvtColor(x, cv2.COLOR_RGB2GRAY).astype(np.float32) for x in (a, b))
    return {"noise": compositing._noise_level(b, inside) / max(compositing._noise_level(a, inside), 1e-3),
            "blotch": float(band(gb)[inside].std() / max(band(ga)[inside].std(), 1e-3)),
            "detail": compositing._detail(b, inside) / max(compositing._detail(a, inside), 1e-6)}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--heights", default="64,128,256,400,640")
    ap.add_argument("--people", type=int, default=10)
    ap.add_argument("--save", type=Path)
    args = ap.parse_args()
    heights = [int(h) for h in args.heights.split(",")]
    finder = load_anonymizer("blur", tracking=False, device="cpu")
    synth = load_anonymizer("synth", tracking=False, device="cpu")
    found = []
    for name, img in photos(args.people):
        boxes = finder.process(img).faces.boxes
        if len(boxes):
            found.append((name, img, boxes[np.argmax(boxes[:, 3] - boxes[:, 1])]))
    print(f"{len(found)} photos with a face; frame {FRAME[1]}x{FRAME[0]}\n")
    print("| face height | photos | noise (out / orig) | blotch (out / orig) [min, max] | detail | ms per frame |")
    print("|---|---|---|---|---|---|")
    for h in heights:
        rows, times, cells = [], [], []
        for _name, img, box in found:
            frame = place(img, box, h)
            t = time.perf_counter()
            r = synth.process(frame)
            times.append(1000 * (time.perf_counter() - t))
            if not r.masks:
                continue
            region, alpha = max(r.masks, key=lambda m: m[0][2] - m[0][0])
            rows.append(measure(frame, r.frame, region, alpha))
            if args.save:
                cells.append(np.concatenate([compositing.cut(frame, region), compositing.cut(r.frame, region)], 1))
        if not rows:
            print(f"| {h} | 0 | – | – | – | – |")
            continue
        mean = {k: statistics.fmean(r[k] for r in rows) for k in rows[0]}
        blot = [r["blotch"] for r in rows]
        print(f"| {h} | {len(rows)} | {mean['noise']:.2f} | {mean['blotch']:.2f} [{min(blot):.2f}, {max(blot):.2f}] "
              f"| {mean['detail']:.2f} | {statistics.median(times):.0f} |")
        if args.save and cells:
            args.save.mkdir(parents=True, exist_ok=True)
            for i, c in enumerate(cells[:4]):
                cv2.imwrite(str(args.save / f"h{h}_{i}.png"), cv2.cvtColor(c, cv2.COLOR_RGB2BGR))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
