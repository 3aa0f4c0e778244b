"""Measure each donor's pull on the recogniser's embedding of a drawing, once, offline, into
weights/donor_bias.npz: what lets the donor picker rank the donors of a new face from one embedding
of its original, without drawing them (faceanon/picker.py).

    python tools/fit_donor_bias.py [--photos 400] [--out weights/]   # uses that folder's G, G^s, donors, recogniser

Each of the first ``--photos`` CelebA training photos (000001 on; the tuning photos 000800-000899
and the held-out ones 000900 on are never used) is cut as the pipeline cuts its largest face, drawn
by the folder's own G and G^s with every donor, and each drawing embedded by the folder's
recogniser on the chip the picker cuts; :func:`faceanon.picker.fit_bias` averages, per donor, the
drawing's unit embedding minus the face's mean drawing. The file holds ``bias`` (K donors x D,
float16) and is recorded in the folder's manifest with its sha256 and the sha256 of the donor file
and recogniser it was fit for. CelebA's photos are fetched at run time (registry) and not kept.
"""

from __future__ import annotations

import argparse
import sys
import tempfile
import time
from pathlib import Path

import cv2
import numpy as np
from tqdm import tqdm

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from faceanon import geometry, picker, registry, weights  # noqa: E402
from faceanon.datagen.real import HELDOUT_FROM  # noqa: E402
from faceanon.pipeline import boxes_in_crops, load_anonymizer  # noqa: E402
from faceanon.synthesis import DONORS_FILE  # noqa: E402

TUNE_FROM = HELDOUT_FROM - 100  # 000800-000899 choose the picker's settings: not fit on


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--photos", type=int, default=400, help="CelebA training photos to fit on (at most 799)")
    ap.add_argument("--out", type=Path, default=ROOT / "weights")
    ap.add_argument("--threads", type=int, default=None)
    args = ap.parse_args()
    t0 = time.time()
    root = registry.fetch_collection("celeba_999")
    paths = sorted(p for p in root.glob("*.jpg") if int(p.stem) < TUNE_FROM)[:args.photos]
    anon = load_anonymizer("synth", tracking=False, device="cpu", weights_dir=args.out, pick=0, threads=args.threads)
    synth = anon.synthesizer
    embed = _recogniser(args.out, args.threads)
    s = synth.input_size
    pulls = []
    for p in tqdm(paths, desc="donor drawings", unit="photo"):
        frame = cv2.cvtColor(cv2.imread(str(p)), cv2.COLOR_BGR2RGB)
        faces = anon.process(frame).faces
        if not len(faces):
            continue
        box = faces.boxes[int(np.argmax(geometry.area(faces.boxes)))]
        regions, small = anon.synthesis_crops(frame, [box])  # the pipeline's crop (CelebA's faces are level)
        where, drawings = synth.donor_drawings(small[0], boxes_in_crops([box], regions, s)[0])
        pulls.append(picker.embeddings(embed, drawings, [where] * len(drawings)))
    bias = picker.fit_bias(np.stack(pulls))
    manifest = weights.read_manifest(args.out)
    path = args.out / picker.BIAS_FILE
    with tempfile.NamedTemporaryFile(dir=args.out, suffix=".npz", delete=False) as tmp:
        np.savez(tmp, bias=bias.astype(np.float16))
    Path(tmp.name).replace(path)
    entry = weights.add_to_manifest(
        path, role="each donor's pull on the recogniser's embedding of a drawing (donor picker, run time)",
        licence="derived from drawings of CelebA photos (CelebA: non-commercial research) by our own weights",
        source=f"`python tools/fit_donor_bias.py --photos {args.photos}`: {len(pulls)} CelebA training photos "
               f"(000001-{int(paths[-1].stem):06d}) x {len(bias)} donors, {time.time() - t0:.0f} s on this machine",
        fit_for={DONORS_FILE: manifest[DONORS_FILE]["sha256"], picker.FILE: manifest[picker.FILE]["sha256"],
                 "G_s.pt": manifest["G_s.pt"]["sha256"]},
        shape=list(bias.shape))
    print(f"{path}: {len(pulls)} faces x {len(bias)} donors, sha256 {entry['sha256']}")
    return 0


def _recogniser(directory: Path, threads: int | None):
    """The folder's recogniser as the picker runs it (any donor bias: this script makes that)."""
    manifest = weights.read_manifest(directory)
    if picker.FILE not in manifest:
        raise SystemExit(f"{directory}/{picker.FILE} is not in the manifest: run tools/convert_recogniser.py first")
    return picker.load_embedder(directory, threads=threads)


if __name__ == "__main__":
    sys.exit(main())
