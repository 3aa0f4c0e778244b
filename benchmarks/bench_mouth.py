"""Does the new face's mouth open and close with the original's? (donor parts, ``--parts donor``)

    python benchmarks/bench_mouth.py [--people 10] [--n 100] [--save FILE]

A donor's mouth is a fixed part map: without ``partmaps.open_like`` every frame of a talking face
was drawn with the same mouth. FaceMesh (the data engine's landmarks, not part of the pipeline)
reads how far each face's lips are parted: the inner-lip gap (landmarks 13-14) over the mouth's
width (61-291), on the pipeline's own crop of the original and of the anonymized frame. Printed
for the donor's mouth as it is (``FOLLOW_MOUTH`` off) and parted like the face's own (on):

- r: Pearson correlation of the output's opening with the original's, over the faces;
- |diff|: mean absolute difference of the two openings;
- open agrees: share of faces both open (> 0.08) or both closed;
- identity: dlib distance to the original (mean; min), when dlib is installed.

Faces: (1) openpeople==0.1.2's expression sheets (10 invented people x 16 expressions, MIT;
fetched at run time): each person's 16 faces are drawn with one donor (the first), as one track in
a video would be, picker off; they are in the natural recipe's training set. (2) ``--n`` held-out
CelebA photos (000900-), as a user gets them (picker on). (3) Per person a still-camera clip
that "talks": its neutral and its most open face, 6 frames each, 3 times, anonymized as a video
(tracking, running means, redraws on schedule: every frame counts). ``--save`` writes a grid of one person's
expressions: original | donor mouth as it is | parted like the face's own.
"""

from __future__ import annotations

import argparse
import statistics
import sys
from pathlib import Path

import cv2
import numpy as np
from tqdm import tqdm

from faceanon import compositing, registry, synthesis
from faceanon.datagen.mediapipe_models import FaceMesh
from faceanon.evaluation.identity import distance_at, dlib_available, load_recognizer
from faceanon.pipeline import load_anonymizer

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_natural import heldout_frames  # noqa: E402

OPEN = 0.08


def sheet_faces(people: int) -> list[list[np.ndarray]]:
    """Per person, the faces of the expression sheet (16 in a 4 x 4 grid, the layout varies): each
    face the detector finds on the sheet, cut 2.4 x its box (the tiles are further apart), in
    reading order."""
    finder = load_anonymizer("blur", tracking=False, device="cpu")
    root = registry.fetch_collection("openpeople")
    out = []
    for path in sorted(root.glob("P*/assets/emotions_sheet.jpg"))[:people]:
        im = cv2.cvtColor(cv2.imread(str(path)), cv2.COLOR_BGR2RGB)
        boxes = finder.process(im).faces.boxes
        h = float(np.median(boxes[:, 3] - boxes[:, 1]))
        boxes = sorted(boxes, key=lambda b: (round((b[1] + b[3]) / 2 / (2 * h)), b[0]))
        tiles = []
        for b in boxes:
            cx, cy, r = (b[0] + b[2]) / 2, (b[1] + b[3]) / 2, 1.2 * max(b[2] - b[0], b[3] - b[1])
            x0, y0 = int(max(0, cx - r)), int(max(0, cy - r))
            tiles.append(np.ascontiguousarray(im[y0:int(cy + r), x0:int(cx + r)]))
        out.append(tiles)
    return out


def opening(mesh: FaceMesh, crop: np.ndarray) -> float | None:
    """Inner-lip gap over mouth width by FaceMesh, None when it finds no face."""
    lm, score = mesh(crop)
    if score < 0.5:
        return None
    return float(np.linalg.norm(lm[13, :2] - lm[14, :2]) / max(np.linalg.norm(lm[61, :2] - lm[291, :2]), 1e-3))


def run(anon, mesh, frames, rec=None) -> tuple[list[tuple[float, float]], list[float], list[np.ndarray]]:
    """(original, output) openings, identity distances and (original | output) crops of ``frames``."""
    pairs, dists, cells = [], [], []
    for f in frames:
        r = anon.process(f)
        if not r.masks:
            continue
        region, _ = max(r.masks, key=lambda m: m[0][2] - m[0][0])
        a, b = compositing.cut(f, region), compositing.cut(r.frame, region)
        cells.append((a, b))
        oa, ob = opening(mesh, a), opening(mesh, b)
        if oa is not None and ob is not None:
            pairs.append((oa, ob))
        if rec is not None:
            box = r.faces.boxes[int(np.argmax(r.faces.boxes[:, 3] - r.faces.boxes[:, 1]))]
            dists.append(distance_at(rec, f, r.frame, box))
    return pairs, dists, cells


def talking(tiles: list[np.ndarray], mesh: FaceMesh, repeats: int = 3, hold: int = 6) -> list[np.ndarray]:
    """A still-camera clip of one person "talking": the first face of the sheet (neutral) and its
    most open one, ``hold`` frames each, ``repeats`` times, at one place of a 1280x720 frame."""
    def centre(t):  # the face's box x 1.3, as the pipeline cuts it (a tile is 2.4 x the box)
        h, w = t.shape[:2]
        dy, dx = int(h * 0.23), int(w * 0.23)
        return t[dy:h - dy, dx:w - dx]

    openings = [opening(mesh, centre(t)) or 0.0 for t in tiles]
    neutral, wide = tiles[0], tiles[int(np.argmax(openings))]
    h, w = (min(a.shape[k] for a in (neutral, wide)) for k in (0, 1))
    frames = []
    for _ in range(repeats):
        for face in (neutral, wide):
            f = np.full((720, 1280, 3), 118, np.uint8)
            f[100:100 + h, 400:400 + w] = face[:h, :w]
            frames += [f] * hold
    return frames


def summary(pairs, dists) -> str:
    a, b = (np.array(v) for v in zip(*pairs, strict=True))
    r = float(np.corrcoef(a, b)[0, 1]) if a.std() > 0 and b.std() > 0 else float("nan")
    agree = float(((a > OPEN) == (b > OPEN)).mean())
    ident = f"{statistics.fmean(dists):.3f}; {min(dists):.3f}" if dists else "–"
    return (f"{len(pairs)} | {r:.2f} | {np.abs(a - b).mean():.3f} | {100 * agree:.0f} % | "
            f"{a.mean():.3f} / {b.mean():.3f} | {ident}")


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--people", type=int, default=10)
    ap.add_argument("--n", type=int, default=100, help="held-out CelebA photos")
    ap.add_argument("--save", type=Path, help="grid of the first person's expressions (PNG)")
    args = ap.parse_args()
    mesh = FaceMesh(registry.fetch("face_landmark"))
    rec = load_recognizer() if dlib_available() else None
    anon = load_anonymizer("synth", tracking=False, device="cpu")
    syn = anon.synthesizer
    donors, picker = syn.donors, syn.picker
    sheets = sheet_faces(args.people)
    photos = heldout_frames(args.n, 1.0)
    print("| faces | mouth | n | r | abs diff | open agrees | mean opening in / out | identity mean; min |")
    print("|---|---|---|---|---|---|---|---|")
    grid = {}
    for follow in (False, True):
        synthesis.FOLLOW_MOUTH = follow
        name = "parted like the face's own" if follow else "the donor's as it is"
        syn.donors, syn.picker = donors[:1], None  # one donor per person, as a track keeps one
        pairs, dists = [], []
        for k, tiles in enumerate(tqdm(sheets, desc=f"sheets, {name}", unit="person")):
            p, d, cells = run(anon, mesh, tiles, rec)
            pairs += p
            dists += d
            if k == 0:
                grid[follow] = cells
        print(f"| openpeople expressions | {name} | {summary(pairs, dists)} |")
        syn.donors, syn.picker = donors, picker
        p, d, _ = run(anon, mesh, tqdm(photos, desc=f"CelebA, {name}", unit="photo"), rec)
        print(f"| held-out CelebA | {name} | {summary(p, d)} |")
        pairs, dists = [], []
        for tiles in tqdm(sheets, desc=f"talking clips, {name}", unit="clip"):
            tracked = load_anonymizer("synth", tracking=True, device="cpu")  # a new video: new tracks
            p, d, _ = run(tracked, mesh, talking(tiles, mesh), rec)
            pairs += p
            dists += d
        print(f"| talking clips (tracked, 36 frames each) | {name} | {summary(pairs, dists)} |")
    if args.save:
        rows = [np.concatenate([cv2.resize(x, (160, 160), interpolation=cv2.INTER_AREA) for x in
                                (a, b, c)], 1) for (a, b), (_, c) in zip(grid[False], grid[True], strict=True)]
        half = (len(rows) + 1) // 2
        left, right = np.concatenate(rows[:half], 0), np.concatenate(rows[half:], 0)
        right = np.pad(right, ((0, left.shape[0] - right.shape[0]), (0, 0), (0, 0)))
        cv2.imwrite(str(args.save), cv2.cvtColor(np.concatenate([left, np.full((left.shape[0], 8, 3), 255, np.uint8),
                                                                 right], 1), cv2.COLOR_RGB2BGR))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
