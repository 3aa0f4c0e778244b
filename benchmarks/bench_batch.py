"""Folder throughput: ``faceanon DIR -o OUT --jobs N`` for several N on one folder of short clips.

    python benchmarks/bench_batch.py [--clips 8] [--frames 30] [--jobs 1,2] [--mode blur]

The clips (320x240, a real public-domain face from scikit-image panning over a photo) are made in
a temporary folder; each row runs the whole command in a fresh process (model loading included,
as a user would see it), all rows in the same run. The ratio is wall time of the first --jobs
value (the baseline, normally 1) over the row's.
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

import numpy as np  # noqa: E402

from faceanon.media import open_sink  # noqa: E402
from faceanon.types import StreamInfo  # noqa: E402


def face_clip(path: Path, n: int, seed: int) -> None:
    import cv2
    from skimage import data as skdata

    astro = cv2.resize(skdata.astronaut(), (160, 160), interpolation=cv2.INTER_AREA)
    bg = cv2.resize(skdata.coffee(), (480, 240), interpolation=cv2.INTER_AREA)
    rng = np.random.default_rng(seed)
    x0 = int(rng.integers(0, 60))
    info = StreamInfo(width=320, height=240, fps=25.0, fps_fraction="25/1")
    with open_sink(path, info) as sink:
        for i in range(n):
            f = bg[:, (i * 2) % 160:(i * 2) % 160 + 320].copy()
            x = x0 + (i % 40) * 2
            f[40:200, x:x + 160] = astro
            sink.write(np.ascontiguousarray(f))


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--clips", type=int, default=8)
    ap.add_argument("--frames", type=int, default=30)
    ap.add_argument("--jobs", default="1,2")
    ap.add_argument("--mode", default="blur")
    args = ap.parse_args()
    jobs = [int(j) for j in args.jobs.split(",")]
    with tempfile.TemporaryDirectory() as tmp:
        src = Path(tmp) / "clips"
        src.mkdir()
        for k in range(args.clips):
            face_clip(src / f"clip{k:03d}.mp4", args.frames, k)
        rows = []
        for j in jobs:
            out = Path(tmp) / f"out{j}"
            cmd = [sys.executable, "-m", "faceanon.cli", str(src), "-o", str(out), "--mode", args.mode,
                   "--jobs", str(j), "-q"]
            t = time.perf_counter()
            proc = subprocess.run(cmd, capture_output=True)
            wall = time.perf_counter() - t
            if proc.returncode != 0:
                print(proc.stderr.decode(), file=sys.stderr)
                return 1
            rows.append((j, wall))
    base = rows[0][1]
    frames = args.clips * args.frames
    print(f"{args.clips} clips x {args.frames} frames (320x240), --mode {args.mode}, {os.cpu_count()} CPUs, "
          f"load average {os.getloadavg()[0]:.1f} at the end")
    print()
    print(f"| --jobs | wall s | clips/min | frames/s | speed-up vs --jobs {jobs[0]} |")
    print("|---|---|---|---|---|")
    for j, wall in rows:
        print(f"| {j} | {wall:.1f} | {args.clips / wall * 60:.1f} | {frames / wall:.1f} | {base / wall:.2f} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
