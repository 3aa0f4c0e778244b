"""Build ``examples/astronaut.mp4`` deterministically from scikit-image's astronaut photo.

The photo (``skimage.data.astronaut()``, Eileen Collins, NASA, public domain) is placed twice on a
larger 2400x1350 canvas - once large, once small (a face box about 29-42 px tall in the output, the
drone-footage case) - and a virtual camera pans and zooms over it: 90 frames, 1280x720, exactly
30 fps, with a 440 Hz AAC sine tone from ffmpeg's ``lavfi`` as the audio track.

    python examples/make_example.py [--out examples/astronaut.mp4] [--check]

The same inputs give the same bytes (fixed seed, fixed x264 thread count, bitexact muxing). With
``--check`` it rebuilds into a temp file and compares the sha256 with the committed clip.
"""

from __future__ import annotations

import argparse
import hashlib
import math
import subprocess
import sys
import tempfile
from pathlib import Path

import cv2
import numpy as np

W, H, FPS, N_FRAMES = 1280, 720, 30, 90
CANVAS_W, CANVAS_H = 2400, 1350
HERE = Path(__file__).resolve().parent


def _background(rng: np.random.Generator) -> np.ndarray:
    """A smooth sky-to-ground gradient with a few soft blobs (cheap to encode, not flat)."""
    y = np.linspace(0.0, 1.0, CANVAS_H, dtype=np.float32)[:, None, None]
    top = np.array([120, 165, 215], np.float32)
    bottom = np.array([70, 90, 75], np.float32)
    img = np.broadcast_to(top * (1 - y) + bottom * y, (CANVAS_H, CANVAS_W, 3)).copy()
    yy, xx = np.mgrid[0:CANVAS_H, 0:CANVAS_W].astype(np.float32)
    for _ in range(9):
        cx, cy = rng.uniform(0, CANVAS_W), rng.uniform(0, CANVAS_H)
        r = rng.uniform(80, 260)
        tint = rng.uniform(-35, 35, 3).astype(np.float32)
        img += np.exp(-((xx - cx) ** 2 + (yy - cy) ** 2) / (2 * r * r))[..., None] * tint
    return np.clip(img, 0, 255).astype(np.uint8)


def _paste_photo(canvas: np.ndarray, photo: np.ndarray, x: int, y: int, size: int) -> None:
    """Paste ``photo`` resized to ``size`` px square at (x, y) with a white border and a shadow."""
    border = max(4, size // 60)
    shadow = max(6, size // 40)
    region = canvas[y + shadow:y + size + 2 * border + shadow, x + shadow:x + size + 2 * border + shadow]
    region[:] = (region.astype(np.float32) * 0.55).astype(np.uint8)
    canvas[y:y + size + 2 * border, x:x + size + 2 * border] = 250
    canvas[y + border:y + border + size, x + border:x + border + size] = cv2.resize(
        photo, (size, size), interpolation=cv2.INTER_AREA)


def build_canvas() -> np.ndarray:
    from skimage import data

    photo = np.ascontiguousarray(data.astronaut())  # (512, 512, 3) uint8 RGB, public domain
    canvas = _background(np.random.default_rng(20240501))
    _paste_photo(canvas, photo, 1250, 250, 666)  # large: face ~180 canvas px tall
    _paste_photo(canvas, photo, 620, 690, 230)  # small: face ~60 canvas px tall
    return canvas


def camera_path(i: int) -> tuple[float, float, float]:
    """Window (centre x, centre y, width) in canvas px for frame ``i``: ease-in-out pan + zoom."""
    t = i / (N_FRAMES - 1)
    s = 0.5 - 0.5 * math.cos(math.pi * t)
    cx = 1200 + (1250 - 1200) * s
    cy = 675 + (620 - 675) * s
    w = 2200 + (1500 - 2200) * s
    return cx, cy, w


def render(canvas: np.ndarray, i: int) -> np.ndarray:
    """Frame ``i`` as (720, 1280, 3) uint8 RGB (sub-pixel accurate affine resampling)."""
    cx, cy, w = camera_path(i)
    scale = w / W  # canvas px per output px
    x0, y0 = cx - w / 2, cy - scale * H / 2
    m = np.array([[scale, 0, x0], [0, scale, y0]], np.float64)
    return cv2.warpAffine(canvas, m, (W, H), flags=cv2.INTER_LINEAR | cv2.WARP_INVERSE_MAP,
                          borderMode=cv2.BORDER_REFLECT)


def ffmpeg_exe() -> str:
    try:
        from faceanon.media import ffmpeg_exe as exe

        return exe()
    except ImportError:
        import imageio_ffmpeg

        return imageio_ffmpeg.get_ffmpeg_exe()


def build(out: Path) -> None:
    canvas = build_canvas()
    seconds = N_FRAMES / FPS
    cmd = [
        ffmpeg_exe(), "-hide_banner", "-loglevel", "error", "-nostdin", "-y",
        "-f", "rawvideo", "-pix_fmt", "rgb24", "-video_size", f"{W}x{H}", "-framerate", str(FPS), "-i", "pipe:0",
        "-f", "lavfi", "-i", f"sine=frequency=440:sample_rate=44100:duration={seconds}",
        "-map", "0:v", "-map", "1:a",
        "-vf", "scale=out_color_matrix=bt709:out_range=tv,format=yuv420p,"
               "setparams=range=tv:colorspace=bt709:color_primaries=bt709:color_trc=bt709",
        "-c:v", "libx264", "-preset", "slow", "-crf", "23", "-threads", "2", "-g", "30",
        "-af", "volume=0.25", "-c:a", "aac", "-b:a", "64k", "-ac", "1",
        "-map_metadata", "-1", "-fflags", "+bitexact", "-flags:v", "+bitexact", "-flags:a", "+bitexact",
        "-movflags", "+faststart", str(out),
    ]
    proc = subprocess.Popen(cmd, stdin=subprocess.PIPE)
    try:
        for i in range(N_FRAMES):
            proc.stdin.write(render(canvas, i).tobytes())
        proc.stdin.close()
    except BrokenPipeError:
        pass
    if proc.wait() != 0:
        raise SystemExit(f"ffmpeg failed building {out}")


def sha256(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, default=HERE / "astronaut.mp4")
    ap.add_argument("--check", action="store_true", help="rebuild to a temp file and compare sha256")
    args = ap.parse_args()
    if args.check:
        with tempfile.TemporaryDirectory() as d:
            tmp = Path(d) / "astronaut.mp4"
            build(tmp)
            same = sha256(tmp) == sha256(args.out)
            print(f"{'identical' if same else 'DIFFERENT'}: {sha256(tmp)} vs {args.out}", file=sys.stderr)
            return 0 if same else 1
    build(args.out)
    print(f"wrote {args.out} ({args.out.stat().st_size / 1e6:.2f} MB, sha256 {sha256(args.out)})", file=sys.stderr)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
