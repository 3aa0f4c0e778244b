"""Peak memory of one large frame size (default 4000x3000, a drone still-camera size) through faceanon.

    python benchmarks/bench_memory.py [--size 4000x3000] [--frames 4] [--modes blur]

Writes a short clip of that size (a real public-domain face pasted on a photo), then runs, each in
its own subprocess so each peak is its own: "copy" (decode + encode only, the media layer's
floor), every mode with the default detection, and every mode with ``--detect-size 1920``. Prints
one table: peak RSS of the Python process and of its largest ffmpeg child, and seconds per frame.
"""

from __future__ import annotations

import argparse
import json
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path


def make_clip(path: Path, width: int, height: int, n: int) -> None:
    import cv2
    from skimage import data

    from faceanon import media
    from faceanon.types import StreamInfo

    side = min(width, height) * 2 // 5
    face = cv2.resize(data.astronaut(), (side, side))
    bg = cv2.resize(data.coffee(), (width, height))
    with media.open_sink(path, StreamInfo(width, height, 10.0, "10")) as sink:
        for i in range(n):
            frame = bg.copy()
            x = width // 4 + i * 8
            frame[height // 4:height // 4 + side, x:x + side] = face
            sink.write(frame)


def worker(clip: str, mode: str, detect_size: int | None) -> dict:
    from faceanon import media, pipeline

    anonymizer = None
    if mode != "copy":
        anonymizer = pipeline.load_anonymizer(mode, device="cpu", detect_size=detect_size)
    t0 = time.perf_counter()
    with tempfile.TemporaryDirectory() as tmp:
        with media.open_source(clip) as src:
            timeline = getattr(src, "timeline", None)
            with media.open_sink(Path(tmp) / "out.mp4", src.info,
                                 **({} if timeline is None else {"timeline": timeline})) as sink:
                n = 0
                for frame in src:
                    sink.write(anonymizer.process(frame).frame if anonymizer is not None else frame)
                    n += 1
    return {"s_per_frame": (time.perf_counter() - t0) / max(n, 1),
            "rss_mb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024,
            "ffmpeg_mb": resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024}


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--size", default="4000x3000")
    ap.add_argument("--frames", type=int, default=4)
    ap.add_argument("--modes", default="blur")
    ap.add_argument("--worker", nargs=3, help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.worker:
        clip, mode, ds = args.worker
        print(json.dumps(worker(clip, mode, int(ds) if ds != "-" else None)))
        return
    w, h = (int(v) for v in args.size.split("x"))
    with tempfile.TemporaryDirectory() as tmp:
        clip = Path(tmp) / "big.mp4"
        make_clip(clip, w, h, args.frames)
        configs = [("copy", "-")] + [(m, "-") for m in args.modes.split(",")] + [(m, "1920") for m in
                                                                                  args.modes.split(",")]
        print(f"{w}x{h}, {args.frames} frames; frame = {w * h * 3 / 2**20:.0f} MiB RGB")
        print("| run | detect size | RSS MB | ffmpeg MB | s/frame |")
        print("|---|---|---|---|---|")
        for mode, ds in configs:
            proc = subprocess.run([sys.executable, __file__, "--worker", str(clip), mode, ds], capture_output=True,
                                  text=True)
            if proc.returncode != 0:
                print(f"| {mode} | {ds} | failed: {proc.stderr.strip().splitlines()[-1:]} | | |")
                continue
            r = json.loads(proc.stdout.strip().splitlines()[-1])
            label = "full" if ds == "-" else ds
            print(f"| {mode} | {'-' if mode == 'copy' else label} | {r['rss_mb']:.0f} | {r['ffmpeg_mb']:.0f} | "
                  f"{r['s_per_frame']:.2f} |")


if __name__ == "__main__":
    main()
