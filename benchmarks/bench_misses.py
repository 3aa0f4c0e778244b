"""The strict count: face-frames left uncovered on the pipeline's own frames, before encoding.

    .venv/bin/python benchmarks/bench_misses.py [--every 1,2,3] [--clips crowd,still,speed4,shake4]
        [--mode blur] [--keep DIR] [--workers 1] [--seeds 1,2]
    PYTHONPATH=<tree of an earlier commit> .venv/bin/python benchmarks/bench_misses.py   # that version

The clips are bench_crowd.py's (built here with its ``make_clip``, seed 0 unless ``--seeds``; never
committed; the defaults were tuned on seed 0, so seeds 1 and 2 are held out):
"crowd" (120 frames), "still" (``--speed 0.2``, 60 frames), "speed4" (``--speed 4``) and "shake4"
(``--shake 4``); "crowd300" (not in the default list) is the crowd clip at 300 frames. Each is
decoded once and run through ``pipeline.run`` in this process, as the CLI
runs it, for each ``--detect-every`` value; each output frame is compared with its decoded input
by bench_crowd's test (``anonymized``: half the inner box changed by more than 12 levels). x264's
noise no longer helps a half-covered face pass, so this is stricter than bench_crowd's recall.
It prints misses (of all placed face-frames), recall, the mean changed pixels per frame (how much
the blur covers) and CPU seconds of the run.

"outside": face-frames whose inner box lies less than 90 % inside the boxes the tool anonymized in
that frame (``FrameResult.regions``; :func:`outside`). The pixel test also fails a face that was
blurred but barely changed (a low-contrast 20-px face under its own tight box: the blur moved less
than half its inner box by 12 levels); "outside" fails only faces the tool did not cover. "both":
the face-frames that fail both tests, the surest misses.
"""

from __future__ import annotations

import argparse
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_crowd import CHANGED, anonymized, inner, make_clip  # noqa: E402

from faceanon import media, pipeline  # noqa: E402

CLIPS = {  # name: (frames, make_clip keywords)
    "crowd": (120, {}),
    "still": (60, {"speed": 0.2}),
    "speed4": (120, {"speed": 4.0}),
    "shake4": (120, {"shake": 4.0}),
    "crowd300": (300, {}),  # the length: the crowd clip's faces, 300 frames (not in the default list)
}
DEFAULT_CLIPS = "crowd,still,speed4,shake4"


INSIDE = 0.9  # share of a placed face's inner box that must lie inside the anonymized boxes


def outside(regions: np.ndarray, boxes, size: tuple[int, int]) -> list[bool]:
    """For each placed face box: less than :data:`INSIDE` of its inner box (the central 60 %, as
    bench_crowd's ``anonymized``) lies inside the union of ``regions`` ((N, 4) frame px)."""
    w, h = size
    covered = np.zeros((h, w), bool)
    for x1, y1, x2, y2 in np.round(np.asarray(regions, np.float32).reshape(-1, 4)).astype(int):
        covered[max(y1, 0):max(y2, 0), max(x1, 0):max(x2, 0)] = True
    return [float(covered[inner(box, w, h)].mean()) < INSIDE for box in boxes]


def count(frames: list[np.ndarray], truth, mode: str, every: int,
          workers: int | None = None) -> tuple[int, int, int, int, float, float]:
    """(misses, outside, both, face-frames, mean changed px per frame, CPU s) of one in-process run;
    ``workers``: frames detected at once (None: the CLI's choice; 1: the library's default)."""
    anon = pipeline.load_anonymizer(mode, detect_every=every, detect_workers=workers)
    hits: list[bool] = []
    out_of: list[bool] = []
    changed: list[int] = []

    class Sink:
        def write(self, out):
            t = len(changed)
            diff = np.abs(frames[t].astype(np.int16) - out.astype(np.int16)).max(axis=2)
            changed.append(int((diff > CHANGED).sum()))
            hits.extend(anonymized(frames[t], out, truth[t]))

    done = 0

    def progress(result) -> None:  # called once per frame, in order, before the frame is written
        nonlocal done
        out_of.extend(outside(result.regions, truth[done], frames[done].shape[1::-1]))
        done += 1

    t0 = time.process_time()
    pipeline.run(frames, anon, Sink(), progress=progress)
    both = sum(o and not hit for o, hit in zip(out_of, hits, strict=True))
    return len(hits) - sum(hits), sum(out_of), both, len(hits), float(np.mean(changed)), time.process_time() - t0


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--every", default="1,2,3", help="--detect-every values to run")
    ap.add_argument("--clips", default=DEFAULT_CLIPS, help=f"of {', '.join(CLIPS)}")
    ap.add_argument("--mode", default="blur")
    ap.add_argument("--keep", default=None, help="build the clips in this folder (reused when there)")
    ap.add_argument("--seeds", default="0",
                    help="clip seeds (make_clip's): 0 is the clips the defaults were tuned on; 1,2 held out")
    ap.add_argument("--workers", type=int, default=None,
                    help="frames detected at once (default: the CLI's; 1: load_anonymizer's default)")
    args = ap.parse_args()
    everies = [int(e) for e in args.every.split(",")]
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(args.keep or tmp)
        folder.mkdir(parents=True, exist_ok=True)
        print(f"faceanon from {Path(pipeline.__file__).parent}, mode {args.mode}, detect workers "
              f"{args.workers or 'as the CLI'}")
        print("| clip | seed | detect every | misses | outside | both | face-frames | recall | changed px per frame "
              "| CPU s |")
        print("|---|---|---|---|---|---|---|---|---|---|")
        for seed in (int(v) for v in args.seeds.split(",")):
            for name in args.clips.split(","):
                n, kw = CLIPS[name]
                path = folder / (f"{name}.mp4" if seed == 0 else f"{name}_seed{seed}.mp4")
                truth = make_clip(path, n, 12, seed=seed, **kw)  # a seed gives the same clip and boxes each time
                with media.open_source(str(path)) as src:
                    frames = list(src)
                for every in everies:
                    misses, out_of, both, total, px, cpu = count(frames, truth, args.mode, every, args.workers)
                    print(f"| {name} | {seed} | {every} | {misses} | {out_of} | {both} | {total} "
                          f"| {1 - misses / total:.4f} | {px:.0f} | {cpu:.1f} |", flush=True)


if __name__ == "__main__":
    main()
