"""How well the identity term's and the donor picker's recognisers tell people apart, beside dlib's (the judge).

    python benchmarks/bench_face_id.py --data data/real128

On a dataset's openpeople crops (10 invented people, ~23 crops each: studio shots, selfies,
expression sheets; ``faceanon data real`` names them ``openpeople_P00k_...``) every pair is ranked
by each recogniser; AUC = the chance that a same-person pair ranks as closer than a
different-person pair. Prints a table: recogniser, pairs, AUC, mean similarity of same / different
pairs (MobileFaceNet: cosine on the ArcFace 112² chip warped from the keypoints; faceres, the
picker's: cosine on its 224² chip, from the eyes and the mouth's centre; dlib: L2 distance of its
descriptor on the detected box).
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import cv2
import numpy as np
import torch


def _auc(closer_same: np.ndarray, closer_diff: np.ndarray) -> float:
    """P(same pair closer than different pair), with "closer" = larger score."""
    d = np.sort(closer_diff)
    return float(np.searchsorted(d, closer_same, side="left").sum() / (len(closer_same) * len(d)))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--data", default="data/real128")
    args = ap.parse_args()
    from faceanon.training.identity import KEYPOINTS, align_theta, chips, load_mobileface

    root = Path(args.data)
    rows = [json.loads(line) for line in (root / "meta.jsonl").read_text().splitlines()]
    rows = [r for r in rows if r["id"].startswith("openpeople_") and "keypoints" in r]
    if not rows:
        raise SystemExit(f"{root}: no openpeople crops with keypoints")
    imgs = np.stack([cv2.imread(str(root / "images" / f"{r['id']}.png"))[:, :, ::-1] for r in rows])
    person = np.array([r["id"].split("_")[1] for r in rows])
    iu = np.triu_indices(len(rows), 1)
    same = (person[:, None] == person[None])[iu]
    size = imgs.shape[1]
    kps = np.array([[r["keypoints"][k] for k in KEYPOINTS] for r in rows], np.float32)
    x = torch.from_numpy(np.ascontiguousarray(imgs)).permute(0, 3, 1, 2).float() / 127.5 - 1
    net = load_mobileface()
    with torch.no_grad():
        e = torch.nn.functional.normalize(net(chips(x, align_theta(kps, size))).float(), dim=1).numpy()
    table = [("MobileFaceNet (identity term)", (e @ e.T)[iu], "cosine")]
    from faceanon import picker

    # the donor picker's recogniser, on its chip: eyes and mouth centre onto the template
    where = [np.stack([k[0], k[1], (k[3] + k[4]) / 2]) for k in kps]
    f = picker.embeddings(picker.load_embedder(), np.ascontiguousarray(imgs), where)
    table.append((f"{picker.RECOGNISER} (donor picker)", (f @ f.T)[iu], "cosine"))
    try:
        from faceanon.evaluation.identity import load_recognizer

        rec = load_recognizer()
        d = np.concatenate([rec.embed(np.ascontiguousarray(im), np.array([r["box"]])) for im, r in zip(imgs, rows)])
        table.append(("dlib ResNet (the judge)", -np.linalg.norm(d[:, None] - d[None], axis=2)[iu], "-L2"))
    except Exception as err:  # dlib is the eval extra
        print(f"dlib unavailable: {err}")
    print(f"{len(rows)} openpeople crops, {len(set(person))} people, {same.sum()} same / {(~same).sum()} "
          "different pairs")
    print("| recogniser | AUC | same: mean | different: mean | score |")
    print("|---|---|---|---|---|")
    for name, s, unit in table:
        print(f"| {name} | {_auc(s[same], s[~same]):.3f} | {s[same].mean():.3f} | {s[~same].mean():.3f} | {unit} |")


if __name__ == "__main__":
    main()
