"""What anonymization costs a robot's vision, with known truth, and what evaluation costs.

Part 1 (perception with ground truth): a moving-camera clip with real parallax and a real face
(``faceanon.evaluation.synthetic.parallax_clip``: coffee wall, gravel floor, the astronaut photo on
a panel), anonymized per frame by the pipeline in each classic mode (and synth when the generator
weights are installed). Monocular VO runs on the original (the baseline row) and on each
anonymized clip; errors are against the true camera motion and against the original's VO, and the
ratio column is the mode's translation error / the original's. ORB columns are the share of the
original's keypoints still matched inside / beyond the descriptor reach of the face regions.
With dlib installed, the mean identity distance and the leaks are shown too.

Part 2 (evaluation cost): ms per call of each measurement on a 1280x720 frame (the example clip's
size), the ORB comparison being the baseline of the ratio column.

    .venv/bin/python benchmarks/bench_eval.py [--frames 13] [--repeat 3]
"""

from __future__ import annotations

import argparse
import statistics
import tempfile
import time
from pathlib import Path

import cv2
import numpy as np
import skimage.data

from faceanon import evaluation as E
from faceanon.evaluation import identity, perception, synthetic


def _clip(n: int):
    return synthetic.parallax_clip(skimage.data.coffee(), np.dstack([skimage.data.gravel()] * 3),
                                   skimage.data.astronaut()[0:300, 100:400], n_frames=n, size=(480, 360),
                                   step=0.12, yaw_deg=1.2)


def _vo(frames, K) -> perception.Trajectory:
    vo = perception.VisualOdometry(K, stride=1)
    for f in frames:
        vo.add(f)
    return vo.trajectory


def part1(n_frames: int, recognizer) -> None:
    from faceanon import synthesis
    from faceanon.pipeline import load_anonymizer

    frames, truth, K, _ = _clip(n_frames)
    modes = ["blur", "mosaic", "solid"] + (["synth"] if synthesis.generators_installed() else [])
    base = _vo(frames, K)
    vs_truth0 = perception.compare_trajectories(truth, base)
    rows = [("original", vs_truth0, None, None, None, None, None)]
    for mode in modes:
        anon = load_anonymizer(mode, device="cpu", tracking=True)
        anon.reset()
        out, masks_ok = [], True
        with tempfile.TemporaryDirectory() as tmp:
            ev = E.ItemEvaluator(E.Pair(Path("clip"), None, "clip"), detector=anon.detector, recognizer=recognizer,
                                 options=E.EvalOptions(vo=False), out_dir=Path(tmp))
            for f in frames:
                res = anon.process(f)
                out.append(res.frame)
                ev.add(f, res.frame, result=res)
                masks_ok &= bool(res.masks)
            s = ev.summary()
        tr = _vo(out, K)
        rows.append((mode, perception.compare_trajectories(truth, tr), perception.compare_trajectories(base, tr),
                     s["orb"]["inside"]["matched_fraction"], s["orb"]["outside_far"]["matched_fraction"],
                     s["identity"]["original_vs_anonymized"]["mean"], s["leaks"]))
    print(f"Part 1: monocular VO on a {n_frames}-frame 480x360 parallax clip with a real face "
          f"({len(truth.steps)} steps)")
    print(f"{'clip':<10} {'rot err vs truth':>17} {'t err vs truth':>15} {'ratio':>6} {'rot vs orig':>12} "
          f"{'t vs orig':>10} {'ORB in':>7} {'ORB far':>8} {'mean d':>7} {'leaks':>6}")
    t0 = vs_truth0["translation_error_deg"]["median"]
    for name, vt, vo, orb_in, orb_far, d, leaks in rows:
        t = vt["translation_error_deg"]["median"]

        def f(v, w=6, p=2):
            return f"{'-':>{w}}" if v is None else f"{v:>{w}.{p}f}"

        r_o = vo and vo["rotation_error_deg"]["median"]
        t_o = vo and vo["translation_error_deg"]["median"]
        print(f"{name:<10} {f(vt['rotation_error_deg']['median'], 17)} {f(t, 15)} {f(t / t0 if t0 else None, 6)} "
              f"{f(r_o, 12)} {f(t_o, 10)} {f(orb_in, 7)} {f(orb_far, 8)} {f(d, 7, 3)} "
              f"{'-' if leaks is None else leaks:>6}")
    print("(median per-step errors in degrees; ratio = translation error vs truth / the original's)")


def _time(fn, repeat: int) -> float:
    fn()
    ts = []
    for _ in range(repeat):
        t = time.perf_counter()
        fn()
        ts.append(time.perf_counter() - t)
    return 1000 * statistics.median(ts)


def part2(repeat: int, recognizer) -> None:
    from faceanon.config import DetectionConfig
    from faceanon.detection import load_detector

    photo = skimage.data.astronaut()
    frame = np.full((720, 1280, 3), 90, np.uint8)
    frame[100:612, 300:812] = photo
    blurred = frame.copy()
    blurred[150:300, 450:600] = cv2.GaussianBlur(blurred[150:300, 450:600], (0, 0), 8)
    mask = perception.face_mask(frame.shape[:2], [[482, 158, 570, 278]], 1.3)
    det = load_detector(DetectionConfig())
    rows = [("ORB compare (2 extractions + matching)",
             _time(lambda: perception.orb_compare(frame, blurred, mask), repeat)),
            ("background pixel check", _time(lambda: perception.pixel_change(frame, blurred, ~mask), repeat)),
            ("pipeline detector (CenterFace)", _time(lambda: det.detect(frame), repeat))]
    if recognizer is not None:
        box = recognizer.detect(frame, 1).boxes
        rows += [("dlib HOG, upsample 0", _time(lambda: recognizer.detect(frame, 0), repeat)),
                 ("dlib HOG, upsample 1", _time(lambda: recognizer.detect(frame, 1), repeat)),
                 ("dlib ResNet embedding, 1 face", _time(lambda: recognizer.embed(frame, box[:1]), repeat))]
    base = rows[0][1]
    print(f"\nPart 2: evaluation cost per call on a 1280x720 frame (median of {repeat})")
    print(f"{'measurement':<40} {'ms':>9} {'ratio':>7}")
    for name, ms in rows:
        print(f"{name:<40} {ms:>9.1f} {ms / base:>7.2f}")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--frames", type=int, default=13)
    ap.add_argument("--repeat", type=int, default=3)
    args = ap.parse_args()
    recognizer = identity.load_recognizer() if identity.dlib_available() else None
    if recognizer is None:
        print("(dlib not installed: identity, leaks and HOG rows skipped)")
    part1(args.frames, recognizer)
    part2(args.repeat, recognizer)


if __name__ == "__main__":
    main()
