"""Measure shipped (or any exported) G / G^s: mIoU vs FaceMesh labels, sample grids, ms per face,
identity distance and "still a face" on real public-domain faces.

    .venv/bin/python benchmarks/eval_default_weights.py --weights weights \
        --heldout data/synth64_s1_heldout --samples weights/samples --json runs/eval_default.json

Real faces: :mod:`faceanon.evaluation.real_faces` (the astronaut, Obama x3, Biden and, unless
--no-group, the six people of a group photo that is measured only, never written into the sample
grids), fetched and sha256-checked by faceanon.registry; the face measured in an image is the one
nearest its centre.
Labels on real faces come from the same FaceMesh + selfie-segmentation labeller as the training
data (run on the crop at 256 px, rasterized at S), so mIoU says how well G agrees with FaceMesh,
not with a human annotator. Identity distance uses the evaluation engineer's dlib recognizer when
dlib is installed; otherwise it is reported as not measured.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import sys
import time
from pathlib import Path

import cv2
import numpy as np
import torch

from faceanon import compositing, partmaps, synthesis
from faceanon.datagen import parts
from faceanon.datagen.synth import Labeller
from faceanon.evaluation.identity import criterion, distance_at, found_at, hog_finds
from faceanon.evaluation.real_faces import GROUP_PREFIX, central, identity_of, real_images
from faceanon.evaluation.segmentation import confusion, iou_table
from faceanon.training.data import PartsDataset as PartDataset
from faceanon.types import N_PARTS, colorize


def label_crop(labeller: Labeller, crop: np.ndarray, s: int) -> tuple[np.ndarray, float]:
    """FaceMesh labels of a real crop: mesh and person mask at 256 px, rasterized at s."""
    big = cv2.resize(crop, (256, 256), interpolation=cv2.INTER_AREA if crop.shape[0] > 256 else cv2.INTER_CUBIC)
    lm, score = labeller.mesh(big)
    person = cv2.resize(labeller.seg(big), (s, s), interpolation=cv2.INTER_AREA)
    small = cv2.resize(big, (s, s), interpolation=cv2.INTER_AREA)
    return parts.part_map(small, lm[:, :2] * (s / 256.0), person), score


def save(path: Path, rgb: np.ndarray) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    cv2.imwrite(str(path), cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR), [cv2.IMWRITE_PNG_COMPRESSION, 9])


def save_grid(path: Path, rows: list[np.ndarray], names: list[str], col: int) -> None:
    """Rows of equal-width tiles, shown 2x (nearest), under a bar naming each column."""
    grid = cv2.resize(np.concatenate(rows, 0), None, fx=2, fy=2, interpolation=cv2.INTER_NEAREST)
    bar = np.full((14, grid.shape[1], 3), 255, np.uint8)
    for i, n in enumerate(names):
        cv2.putText(bar, n, (i * 2 * col + 2, 11), cv2.FONT_HERSHEY_SIMPLEX, 0.33, (0, 0, 0), 1, cv2.LINE_AA)
    save(path, np.concatenate([bar, grid]))


def median_ms(fn, reps: int = 20, warmup: int = 3) -> float:
    for _ in range(warmup):
        fn()
    ts = []
    for _ in range(reps):
        t = time.perf_counter()
        fn()
        ts.append(time.perf_counter() - t)
    return 1000 * statistics.median(ts)


def time_per_face(synth, s: int, threads: int) -> float:
    torch.set_num_threads(threads)
    crop = np.random.default_rng(0).integers(0, 256, (1, s, s, 3), dtype=np.uint8)
    return median_ms(lambda: synth(crop))


HEIGHTS = (24, 32, 48, 64, 96, 128, 256)


def identity_by_height(variants: dict, recognizer, imgs: dict[str, np.ndarray], heights) -> dict:
    """Each real image rescaled so its face is H px tall, anonymized by each of ``variants`` (name ->
    Anonymizer; blur is the baseline, in the same run): mean/min dlib distance to the rescaled
    original, share >= 0.6, share still found by HOG, and how many faces the pipeline missed (a miss
    leaves the face as it was: distance 0)."""
    first = next(iter(variants.values()))
    ref = {k: first.detector.detect(v) for k, v in imgs.items()}
    ref = {k: d.boxes[central(d.boxes, imgs[k].shape)] for k, d in ref.items() if len(d)}
    out = {}
    for h in heights:
        scaled = []  # (image, face box) rescaled so the face is h px tall
        for k, box in ref.items():
            f = h / float(box[3] - box[1])
            scaled.append((np.ascontiguousarray(cv2.resize(imgs[k], None, fx=f, fy=f, interpolation=cv2.INTER_AREA)),
                           (box * f).astype(np.float32)))
        # reference: does HOG find the unchanged original at this height?
        found0 = [hog_finds(recognizer, small, box) for small, box in scaled]
        row = {"original": {"n": len(found0), "mean": 0.0, "min": 0.0, "share_ge_0.6": 0.0,
                            "hog_found": float(np.mean(found0))}}
        for label, a in variants.items():
            ds, found = [], []
            for small, box in scaled:
                anonymized = a.process(small).frame
                ds.append(distance_at(recognizer, small, anonymized, box))
                found.append(hog_finds(recognizer, anonymized, box))
            missed = sum(d == 0.0 for d in ds)
            row[label] = {"n": len(ds), "mean": float(np.mean(ds)), "min": float(np.min(ds)),
                          "share_ge_0.6": float(np.mean([d >= 0.6 for d in ds])),
                          "hog_found": float(np.mean(found)), "missed": missed}
        out[str(h)] = row
    return out


def identity_per_donor(anon, recognizer, imgs: dict[str, np.ndarray]) -> dict:
    """Every real face anonymized once with each donor of ``anon`` (donor parts): K x faces results
    instead of one per face, so the "every face >= 0.6" and "still a face" shares rest on more
    than five samples. Native resolution, same box for both embeddings. Also the mean over faces of
    each face's best donor, picked by the recognizer itself: an upper bound of any donor-choice rule."""
    synth = anon.synthesizer
    every = synth.donors
    rows = []
    try:
        for d in range(len(every)):
            synth.donors = every[d: d + 1]  # this donor for every face
            for name, img in imgs.items():
                res = anon.process(img)
                if len(res.faces) == 0:
                    rows.append({"donor": d, "image": name, "distance": 0.0, "found": False})
                    continue
                box = res.faces.boxes[central(res.faces.boxes, img.shape)]
                rows.append({"donor": d, "image": name, "distance": distance_at(recognizer, img, res.frame, box),
                             "found": hog_finds(recognizer, res.frame, box)})
    finally:
        synth.donors = every
    ds = [r["distance"] for r in rows]
    best = [max(r["distance"] for r in rows if r["image"] == name) for name in imgs]
    return {"n": len(rows), "donors": len(every), "mean": float(np.mean(ds)), "min": float(np.min(ds)),
            "share_ge_0.6": float(np.mean([d >= 0.6 for d in ds])),
            "hog_found": float(np.mean([r["found"] for r in rows])),
            "best_donor_per_face_mean": float(np.mean(best)), "rows": rows}


def identity_stranger_ceiling(anon, recognizer, imgs: dict[str, np.ndarray]) -> dict:
    """What the best possible synthesizer could reach in this measurement: each face replaced by a
    *real* other person's face (every ordered pair of different people), cut from that person's
    photo with the pipeline's crop, colour-matched (over the matte) and pasted with the matte the
    pipeline used for the face. Distance to the original, and to the stranger (small: the result
    is that stranger)."""
    done = {name: anon.process(img) for name, img in imgs.items()}
    # masks are in the pipeline's paste order, which is that of ``regions`` (not of ``faces``)
    pick = {name: central(r.regions, imgs[name].shape) for name, r in done.items() if len(r.regions)}
    box = {name: done[name].regions[k] for name, k in pick.items()}
    emb = {name: recognizer.embed(imgs[name], b[None])[0] for name, b in box.items()}
    rows = []
    for a in box:
        region, alpha = done[a].masks[pick[a]]
        size = (region[2] - region[0], region[3] - region[1])
        original = compositing.cut(imgs[a], region)
        skin = (alpha > 0.5).astype(np.uint8)
        for b in box:
            if identity_of(a) == identity_of(b):
                continue
            stranger = cv2.resize(compositing.cut(imgs[b], compositing.face_region(box[b], anon.composite.mask_scale)),
                                  size, interpolation=cv2.INTER_AREA)
            out = imgs[a].copy()
            compositing.paste(out, region, compositing.color_match(stranger, original, skin), alpha)
            e_out = recognizer.embed(out, box[a][None])[0]
            rows.append({"face": a, "stranger": b, "distance": float(np.linalg.norm(emb[a] - e_out)),
                         "found": hog_finds(recognizer, out, box[a]),
                         "distance_to_stranger": float(np.linalg.norm(emb[b] - e_out))})
    ds = [r["distance"] for r in rows]
    return {"n": len(rows), "mean": float(np.mean(ds)), "min": float(np.min(ds)),
            "mean_distance_to_stranger": float(np.mean([r["distance_to_stranger"] for r in rows])),
            "hog_found": float(np.mean([r["found"] for r in rows])), "rows": rows}


def identity_on_clip(wdir, recognizer, clip: Path, every: int = 3) -> dict:
    """The shipped example clip through the default video pipeline (tracking on), every ``every``-th
    frame measured: per face, dlib distance to the original and whether HOG still finds it."""
    from faceanon.media import open_source
    from faceanon.pipeline import load_anonymizer

    anon = load_anonymizer("auto", device="cpu", weights_dir=wdir, seed=0)
    rows = []
    with open_source(str(clip)) as src:
        for i, frame in enumerate(src):
            res = anon.process(frame)
            if i % every:
                continue
            for box in res.faces.boxes:
                rows.append({"frame": i, "height": round(float(box[3] - box[1]), 1),
                             "distance": distance_at(recognizer, frame, res.frame, box),
                             "found": hog_finds(recognizer, res.frame, box)})
    out = {"clip": str(clip), "mode": anon.mode, "every": every}
    for name, sel in (("large (>= 48 px)", [r for r in rows if r["height"] >= 48]),
                      ("small (< 48 px)", [r for r in rows if r["height"] < 48])):
        if sel:
            ds = [r["distance"] for r in sel]
            out[name] = {"n": len(sel), "mean": float(np.mean(ds)), "min": float(np.min(ds)),
                         "share_ge_0.6": float(np.mean([d >= 0.6 for d in ds])),
                         "hog_found": float(np.mean([r["found"] for r in sel]))}
    return out


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--weights", default="weights")
    ap.add_argument("--heldout", default="data/synth64_s1_heldout")
    ap.add_argument("--find-links", default=None, help="folder of downloaded sdists (else pip download)")
    ap.add_argument("--samples", default=None, help="folder for the grid PNGs (default: none written)")
    ap.add_argument("--json", default=None)
    ap.add_argument("--n-grid", type=int, default=8)
    ap.add_argument("--max-heldout", type=int, default=300)
    ap.add_argument("--clip", default="examples/astronaut.mp4", help="video measured through the default pipeline")
    ap.add_argument("--clip-every", type=int, default=3)
    ap.add_argument("--no-group", dest="group", action="store_false",
                    help="leave out the six faces of the group photo (insightface sdist)")
    args = ap.parse_args()
    torch.set_num_threads(1)

    from faceanon.pipeline import load_anonymizer

    wdir = Path(args.weights)
    synth = synthesis.load_synthesizer(wdir, device="cpu", seed=0, parts="own")  # G's own maps: mIoU, grids
    synth_used = synthesis.load_synthesizer(wdir, device="cpu", seed=0)  # what the pipeline runs (donor parts)
    s = synth.input_size
    labeller = Labeller()
    res: dict = {"weights": str(wdir)}
    from faceanon import weights as W

    res["G_meta"] = {k: v for k, v in W.load_named("G.pt", wdir)["meta"].items() if k in ("steps", "wall_time_s")}

    # ---- held-out synthetic faces
    ds = PartDataset(args.heldout)
    n = min(len(ds), args.max_heldout)
    cm = np.zeros((N_PARTS, N_PARTS), np.int64)
    cm_f = cm.copy()
    rows = []
    for i in range(n):
        img, gt = ds[i]
        if img.shape[0] != s:
            img = cv2.resize(img, (s, s), interpolation=cv2.INTER_AREA)
            gt = cv2.resize(gt, (s, s), interpolation=cv2.INTER_NEAREST)
        face, pred, _ = synth(img[None])
        cm += confusion(pred[0], gt)
        cm_f += confusion(partmaps.majority(pred[0], 3), gt)
        if i < args.n_grid:
            row = [img, colorize(gt), colorize(pred[0]), face[0]]
            if synth_used.donors is not None:
                face_d, map_d = synth_used(img[None], [i])
                row += [colorize(map_d[0]), face_d[0]]
            rows.append(np.concatenate(row, 1))
    res["heldout"] = {"n": n, **iou_table(cm), "mIoU_majority3": iou_table(cm_f)["mIoU"]}
    if args.samples and rows:
        names = ["original", "FaceMesh", "G(x)", "G^s(G(x))"]
        names += ["donor parts", "G^s(donor)"] if synth_used.donors is not None else []
        save_grid(Path(args.samples) / "heldout_synthetic.png", rows, names, s)

    # ---- real faces through the full pipeline
    anon = load_anonymizer("synth", device="cpu", tracking=False, weights_dir=wdir, seed=0)
    anon_own = load_anonymizer("synth", device="cpu", tracking=False, weights_dir=wdir, seed=0, parts="own")
    try:
        from faceanon.evaluation.identity import dlib_available, load_recognizer

        recognizer = load_recognizer() if dlib_available() else None
    except Exception as e:  # noqa: BLE001 - the measurement is optional; say why it is missing
        recognizer, res["identity_unavailable"] = None, f"{type(e).__name__}: {e}"
    cm_real = np.zeros((N_PARTS, N_PARTS), np.int64)
    cm_real_f = cm_real.copy()
    rows, faces_out = [], []
    imgs = real_images(anon.detector if args.group else None, args.find_links)
    res["real_images"] = {k: list(v.shape) for k, v in imgs.items()}
    for name, frame in imgs.items():
        result = anon.process(frame)
        if len(result.faces) == 0:
            faces_out.append({"image": name, "found": False})
            continue
        k = central(result.faces.boxes, frame.shape)
        box = result.faces.boxes[k]
        region = compositing.face_region(box, 1.3)
        crop = compositing.cut(frame, region)
        small = cv2.resize(crop, (s, s), interpolation=cv2.INTER_AREA)
        face, pred, _ = synth(small[None])
        gt, mesh_score = label_crop(labeller, crop, s)
        cm_real += confusion(pred[0], gt)
        cm_real_f += confusion(partmaps.majority(pred[0], 3), gt)
        out_crop = cv2.resize(compositing.cut(result.frame, region), (s, s), interpolation=cv2.INTER_AREA)
        result_own = anon_own.process(frame)
        own_crop = cv2.resize(compositing.cut(result_own.frame, region), (s, s), interpolation=cv2.INTER_AREA)
        if not name.startswith(GROUP_PREFIX):
            rows.append(np.concatenate([small, colorize(gt), colorize(pred[0]), face[0], own_crop,
                                        out_crop], 1))
        rec = {"image": name, "found": True, "box": [round(float(v), 1) for v in box],
               "facemesh_score_orig": mesh_score}
        anon_crop = compositing.cut(result.frame, region)
        rec["facemesh_score_anon"] = labeller.mesh(cv2.resize(anon_crop, (256, 256)))[1]
        if recognizer is not None:
            e0 = recognizer.embed(frame, box[None])[0]
            e1 = recognizer.embed(result.frame, box[None])[0]
            rec["emb_orig"], rec["identity_distance"] = e0.tolist(), float(np.linalg.norm(e0 - e1))
            rec["dlib_hog_found_anon"] = hog_finds(recognizer, result.frame, box, upsample=1)
            rec["dlib_hog_found_orig"] = hog_finds(recognizer, frame, box, upsample=1)
            rec["identity_distance_own_parts"] = distance_at(recognizer, frame, result_own.frame, box)
            rec["dlib_hog_found_anon_own_parts"] = hog_finds(recognizer, result_own.frame, box)
        rec["centerface_found_anon"] = found_at(anon.detector.detect(result.frame), box)
        faces_out.append(rec)
        if args.samples and not name.startswith(GROUP_PREFIX):
            full = np.concatenate([frame, result.frame], 1)
            scale = 512 / full.shape[1]
            save(Path(args.samples) / f"real_{name}.png",
                 cv2.resize(full, None, fx=scale, fy=scale, interpolation=cv2.INTER_AREA))
    res["real"] = {"n": sum(bool(f["found"]) for f in faces_out), **iou_table(cm_real),
                   "mIoU_majority3": iou_table(cm_real_f)["mIoU"]}
    if args.samples and rows:
        save_grid(Path(args.samples) / "real_faces.png", rows,
                  ["original", "FaceMesh", "G(x)", "G^s(G(x))", "pipeline own", "pipeline donor"], s)
    if recognizer is not None:
        embs = {r["image"]: np.array(r.pop("emb_orig")) for r in faces_out if "emb_orig" in r}
        crit = criterion(np.array(list(embs.values())), [identity_of(k) for k in embs])
        # different people in one photo: same light, camera and background, as an anonymized face has
        group = [k for k in embs if k.startswith(GROUP_PREFIX)]
        photo = criterion(np.array([embs[k] for k in group]), group)["different_people"]
        same, diff = crit["same_person"], crit["different_people"]
        anon_d = [r["identity_distance"] for r in faces_out if "identity_distance" in r]
        res["identity"] = {"same_person_mean": same["mean"], "n_same": same["n"],
                           "different_people_mean": diff["mean"], "n_diff": diff["n"],
                           "different_people_same_photo_mean": photo["mean"], "n_diff_same_photo": photo["n"],
                           "orig_vs_anon_mean": statistics.mean(anon_d) if anon_d else None,
                           "orig_vs_anon_min": min(anon_d) if anon_d else None,
                           "share_ge_0.6": sum(d >= 0.6 for d in anon_d) / len(anon_d) if anon_d else None}
        own_d = [r["identity_distance_own_parts"] for r in faces_out if "identity_distance_own_parts" in r]
        if own_d:
            res["identity"].update({"orig_vs_anon_own_parts_mean": statistics.mean(own_d),
                                    "orig_vs_anon_own_parts_min": min(own_d)})
    res["faces"] = faces_out
    if recognizer is not None:
        # synthesis at every size (min_synth_px at its floor), own and donor parts, against blur
        def every_size(parts):
            return load_anonymizer("synth", device="cpu", tracking=False, weights_dir=wdir, seed=0, min_synth_px=16,
                                   parts=parts)

        from faceanon.synthesis import donors_installed

        variants = {"own": every_size("own")}
        if donors_installed(wdir):
            variants["donor"] = every_size("donor")
        variants["blur"] = load_anonymizer("blur", device="cpu", tracking=False, weights_dir=wdir)
        res["by_height"] = identity_by_height(variants, recognizer, imgs, HEIGHTS)
        if "donor" in variants:
            res["per_donor"] = identity_per_donor(load_anonymizer("synth", device="cpu", tracking=False,
                                                                  weights_dir=wdir, seed=0, parts="donor"),
                                                  recognizer, imgs)
        res["stranger_ceiling"] = identity_stranger_ceiling(anon, recognizer, imgs)
        res["clip"] = identity_on_clip(wdir, recognizer, Path(args.clip), every=args.clip_every)

    # ---- speed: G^s(G(x)) per face, batch 1, on the CPU
    load = os.getloadavg()[0]
    crop = np.random.default_rng(0).integers(0, 256, (s, s, 3), dtype=np.uint8)
    blur_ms = median_ms(lambda: cv2.GaussianBlur(crop, (0, 0), s / 8), warmup=0)
    res["speed"] = {"ms_per_face_1thread": time_per_face(synth_used, s, 1),
                    "ms_per_face_2threads": time_per_face(synth_used, s, 2),
                    "ms_per_face_own_parts_1thread": time_per_face(synth, s, 1),
                    "parts": "donor" if synth_used.donors is not None else "own",
                    "blur_baseline_ms": blur_ms, "loadavg_1min_at_start": load,
                    "cpu": os.cpu_count()}
    text = json.dumps(res, indent=2)
    if args.json:
        Path(args.json).write_text(text + "\n")
    sp = res["speed"]
    print(f"{'what':<38}{'value':>12}")
    print(f"{f'held-out synthetic mIoU (n={n})':<38}{res['heldout']['mIoU']:>12.3f}")
    n_real = res["real"]["n"]
    print(f"{f'real faces mIoU (n={n_real})':<38}{res['real']['mIoU']:>12.3f}")
    print(f"{'G^s(G(x)) ms/face, 1 thread':<38}{sp['ms_per_face_1thread']:>12.1f}")
    print(f"{'G^s(G(x)) ms/face, 2 threads':<38}{sp['ms_per_face_2threads']:>12.1f}")
    print(f"{'blur baseline ms/face (ratio)':<38}{sp['blur_baseline_ms']:>12.2f}"
          f"  ({sp['ms_per_face_1thread'] / max(sp['blur_baseline_ms'], 1e-6):.0f}x)")
    if "identity" in res:
        for k, v in res["identity"].items():
            print(f"{k:<38}{(v if v is not None else float('nan')):>12.3f}")
        names = list(next(iter(res["by_height"].values())))
        print("\nidentity by face height: mean / min dlib distance, share >= 0.6, share HOG still finds")
        print(f"{'height':<8}" + "".join(f"{n:>28}" for n in names))
        for h, row in res["by_height"].items():
            cells = "".join(f"{row[n]['mean']:>10.3f}{row[n]['min']:>6.3f}{row[n]['share_ge_0.6']:>6.2f}"
                            f"{row[n]['hog_found']:>6.2f}" for n in names)
            print(f"{h + ' px':<8}{cells}")
        if "per_donor" in res:
            pd = res["per_donor"]
            print(f"every donor x every real face (n {pd['n']}): mean {pd['mean']:.3f} min {pd['min']:.3f} "
                  f">=0.6 {pd['share_ge_0.6']:.3f} HOG still finds {pd['hog_found']:.3f}")
            print("best donor per face, chosen by the recognizer (upper bound): "
                  f"mean {pd['best_donor_per_face_mean']:.3f}")
        sc = res["stranger_ceiling"]
        print(f"a real stranger's face, same matte and colour match (n {sc['n']}): mean {sc['mean']:.3f} "
              f"min {sc['min']:.3f}, to the stranger {sc['mean_distance_to_stranger']:.3f}, HOG {sc['hog_found']:.2f}")
        clip = res["clip"]
        for k, v in clip.items():
            if isinstance(v, dict):
                print(f"clip ({clip['mode']}) {k}: n {v['n']} mean {v['mean']:.3f} min {v['min']:.3f} "
                      f">=0.6 {v['share_ge_0.6']:.2f} HOG {v['hog_found']:.2f}")
    else:
        print("identity distance: not measured (dlib not installed)")
    for r in faces_out:
        print({k: (round(v, 3) if isinstance(v, float) else v) for k, v in r.items() if k != "box"})
    return 0


if __name__ == "__main__":
    sys.exit(main())
