"""The synthesis floor: from what face height does a synthesized face stay >= 0.6 (dlib) from its
original? Below ``--min-synth-size`` the pipeline blurs instead (fail closed).

    python benchmarks/bench_floor.py --photos tune [--scales 0.25,0.3,0.35,0.4,0.45,0.5] [--n 100]

Each CelebA photo (faces ~120 px) is shrunk by each scale, so its face is 25-60 px tall, and
anonymized without tracking three ways: synthesis forced at every size (``min_synth_px`` 24), the
default pipeline (its floor, or ``--floor``), and blur. dlib (a recogniser the pipeline does not use)
measures each output's distance to the original in the face box found in the original. Printed per
face-height bin: how many faces, and the mean, the smallest distance and the number under 0.6 for
each. Choose on the tuning photos (CelebA 000800-000899); the held-out ones only confirm. At these
sizes dlib itself is unsure: a different person's face pasted crudely also comes out under 0.6
for a few faces (``bench_natural.py --scale``), so the floor is set where no synthesized face is under 0.6.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np
from tqdm import tqdm

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "benchmarks"))

from bench_natural import heldout_frames  # noqa: E402

from faceanon import geometry  # noqa: E402
from faceanon.evaluation.identity import load_recognizer  # noqa: E402
from faceanon.pipeline import MIN_SYNTH_DONOR, load_anonymizer  # noqa: E402

BINS = (24, 32, 40, 48, 56, 64, 96)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--photos", choices=["heldout", "tune"], default="tune")
    ap.add_argument("--scales", default="0.25,0.3,0.35,0.4,0.45,0.5")
    ap.add_argument("--n", type=int, default=100, help="photos per scale")
    ap.add_argument("--floor", type=int, default=MIN_SYNTH_DONOR, help="the default pipeline's min_synth_px")
    ap.add_argument("--weights", type=Path, default=None)
    ap.add_argument("--threads", type=int, default=2)
    args = ap.parse_args()
    import torch

    torch.set_num_threads(args.threads)
    rec = load_recognizer()
    finder = load_anonymizer("blur", tracking=False, device="cpu")
    configs = {
        "synth, every size": load_anonymizer("synth", tracking=False, device="cpu", weights_dir=args.weights,
                                             min_synth_px=24),
        f"default (floor {args.floor} px)": load_anonymizer("synth", tracking=False, device="cpu",
                                                             weights_dir=args.weights, min_synth_px=args.floor),
        "blur": finder,
    }
    heights, dist = [], {name: [] for name in configs}
    for scale in (float(s) for s in args.scales.split(",")):
        for f in tqdm(heldout_frames(args.n, scale, args.photos), desc=f"scale {scale}", unit="photo"):
            faces = finder.process(f).faces
            if not len(faces):
                continue
            box = faces.boxes[int(np.argmax(geometry.area(faces.boxes)))]
            e = rec.embed(f, [box])[0]
            heights.append(float(box[3] - box[1]))
            for name, anon in configs.items():
                dist[name].append(float(np.linalg.norm(rec.embed(anon.process(f).frame, [box])[0] - e)))
    h = np.asarray(heights)
    print(f"{len(h)} faces ({args.photos} photos), dlib distance to the original: n / mean / min / number < 0.6")
    print("| face height | n | " + " | ".join(configs) + " |")
    print("|---|---|" + "---|" * len(configs))
    for lo, hi in zip(BINS[:-1], BINS[1:], strict=True):
        m = (h >= lo) & (h < hi)
        if not m.any():
            continue
        cells = []
        for name in configs:
            d = np.asarray(dist[name])[m]
            cells.append(f"{d.mean():.3f} / {d.min():.3f} / {(d < 0.6).sum()}")
        print(f"| {lo}-{hi - 1} px | {m.sum()} | " + " | ".join(cells) + " |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
