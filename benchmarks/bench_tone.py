"""Skin tone of the new faces against the originals', across skin tones.

    python benchmarks/bench_tone.py [--weights weights] [--size 640]

Every face (≥ 48 px, as the default pipeline synthesizes them) of openpeople's portraits (MIT,
invented people; shrunk to ``--size`` px on their longer side), the public-domain test photos
(scikit-image's astronaut, Obama, Biden) and the 100 held-out CelebA photos (000900-000999) is
anonymized by the default pipeline (no tracking). The face's region (its box × 1.3, square) is cut
from the original and the output and resized to G's S; the skin both share is where G's map of
the original *and* G's map of the output say skin, eroded by 2 px (so the new face's skin is
compared with the old face's skin, not with its teeth, eyes or shadowed rims). Printed, in
OpenCV's 8-bit Lab (L 0-255): per photo set the mean signed ΔL (output − original), the mean
|ΔL|, |Δa|, |Δb| and ΔE; then the mean ΔL by the original's skin lightness, and the rank
correlation of ΔL with it (0: the tone match treats dark and light skin alike; < 0: it pulls
every face towards a middle tone).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import cv2
import numpy as np
from scipy.stats import spearmanr

sys.path.insert(0, str(Path(__file__).resolve().parent))

import bench_natural  # noqa: E402 - the held-out photos
import grid_natural  # noqa: E402 - the public photos

from faceanon import compositing, geometry, registry  # noqa: E402
from faceanon.pipeline import load_anonymizer  # noqa: E402
from faceanon.synthesis import _to_unit  # noqa: E402 - what G takes, as the Synthesizer gives it
from faceanon.types import SKIN  # noqa: E402

BINS = ((0, 130), (130, 160), (160, 256))
"""Bins of the original skin's mean L (8-bit Lab)."""


def photo_sets(size: int) -> list[tuple[str, np.ndarray]]:
    out = []
    root = registry.fetch_collection("openpeople")
    for p in sorted(root.rglob("*.png")) + sorted(root.rglob("*.jpg")):
        f = cv2.cvtColor(cv2.imread(str(p)), cv2.COLOR_BGR2RGB)
        k = size / max(f.shape[:2])
        out.append(("openpeople", cv2.resize(f, None, fx=k, fy=k, interpolation=cv2.INTER_AREA)))
    out += [("public", f) for f in grid_natural.photos()[:3]]
    out += [("held-out CelebA", f) for f in bench_natural.heldout_frames(100, 1.0, "heldout")]
    return out


def skin_difference(anon, original: np.ndarray, output: np.ndarray, box) -> tuple[np.ndarray, np.ndarray] | None:
    """(the original skin's mean Lab, output − original there) on the skin both share, or None."""
    synth = anon.synthesizer
    s = synth.input_size
    region = geometry.to_int(geometry.square(geometry.expand(box, 1.3)))
    a, c = (cv2.resize(compositing.cut(x, region), (s, s), interpolation=cv2.INTER_AREA) for x in (original, output))
    maps = synth._run_G(_to_unit(np.stack([a, c]))).argmax(1)
    skin = cv2.erode(((maps[0] == SKIN) & (maps[1] == SKIN)).astype(np.uint8), np.ones((5, 5), np.uint8)) > 0
    if skin.sum() < 100:
        return None
    la, lc = (cv2.cvtColor(v, cv2.COLOR_RGB2LAB).astype(np.float32)[skin].mean(0) for v in (a, c))
    return la, lc - la


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--weights", type=Path, default=None, help="weights folder (default: the installed weights)")
    ap.add_argument("--size", type=int, default=640, help="openpeople portraits shrunk to this many px")
    args = ap.parse_args()
    finder = load_anonymizer("blur", tracking=False, device="cpu")
    anon = load_anonymizer("synth", tracking=False, device="cpu", weights_dir=args.weights)
    rows: list[tuple[str, np.ndarray, np.ndarray]] = []
    for name, f in photo_sets(args.size):
        faces = finder.process(f).faces
        if not len(faces):
            continue
        out = anon(f)
        for box in faces.boxes:
            if box[3] - box[1] < 48:
                continue
            got = skin_difference(anon, f, out, box)
            if got is not None:
                rows.append((name, *got))
    print("| photos | faces | ΔL mean | abs ΔL | abs Δa | abs Δb | ΔE |\n|---|---|---|---|---|---|---|")
    for name in dict.fromkeys(r[0] for r in rows):
        d = np.array([r[2] for r in rows if r[0] == name])
        print(f"| {name} | {len(d)} | {d[:, 0].mean():+.2f} | {np.abs(d[:, 0]).mean():.2f} | "
              f"{np.abs(d[:, 1]).mean():.2f} | {np.abs(d[:, 2]).mean():.2f} | {np.linalg.norm(d, axis=1).mean():.2f} |")
    d = np.array([r[2] for r in rows])
    light = np.array([r[1][0] for r in rows])
    print(f"| all | {len(d)} | {d[:, 0].mean():+.2f} | {np.abs(d[:, 0]).mean():.2f} | {np.abs(d[:, 1]).mean():.2f} | "
          f"{np.abs(d[:, 2]).mean():.2f} | {np.linalg.norm(d, axis=1).mean():.2f} |")
    print("\n| original skin L | faces | ΔL mean |\n|---|---|---|")
    for lo, hi in BINS:
        sel = (light >= lo) & (light < hi)
        if sel.any():
            print(f"| {lo}-{hi} | {sel.sum()} | {d[sel, 0].mean():+.2f} |")
    print(f"\nSpearman(original skin L, ΔL) = {spearmanr(light, d[:, 0])[0]:.3f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
