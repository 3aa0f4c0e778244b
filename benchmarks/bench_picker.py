"""How good is the donor picker's choice? Each photo's first K donors of the picker's ranking, each
drawn through the whole pipeline and measured by dlib, against the drawing the picker keeps.

    python benchmarks/bench_picker.py --photos tune --k 8 [--n 100] [--weights weights]

For each photo with one face (no tracking) the pipeline runs K times. In run k the picker ranks the donors as it
does (``DonorPicker.order``), draws the first K, records faceres's cosine of each drawing to the
original (plain, and averaged with each chip's mirror image), and keeps candidate k. dlib (a
recogniser the pipeline does not use) then measures each output's distance to the original.
Printed per number of drawings N <= K: the mean distance of the drawing faceres would keep among
the first N (plain, mirrored), and of dlib's own best among them (the ceiling no run-time
recogniser is known to reach); and the mean distance of the k-th candidate (how well the ranking
orders the donors). Scored on the tuning photos (CelebA 000800-000899, ``--photos tune``) to choose
settings; the held-out photos only to confirm.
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

from faceanon import picker  # noqa: E402
from faceanon.evaluation.identity import load_recognizer  # noqa: E402
from faceanon.pipeline import load_anonymizer  # noqa: E402


class Recording(picker.DonorPicker):
    """The shipped picker, but ``choose`` keeps candidate ``self.keep`` and records the cosines of
    all candidates (plain, and chip + mirror averaged) to the original in ``self.seen``."""

    def __init__(self, *args) -> None:
        super().__init__(*args)
        self.keep, self.seen = 0, None
        self._original_chips = None

    def embed(self, crops, anchors):
        self._original_chips = [picker.cut_chips(c[None], picker.chip_warp(a, c.shape[0]))
                                for c, a in zip(crops, anchors, strict=True)]
        return super().embed(crops, anchors)

    def _both(self, chips: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        e = picker._unit(self._embed(chips))
        mirror = picker._unit(self._embed(np.ascontiguousarray(chips[..., ::-1])))
        return e, picker._unit(e + mirror)

    def choose(self, original, drawings, anchors) -> int:
        e, em = self._both(picker.cut_chips(drawings, picker.chip_warp(anchors, drawings.shape[1])))
        _, om = self._both(self._original_chips[0])
        self.seen = (e @ original, em @ om[0])
        return min(self.keep, len(drawings) - 1)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--weights", type=Path, default=None)
    ap.add_argument("--photos", choices=["heldout", "tune"], default="tune")
    ap.add_argument("--n", type=int, default=100)
    ap.add_argument("--k", type=int, default=8, help="candidates drawn per photo")
    ap.add_argument("--threads", type=int, default=2, help="torch threads")
    args = ap.parse_args()
    import torch

    torch.set_num_threads(args.threads)
    frames = heldout_frames(args.n, 1.0, args.photos)
    finder = load_anonymizer("blur", tracking=False, device="cpu")
    kept = []  # one face per photo: the picker's one embedding and choice are that face's
    for f in frames:
        faces = finder.process(f).faces
        if len(faces) == 1:
            kept.append((f, faces.boxes[0]))
    rec = load_recognizer()
    e_orig = np.stack([rec.embed(f, [b])[0] for f, b in kept])
    anon = load_anonymizer("synth", tracking=False, device="cpu", min_synth_px=24, pick=args.k,
                           weights_dir=args.weights)
    rp = Recording(picker.load_embedder(args.weights), picker.load_bias(args.weights), args.k)
    anon.synthesizer.picker = rp
    dist = np.full((len(kept), args.k), np.nan)
    cos = np.full((2, len(kept), args.k), np.nan)
    for k in range(args.k):
        rp.keep = k
        for i, (f, b) in enumerate(tqdm(kept, desc=f"candidate {k + 1}/{args.k}", unit="photo")):
            rp.seen = None
            out = anon.process(f).frame
            dist[i, k] = np.linalg.norm(rec.embed(out, [b])[0] - e_orig[i])
            if k == 0 and rp.seen is not None:
                for j in range(2):
                    cos[j, i, :len(rp.seen[j])] = rp.seen[j]
    ok = ~np.isnan(cos[0]).any(1) & ~np.isnan(dist).any(1)
    d, c = dist[ok], cos[:, ok]
    rows = np.arange(len(d))
    print(f"{ok.sum()} of {len(kept)} photos with one face and all {args.k} candidates drawn "
          f"({args.photos})\n")
    print("| drawn | faceres keeps (as shipped) | faceres, chip + mirror | dlib's own best (ceiling) |")
    print("|---|---|---|---|")
    for m in range(1, args.k + 1):
        plain, mirror = (d[rows, np.argmin(c[j][:, :m], 1)] for j in range(2))
        print(f"| {m} | {plain.mean():.3f} (min {plain.min():.3f}) | {mirror.mean():.3f} | "
              f"{d[:, :m].max(1).mean():.3f} |")
    print("\nmean distance of the k-th candidate: " + ", ".join(f"{v:.3f}" for v in d.mean(0)))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
