"""Do the new faces belong to nobody? Nearest training photo, and memorization, measured with dlib.

    python benchmarks/bench_nobody.py [--weights weights] [--versions 5] [--n 100]

G^s trained on CelebA 000001-000899 (real people). A face it draws could be one of them. Each
held-out photo (CelebA 000900-000999, never trained on) is anonymized by the pipeline (no
tracking): once as a user gets it (the default picker), and ``--versions`` more times with the
picker off, so that each time the next donor of the ring is used (V x n synthesized faces). Every
output face, and two references (the real held-out people themselves, and another held-out
person's face pasted crudely), is then measured with dlib's recognizer (not a model the pipeline
uses) against the training photos:

* nearest training photo: the distance to the closest of the 898 training photos with a face
  (min, median, share >= 0.6, dlib's same-person threshold). On CelebA two different people are
  < 0.6 apart in about 0.3 % of pairs, so among 898 photos most real people have such a look-alike:
  the references show how often.
* memorization: is a face nearer the people G^s trained on than a real person who was never in
  the training set? "nearer than a real unseen person" is P(its nearest-training distance < that
  of a real held-out person), ties counted half: 50 % for faces as far from the training people as
  people never trained on (the real held-out people themselves score 50 % by definition; CelebA
  repeats a few celebrities across its splits, so a few of them have a near-twin in training),
  ~100 % for copies of training people. "share < 0.5" counts faces close enough to be taken for a
  training person.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np
from tqdm import tqdm

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "benchmarks"))

from bench_natural import heldout_frames, stranger_paste, training_descriptors  # noqa: E402

from faceanon import geometry  # noqa: E402
from faceanon.config import PICK  # noqa: E402
from faceanon.evaluation.identity import REID_THRESHOLD, load_recognizer  # noqa: E402
from faceanon.pipeline import load_anonymizer  # noqa: E402

STRANGER_STEP = 7  # photo i gets photo i + 7's face in the crude paste (as bench_natural.py)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--weights", type=Path, default=ROOT / "weights")
    ap.add_argument("--n", type=int, default=100, help="held-out photos (at most 100)")
    ap.add_argument("--versions", type=int, default=5, help="outputs per photo with the picker off (next donor each)")
    ap.add_argument("--pick", type=int, default=PICK, help="the picker of the user's row")
    ap.add_argument("--threads", type=int, default=None)
    args = ap.parse_args()

    rec = load_recognizer()
    finder = load_anonymizer("blur", tracking=False, device="cpu", threads=args.threads)
    frames, boxes = [], []
    for f in heldout_frames(args.n, 1.0):
        faces = finder.process(f).faces
        if len(faces):
            frames.append(f)
            boxes.append(faces.boxes[int(np.argmax(geometry.area(faces.boxes)))])
    n = len(frames)
    e_train = training_descriptors(rec, finder)
    e_held = _embed(rec, frames, boxes)

    rows = [("real held-out people (the originals)", e_held)]
    strangers = [stranger_paste(f, b, frames[(i + STRANGER_STEP) % n], boxes[(i + STRANGER_STEP) % n])
                 for i, (f, b) in enumerate(zip(frames, boxes))]
    rows.append(("another held-out person pasted crudely", _embed(rec, strangers, boxes)))
    user = load_anonymizer("synth", tracking=False, device="cpu", weights_dir=args.weights, pick=args.pick,
                           min_synth_px=24, threads=args.threads)
    outs = [user.process(f).frame for f in tqdm(frames, desc=f"pick {args.pick}", unit="photo")]
    rows.append((f"ours, as a user gets it (pick {args.pick})", _embed(rec, outs, boxes)))
    if args.versions:
        ring = load_anonymizer("synth", tracking=False, device="cpu", weights_dir=args.weights, pick=0,
                               min_synth_px=24, threads=args.threads)
        descs = []
        for _ in tqdm(range(args.versions), desc="donor ring", unit="round"):
            outs = [ring.process(f).frame for f in frames]  # each face: the ring's next donor
            descs.append(_embed(rec, outs, boxes))
        rows.append((f"ours, {args.versions} donors per face (pick 0)", np.concatenate(descs)))

    reference = nearest(e_held, e_train)
    print(f"{n} held-out photos, {len(e_train)} training photos with a face")
    print("| faces | n | nearest training photo: min | 5th percentile | median | share >= 0.6 | share < 0.5 | "
          "nearer the training photos than a real unseen person |")
    print("|---|---|---|---|---|---|---|---|")
    for name, e in rows:
        near = nearest(e, e_train)
        print(f"| {name} | {len(e)} | {near.min():.3f} | {np.percentile(near, 5):.3f} | {np.median(near):.3f} | "
              f"{(near >= REID_THRESHOLD).mean():.1%} | {(near < 0.5).mean():.1%} | {nearer(near, reference):.1%} |")
    return 0


def nearest(e: np.ndarray, e_train: np.ndarray) -> np.ndarray:
    """Each descriptor's distance to its nearest training descriptor."""
    return np.linalg.norm(e[:, None] - e_train[None], axis=2).min(1)


def nearer(near: np.ndarray, reference: np.ndarray) -> float:
    """P(a face of ``near`` is nearer its nearest training photo than a real unseen person of
    ``reference`` is), ties counted half: 50 % for faces as far from the training people as
    people who were never in it, ~100 % for copies of them (the Mann-Whitney AUC)."""
    a, b = np.asarray(near)[:, None], np.asarray(reference)[None]
    return float(((a < b) + 0.5 * (a == b)).mean())


def _embed(rec, frames, boxes) -> np.ndarray:
    return np.stack([rec.embed(f, [b])[0] for f, b in zip(frames, boxes)])


if __name__ == "__main__":
    sys.exit(main())
