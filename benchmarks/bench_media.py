"""Media edge speed: decode and encode fps at 720p on the example clip, vs. ffmpeg alone.

    python benchmarks/bench_media.py [--clip examples/astronaut.mp4] [--repeat 3]

Rows (best of ``--repeat``; the clip is 90 frames of 1280x720):
  ffmpeg decode -> null          ffmpeg alone, no pipe (the ceiling for decoding)
  faceanon decode (open_source)  frames into Python as RGB arrays through the rawvideo pipe
  ffmpeg transcode (x264)        ffmpeg alone, decode + libx264 veryfast crf 18 (the ceiling)
  faceanon encode (open_sink)    RGB arrays already in memory -> libx264 veryfast crf 18 MP4
  faceanon decode+encode         open_source -> open_sink, what `--mode` none would cost
The ratio column is fps relative to the ffmpeg-alone row of the same kind.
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

from faceanon.media import ffmpeg_exe, open_sink, open_source  # noqa: E402


def best(fn, repeat: int) -> float:
    times = []
    for _ in range(repeat):
        t = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t)
    return min(times)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--clip", type=Path, default=ROOT / "examples" / "astronaut.mp4")
    ap.add_argument("--repeat", type=int, default=3)
    args = ap.parse_args()
    clip = args.clip
    with open_source(clip) as src:
        info = src.info
        frames = list(src)
    n = len(frames)
    tmp = Path(tempfile.mkdtemp())
    out = tmp / "out.mp4"
    ff = [ffmpeg_exe(), "-hide_banner", "-loglevel", "error", "-nostdin", "-y"]

    def ff_decode():
        subprocess.run([*ff, "-i", str(clip), "-map", "0:v:0", "-f", "null", "-"], check=True)

    def ff_transcode():
        subprocess.run([*ff, "-i", str(clip), "-map", "0:v:0", "-map", "0:a?", "-c:v", "libx264", "-preset",
                        "veryfast", "-crf", "18", "-pix_fmt", "yuv420p", "-c:a", "copy", str(out)], check=True)

    def py_decode():
        with open_source(clip) as s:
            k = sum(1 for _ in s)
        assert k == n

    def py_encode():
        with open_sink(out, info, audio_from=clip) as sink:
            for f in frames:
                sink.write(f)

    def py_both():
        with open_source(clip) as s, open_sink(out, s.info, audio_from=clip) as sink:
            for f in s:
                sink.write(f)

    rows = [("ffmpeg decode -> null", ff_decode, None), ("faceanon decode (open_source)", py_decode, 0),
            ("ffmpeg transcode (x264)", ff_transcode, None), ("faceanon encode (open_sink)", py_encode, 2),
            ("faceanon decode+encode", py_both, 2)]
    results = []
    for _name, fn, _ in rows:
        results.append(n / best(fn, args.repeat))
    print(f"clip {clip.name}: {info.width}x{info.height}, {n} frames @ {info.fps_fraction} fps; "
          f"{os.cpu_count()} CPUs; best of {args.repeat}")
    print(f"{'stage':32s} {'fps':>8s} {'ratio':>7s}")
    for (name, _, base), fps in zip(rows, results, strict=True):
        ratio = "" if base is None else f"{fps / results[base]:.2f}"
        print(f"{name:32s} {fps:8.1f} {ratio:>7s}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
