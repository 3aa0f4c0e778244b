"""Natural new faces, measured on held-out real photos (CelebA 000900-000999, never trained on).

    python benchmarks/bench_natural.py --weights weights --weights runs/old_weights --n 100

For each weights folder (and two references) every held-out photo is anonymized by the default
pipeline (no tracking) and compared with the original, on the face box the detector found in the
original:

* realism: KID(anonymized crops, original crops) / KID(blurred originals, originals); crops 128 px
  square at 1.25x the face box, ImageNet AlexNet relu3-5 features (faceanon.evaluation.realism);
  blur sigma 8 px on the 128 px crop. 0 = indistinguishable, 1 = as unreal as a blur.
* found: share of anonymized faces dlib's HOG detector (independent of ours) still finds, and the
  median of its score ratio anonymized / original;
* detail: median of Laplacian variance in the face box, anonymized / original;
* identity (with dlib): distance to the original (mean, min, share >= 0.6) and to the nearest
  training photo (CelebA 000001-000899; min, share >= 0.6; bench_nobody.py sets it against real
  people never trained on);
* ms/face of G + G^s + blending (the pipeline's "replace" stage per synthesized face).

References: "stranger (crude)" pastes another held-out person's face (box x1.3, Lab colour match,
feathered ellipse); "blur" is the pipeline's blur mode.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import cv2
import numpy as np
from tqdm import tqdm

from faceanon import compositing, geometry, registry
from faceanon.config import PICK, SYNTH_PRECISION
from faceanon.datagen.real import HELDOUT_FROM
from faceanon.evaluation import realism
from faceanon.pipeline import load_anonymizer
from faceanon.synthesis import PRECISIONS

WALK = 2.6
"""px per frame the photo walks in the stability measure's third clip (sub-pixel steps): ~2 % of its ~120 px face's
height per frame, a person strolling across a still camera's view (faster faces are detected in
every frame, ``Tracker.fast``)."""


def heldout_frames(n: int, scale: float, photos: str = "heldout", tilt: float = 0.0) -> list[np.ndarray]:
    """The first ``n`` photos of CelebA's held-out split (000900-000999), or with ``photos="tune"``
    of 000800-000899: training photos, for choosing settings without looking at the held-out ones.
    ``tilt``: each photo turned by that many degrees about its centre (CelebA's faces are upright
    and centred), alternately clockwise and counter-clockwise, edges mirrored."""
    root = registry.fetch_collection("celeba_999")
    lo, hi = (HELDOUT_FROM, 10**9) if photos == "heldout" else (HELDOUT_FROM - 100, HELDOUT_FROM)
    paths = sorted(p for p in root.glob("*.jpg") if lo <= int(p.stem) < hi)[:n]
    out = []
    for p in paths:
        f = cv2.cvtColor(cv2.imread(str(p)), cv2.COLOR_BGR2RGB)
        if scale != 1.0:  # INTER_AREA would zoom in as nearest-neighbour: blocks the grain reads as noise
            f = cv2.resize(f, None, fx=scale, fy=scale, interpolation=cv2.INTER_AREA if scale < 1 else cv2.INTER_CUBIC)
        if tilt:
            m = cv2.getRotationMatrix2D((f.shape[1] / 2, f.shape[0] / 2), tilt * (-1) ** len(out), 1.0)
            f = cv2.warpAffine(f, m, f.shape[1::-1], flags=cv2.INTER_CUBIC, borderMode=cv2.BORDER_REFLECT)
        out.append(f)
    return out


def training_descriptors(rec, finder) -> np.ndarray:
    """dlib descriptors (``rec``) of the most confident face ``finder`` finds in each training photo
    (CelebA 000001-000899) that has one."""
    root = registry.fetch_collection("celeba_999")
    out = []
    for p in tqdm(sorted(p for p in root.glob("*.jpg") if int(p.stem) < HELDOUT_FROM),
                  desc="training photos", unit="photo"):
        img = cv2.cvtColor(cv2.imread(str(p)), cv2.COLOR_BGR2RGB)
        faces = finder.process(img).faces
        if len(faces):
            out.append(rec.embed(img, [faces.boxes[int(np.argmax(faces.scores))]])[0])
    return np.stack(out)


def stranger_paste(frame, box, donor_frame, donor_box):
    region = compositing.face_region(box, 1.3)
    size = (region[2] - region[0], region[3] - region[1])
    src = compositing.cut(donor_frame, compositing.face_region(donor_box, 1.3))
    src = cv2.resize(src, size, interpolation=cv2.INTER_AREA)
    crop = compositing.cut(frame, region)
    oval = compositing.ellipse_alpha(region, box)
    src = compositing.color_match(src, crop, oval)
    alpha = cv2.GaussianBlur(oval, (0, 0), sigmaX=0.05 * size[0])
    out = frame.copy()
    compositing.paste(out, region, src, np.maximum(alpha, oval * 0))
    return out


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--weights", action="append", default=[], help="weights folder (repeatable)")
    ap.add_argument("--parts", default="auto")
    ap.add_argument("--pick", type=int, action="append", default=[],
                    help=f"donor picker: 1 the predicted donor, N the least like the original of N drawn, 0 off "
                         f"(repeatable: each weights folder once per value; default {PICK})")
    ap.add_argument("--precision", action="append", default=[], choices=PRECISIONS,
                    help="G / G^s precision (repeatable: each weights folder once per value; default "
                         f"{SYNTH_PRECISION})")
    ap.add_argument("--n", type=int, default=100)
    ap.add_argument("--photos", choices=["heldout", "tune"], default="heldout",
                    help="tune: CelebA 000800-000899 (training photos) to choose settings on; "
                         "report figures on heldout")
    ap.add_argument("--scale", type=float, default=1.0,
                    help="rescale the photos: < 1 smaller faces, > 1 larger (and softer) ones")
    ap.add_argument("--tilt", type=float, default=0.0,
                    help="turn the photos by this many degrees (alternately either way): tilted faces")
    ap.add_argument("--no-identity", action="store_true")
    ap.add_argument("--save", type=Path, help="folder for crop grids")
    ap.add_argument("--threads", type=int, default=0, help="torch threads (0: torch's choice)")
    ap.add_argument("--miou", type=Path, metavar="DATASET",
                    help="only G's mIoU against FaceMesh on DATASET (e.g. data/real128_heldout) and exit")
    ap.add_argument("--speed", action="store_true",
                    help="only time G + G^s + blending per face (engines x 1 and 2 threads, interleaved) and exit")
    ap.add_argument("--stability", type=int, default=10, metavar="K",
                    help="also measure flicker on K still-camera clips, each held still, talking and walking (0: skip)")
    ap.add_argument("--sharpen", metavar="BASE,SLOPE",
                    help="compositing.SHARPEN_BASE / SHARPEN_SLOPE for this run (the sweep of sharpen_cap's docstring)")
    args = ap.parse_args()
    if args.sharpen:
        from faceanon import compositing

        compositing.SHARPEN_BASE, compositing.SHARPEN_SLOPE = (float(v) for v in args.sharpen.split(","))
    if args.threads:
        import torch

        torch.set_num_threads(args.threads)

    if args.miou:
        return segmentation(args.miou, args.weights)
    frames = heldout_frames(args.n, args.scale, args.photos, args.tilt)
    if args.speed:
        return speed(frames[:6], args.weights, args.parts, (args.pick or [PICK])[0],
                     args.precision or [SYNTH_PRECISION])
    finder = load_anonymizer("blur", tracking=False, device="cpu")
    boxes = []
    for f in frames:
        faces = finder.process(f).faces
        boxes.append(faces.boxes[int(np.argmax(geometry.area(faces.boxes)))] if len(faces) else None)
    keep = [i for i, b in enumerate(boxes) if b is not None]
    frames, boxes = [frames[i] for i in keep], [boxes[i] for i in keep]
    print(f"{len(frames)} held-out photos with a face, median face height "
          f"{np.median([b[3] - b[1] for b in boxes]):.0f} px", file=sys.stderr)

    net = realism.load_alexnet()
    orig = np.stack([realism.face_crop(f, b) for f, b in zip(frames, boxes)])
    f_orig = realism.alexnet_features(net, orig)
    f_blur = realism.alexnet_features(net, np.stack([realism.blurred_crop(c) for c in orig]))
    kid_blur = realism.kid(f_blur, f_orig)
    rec = None
    if not args.no_identity:
        try:
            from faceanon.evaluation.identity import load_recognizer
            rec = load_recognizer()
        except Exception as e:  # noqa: BLE001 - report and go on without identity
            print(f"identity skipped: {e}", file=sys.stderr)
    e_orig = np.stack([rec.embed(f, [b])[0] for f, b in zip(frames, boxes)]) if rec else None
    e_train = training_descriptors(rec, finder) if rec else None
    hog_orig = [_hog(rec, f, b) for f, b in zip(frames, boxes)] if rec else None

    rows = []
    picks, precisions = args.pick or [PICK], args.precision or [SYNTH_PRECISION]
    configs = [("blur", None, 1, SYNTH_PRECISION), ("stranger (crude)", "stranger", 1, SYNTH_PRECISION)] + [
        (" ".join([str(w)] + ([f"pick {p}"] if len(picks) > 1 else []) + ([q] if len(precisions) > 1 else [])),
         w, p, q) for w in args.weights for p in picks for q in precisions]
    for name, w, pick, precision in configs:
        outs, t_face, n_face = [], 0.0, 0
        if w == "stranger":
            outs = [stranger_paste(f, b, frames[(i + 7) % len(frames)], boxes[(i + 7) % len(frames)])
                    for i, (f, b) in enumerate(zip(frames, boxes))]
        else:
            anon = load_anonymizer("blur" if w is None else "synth", tracking=False, device="cpu",
                                   weights_dir=None if w is None else Path(w),
                                   parts=args.parts, min_synth_px=24 if w else None, pick=pick,
                                   synth_precision=precision)
            for f in frames:
                r = anon.process(f)
                outs.append(r.frame)
                t_face += r.timings["replace"]
                n_face += len(r.regions)
        crops = np.stack([realism.face_crop(o, b) for o, b in zip(outs, boxes)])
        ratio = realism.kid(realism.alexnet_features(net, crops), f_orig) / kid_blur
        lap = np.median([realism.laplacian_variance(o, b) / max(1e-6, realism.laplacian_variance(f, b))
                         for o, f, b in zip(outs, frames, boxes)])
        row = {"name": name, "kid_ratio": ratio, "detail": lap, "ms_face": 1000 * t_face / max(1, n_face)}
        if rec:
            e = np.stack([rec.embed(o, [b])[0] for o, b in zip(outs, boxes)])
            d = np.linalg.norm(e - e_orig, axis=1)
            near = np.min(np.linalg.norm(e[:, None] - e_train[None], axis=2), axis=1)
            hog = [_hog(rec, o, b) for o, b in zip(outs, boxes)]
            found = [h for h in hog if h is not None]
            ratios = [h / o for h, o in zip(hog, hog_orig) if h is not None and o]
            row.update(id_mean=d.mean(), id_min=d.min(), id_ok=(d >= 0.6).mean(), near_min=near.min(),
                       near_ok=(near >= 0.6).mean(), found=len(found) / len(hog),
                       score_ratio=float(np.median(ratios)) if ratios else 0.0)
        rows.append(row)
        if args.save:
            args.save.mkdir(parents=True, exist_ok=True)
            grid = np.concatenate([np.concatenate(list(orig[:12]), 1), np.concatenate(list(crops[:12]), 1)], 0)
            safe = name.replace("/", "_").replace(" ", "_")
            cv2.imwrite(str(args.save / f"{safe}.png"), cv2.cvtColor(grid, cv2.COLOR_RGB2BGR))
        print(f"done {name}", file=sys.stderr)

    cols = ["name", "kid_ratio", "detail", "ms_face"] + (["found", "score_ratio", "id_mean", "id_min", "id_ok",
                                                          "near_min", "near_ok"] if rec else [])
    print("| " + " | ".join(cols) + " |")
    print("|" + "---|" * len(cols))
    for r in rows:
        print("| " + " | ".join(r[c] if c == "name" else f"{r.get(c, float('nan')):.3f}" for c in cols) + " |")
    print(f"\nKID(blur, original) = {kid_blur:.4f}; n = {len(frames)}; scale {args.scale}")
    if args.stability:
        print("\n| weights | flicker in the face box, output / input (still camera, 24 frames): held still |"
              f" talking | walking {WALK} px per frame |\n|---|---|---|---|")
        for w in args.weights:
            for q in precisions:
                still, talking, walking = (stability(frames[:args.stability], boxes[:args.stability], w, args.parts,
                                                     talk=t, precision=q, move=v)
                                           for t, v in ((False, 0.0), (True, 0.0), (False, WALK)))
                print(f"| {w}{f' {q}' if len(precisions) > 1 else ''} | {still:.3f} | {talking:.3f} | {walking:.3f} |")
    return 0


def segmentation(dataset: Path, weights_dirs) -> int:
    """mIoU of G's arg-max maps against the FaceMesh maps of a part dataset, at G's size."""
    import torch

    from faceanon import synthesis
    from faceanon.evaluation.segmentation import confusion, iou_table
    from faceanon.training.data import PartsDataset

    for w in weights_dirs:
        G, _, size = synthesis.load_generators(Path(w))
        ds = PartsDataset(dataset, size)
        cm = 0
        for i in range(len(ds)):
            img, truth = ds.load(i)
            with torch.inference_mode():
                x = torch.from_numpy(img[None]).permute(0, 3, 1, 2).float() / 127.5 - 1
                cm = cm + confusion(G(x).argmax(1)[0].numpy().astype(np.uint8), truth)
        t = iou_table(cm)
        print(f"{w}: mIoU {t['mIoU']:.3f}, pixel acc {t['pixel_acc']:.3f} on {len(ds)} faces; "
              + ", ".join(f"{k} {v:.2f}" for k, v in t.items() if k not in ("mIoU", "pixel_acc")))
    return 0


def speed(frames, weights_dirs, parts, pick: int, precisions=(SYNTH_PRECISION,), rounds: int = 6) -> int:
    """Median ms per synthesized face of the pipeline's replace stage (G, donor parts, G^s, tone,
    grain, matte) for each weights folder, synthesis engine (torch, bf16 autocast where the CPU has
    it; OpenVINO when installed) and 1 and 2 threads. Every photo is a new face, so it pays the
    picker: one recogniser embedding with ``--pick 1``, and ``pick`` more drawings with ``pick`` > 1
    (``--pick 0``: the cost of one drawing, as a tracked face's redraw). The configurations take turns over
    ``rounds`` rounds of every frame (the first round is warm-up), so a slow spell of a shared
    machine hits them all alike. ``precisions``: each OpenVINO configuration once per G / G^s
    precision (torch runs float only)."""
    import torch

    from faceanon import inference, synthesis

    engines = ("torch", "openvino") if inference.available() else ("torch",)
    anons = {}
    for w in weights_dirs:
        for engine, precision in [(e, q) for e in engines for q in (precisions if e == "openvino" else ["float"])]:
            for threads in (1, 2):
                anon = load_anonymizer("synth", tracking=False, device="cpu", weights_dir=Path(w), parts=parts,
                                       min_synth_px=24, synth_precision=precision)
                anon.synthesizer = synthesis.load_synthesizer(Path(w), parts=parts, engine=engine, threads=threads,
                                                              pick=pick, precision=precision)
                anons[w, f"{engine} {anon.synthesizer.precision}", threads] = anon
    per: dict = {}
    for rnd in range(rounds):
        for key, anon in anons.items():
            torch.set_num_threads(key[2])
            for f in frames:
                r = anon.process(f)
                if rnd and len(r.regions):
                    per.setdefault(key, []).append(1000 * r.timings["replace"] / len(r.regions))
    print(f"pick {pick}\n| weights | engine | threads | ms / face (median) |\n|---|---|---|---|")
    for (w, engine, threads), v in per.items():
        print(f"| {w} | {engine} | {threads} | {np.median(v):.1f} |")
    return 0


def stability(frames, boxes, weights_dir, parts, n_frames: int = 24, noise: float = 2.0,
              talk: bool = False, precision: str = SYNTH_PRECISION, move: float = 0.0) -> float:
    """Mean |frame t - frame t-1| inside the face box of the anonymized clip over the same of the
    input clip: each clip is one photo held still with fresh sensor noise (sigma ``noise``) per frame,
    through the tracking pipeline. 1 = the replaced face flickers exactly as much as the original.
    ``talk``: the mouth "opens" in every other frame (a band across the lower face, x 0.35-0.65 and
    y 0.72-0.82 of the box, at half brightness), so the face changes while it does not move.
    ``move``: the photo walks right by this many px per frame (sub-pixel, bilinear) over a still
    background (the photo enlarged 2x and blurred), and both clips are compared in the moving face
    box: the change that is not the face's own motion, i.e. flicker plus swim."""
    anon = load_anonymizer("synth", device="cpu", weights_dir=Path(weights_dir), parts=parts, min_synth_px=24,
                           synth_precision=precision)
    num = den = 0.0
    for k, (f, b) in enumerate(zip(frames, boxes)):
        anon.reset()
        rng = np.random.default_rng(k)
        x1, y1, x2, y2 = geometry.to_int(b)
        prev_in = prev_out = None
        h, w = f.shape[:2]
        stage = cv2.GaussianBlur(cv2.resize(f, (2 * w, 2 * h)), (0, 0), 6) if move else None
        for t in range(n_frames):
            img = f.astype(np.float32)
            if talk and t % 2:
                img[y1 + int(0.72 * (y2 - y1)):y1 + int(0.82 * (y2 - y1)),
                    x1 + int(0.35 * (x2 - x1)):x1 + int(0.65 * (x2 - x1))] *= 0.5
            dx = dy = 0
            if move:
                dx, frac = divmod(move * t, 1.0)
                dx = int(dx)
                moved = cv2.warpAffine(img, np.float32([[1, 0, frac], [0, 1, 0]]), (w, h), flags=cv2.INTER_LINEAR,
                                       borderMode=cv2.BORDER_REPLICATE)
                img = stage.astype(np.float32)
                dy = h // 4
                img[dy:dy + h, dx:dx + w] = moved
            noisy = np.clip(img + rng.normal(0, noise, img.shape), 0, 255).astype(np.uint8)
            out = anon(noisy)
            at = (slice(y1 + dy, y2 + dy), slice(x1 + dx, x2 + dx))
            cur_in, cur_out = noisy[at].astype(np.float32), out[at].astype(np.float32)
            if prev_in is not None:
                den += np.abs(cur_in - prev_in).mean()
                num += np.abs(cur_out - prev_out).mean()
            prev_in, prev_out = cur_in, cur_out
    return num / max(den, 1e-9)


def _hog(rec, frame, box):
    """dlib HOG score of the detection overlapping ``box`` most (None when none overlaps)."""
    dets = rec.detect(frame, upsample=1 if box[3] - box[1] < 100 else 0)
    if not len(dets):
        return None
    iou = geometry.iou(geometry.as_boxes(box), dets.boxes)[0]
    j = int(np.argmax(iou))
    return float(dets.scores[j]) if iou[j] > 0.3 else None


if __name__ == "__main__":
    sys.exit(main())
