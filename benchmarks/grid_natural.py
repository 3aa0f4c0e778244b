"""Before/after grids of the synthesized faces at 100 % zoom (no resizing), for weights/README.md.

    python benchmarks/grid_natural.py --weights runs/old_weights --weights weights \
        --out weights/samples/natural_public.png

Rows: the public-domain photos of the tests (scikit-image's astronaut, Obama, Biden) and two frames
of examples/astronaut.mp4; columns: the original, then each weights folder's default pipeline
(no tracking; faces from 24 px are synthesized), then blur. Each cell is the face region cut at
1.6x the detected box, at the frame's own pixels (cells are padded to the row's tallest).
CelebA photos are never put in a committed grid (CelebA terms); `bench_natural.py --save` makes
those locally.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import cv2
import numpy as np
from skimage import data as skdata

from faceanon import compositing, geometry
from faceanon.config import PICK
from faceanon.pipeline import load_anonymizer

ROOT = Path(__file__).resolve().parents[1]


def photos() -> list[np.ndarray]:
    out = [skdata.astronaut()]
    for name in ("obama.jpg", "biden.jpg"):
        out.append(cv2.cvtColor(cv2.imread(str(ROOT / "tests" / "data" / name)), cv2.COLOR_BGR2RGB))
    cap = cv2.VideoCapture(str(ROOT / "examples" / "astronaut.mp4"))
    for k in range(90):
        ok, f = cap.read()
        if ok and k in (0, 60):
            out.append(cv2.cvtColor(f, cv2.COLOR_BGR2RGB))
    return out


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--weights", action="append", default=[])
    ap.add_argument("--out", type=Path, required=True)
    ap.add_argument("--pick", type=int, action="append", default=[],
                    help=f"donor picker, as faceanon --pick (repeatable: a column per weights folder and value; "
                         f"default {PICK})")
    args = ap.parse_args()
    finder = load_anonymizer("blur", tracking=False, device="cpu")
    picks = args.pick or [PICK]
    columns = [(w, p) for w in args.weights for p in picks]
    anons = [load_anonymizer("synth", tracking=False, device="cpu", weights_dir=Path(w), min_synth_px=24, pick=p)
             for w, p in columns] + [finder]
    rows = []
    for img in photos():
        faces = finder.process(img).faces
        outs = [a(img) for a in anons]
        for box in faces.boxes:
            region = geometry.to_int(geometry.square(geometry.expand(box, 1.6)))
            cells = [compositing.cut(x, region) for x in [img, *outs]]
            rows.append(np.concatenate(cells, 1))
    width = max(r.shape[1] for r in rows)
    rows = [cv2.copyMakeBorder(r, 2, 2, 0, width - r.shape[1], cv2.BORDER_CONSTANT, value=(255, 255, 255))
            for r in rows]
    args.out.parent.mkdir(parents=True, exist_ok=True)
    cv2.imwrite(str(args.out), cv2.cvtColor(np.concatenate(rows, 0), cv2.COLOR_RGB2BGR))
    names = [w if len(picks) == 1 else f"{w} pick {p}" for w, p in columns]
    print(f"wrote {args.out}: columns original, {', '.join(names)}, blur")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
