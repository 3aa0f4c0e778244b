"""Shared pytest fixtures (media engineer owns this file; ask before changing a fixture's contract).

* ``example_clip`` (session): Path of the committed ``examples/astronaut.mp4`` (1280x720, 30 fps,
  90 frames, AAC audio, two real faces; see ``examples/README.md``).
* ``tiny_clip`` (session): a factory writing a short synthetic H.264 clip with ffmpeg's
  deterministic ``testsrc2`` pattern and returning its Path; identical arguments return the same
  file. ``tiny_clip(width=64, height=48, fps="30", frames=10, audio=False, rotation=0, ext=".mp4",
  audio_seconds=None)``: ``fps`` may be a fraction string ("30000/1001"); ``rotation`` is the
  *clockwise* display rotation stored as metadata (like phones write it, read back as
  ``StreamInfo.rotation``); ``audio`` adds a 440 Hz AAC sine track as long as the video (or
  ``audio_seconds``).
* ``pattern_frames``: a function ``(n, width=64, height=48) -> list of (H, W, 3) uint8 RGB`` frames
  of flat 8x8 colour blocks plus a moving white square (known pixels for round-trip checks).
"""

from __future__ import annotations

import subprocess
from fractions import Fraction
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[1]


def _ffmpeg() -> str:
    from faceanon.media import ffmpeg_exe

    return ffmpeg_exe()


@pytest.fixture(scope="session")
def example_clip() -> Path:
    path = ROOT / "examples" / "astronaut.mp4"
    assert path.is_file(), f"{path} is missing: run python examples/make_example.py"
    return path


@pytest.fixture(scope="session")
def tiny_clip(tmp_path_factory):
    folder = tmp_path_factory.mktemp("tiny_clips")
    made: dict[tuple, Path] = {}

    def make(width: int = 64, height: int = 48, fps: str | int | float = "30", frames: int = 10,
             audio: bool = False, rotation: int = 0, ext: str = ".mp4", audio_seconds: float | None = None) -> Path:
        key = (width, height, str(fps), frames, audio, rotation, ext, audio_seconds)
        if key in made:
            return made[key]
        name = f"clip_{width}x{height}_{str(fps).replace('/', 'o')}_{frames}_{int(audio)}_{rotation}_{audio_seconds}"
        out = folder / f"{name}{ext}"
        plain = folder / f"{name}.plain{ext}" if rotation else out
        seconds = float(frames / Fraction(str(fps)))
        cmd = [_ffmpeg(), "-hide_banner", "-loglevel", "error", "-nostdin", "-y",
               "-f", "lavfi", "-i", f"testsrc2=size={width}x{height}:rate={fps}"]
        if audio:
            cmd += ["-f", "lavfi", "-i", f"sine=frequency=440:sample_rate=44100:duration={audio_seconds or seconds}"]
        cmd += ["-map", "0:v", "-frames:v", str(frames), "-c:v", "libx264", "-preset", "ultrafast",
                "-pix_fmt", "yuv420p", "-g", "5"]
        if audio:
            cmd += ["-map", "1:a", "-c:a", "aac", "-b:a", "64k"]
        cmd += [str(plain)]
        subprocess.run(cmd, check=True)
        if rotation:
            # -display_rotation is counter-clockwise; phones' `rotate` tag (our convention) is clockwise.
            subprocess.run([_ffmpeg(), "-hide_banner", "-loglevel", "error", "-nostdin", "-y",
                            "-display_rotation", str(-rotation), "-i", str(plain), "-c", "copy", str(out)],
                           check=True)
        made[key] = out
        return out

    return make


def _pattern(i: int, width: int, height: int) -> np.ndarray:
    rng = np.random.default_rng(1234)
    bh, bw = -(-height // 8), -(-width // 8)
    blocks = rng.integers(16, 240, (bh, bw, 3), dtype=np.uint8)
    frame = np.kron(blocks, np.ones((8, 8, 1), np.uint8))[:height, :width].copy()
    x = (4 * i) % max(1, width - 8)
    frame[8:16, x:x + 8] = 255
    return frame


@pytest.fixture(scope="session")
def pattern_frames():
    def make(n: int, width: int = 64, height: int = 48) -> list[np.ndarray]:
        return [_pattern(i, width, height) for i in range(n)]

    return make


@pytest.fixture(scope="session", autouse=True)
def _one_torch_thread():
    """Tiny test networks gain nothing from threads, and OpenMP threads spinning against other
    processes on a busy 2-core machine make torch 30-60x slower (measured by the training tests)."""
    import torch

    before = torch.get_num_threads()
    torch.set_num_threads(1)
    yield
    torch.set_num_threads(before)
