"""Frame sources: video files, images, cameras, stream URLs and stdin, as RGB uint8 frames.

Every source is an iterable of :data:`faceanon.types.Frame` (fresh ``(H, W, 3)`` uint8 RGB arrays,
upright: rotation metadata is applied by the decoder) with ``.info`` (:class:`StreamInfo`),
``.close()`` and context-manager support. Iteration may stop early; ``close()`` (also on garbage
collection and interpreter exit) kills and reaps the ffmpeg child. BGR/YUV never leave this module.
"""

from __future__ import annotations

import os
import subprocess
import sys
import threading
import weakref
from collections.abc import Iterator
from fractions import Fraction
from pathlib import Path
from typing import BinaryIO

import numpy as np

from faceanon.errors import ConfigError, InputError
from faceanon.media.ffmpeg import FfmpegProcess, fraction_str, probe, snap_fps
from faceanon.media.paths import classify
from faceanon.types import Frame, StreamInfo

OPEN_TIMEOUT = {"video": 60.0, "camera": 20.0, "stream": 30.0, "pipe": 60.0}
"""Seconds to wait for ffmpeg's first frame before giving up on a source (InputError)."""


class FrameSource:
    """Base: ``for frame in source`` yields RGB uint8 frames; ``source.info`` says what they are."""

    info: StreamInfo

    def __iter__(self) -> Iterator[Frame]:  # pragma: no cover - abstract
        raise NotImplementedError

    def close(self) -> None:
        """Release the source (kill and reap its ffmpeg child). Idempotent."""

    def __enter__(self) -> FrameSource:
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    def __repr__(self) -> str:
        i = self.info
        return f"<{type(self).__name__} {i.source!r} {i.width}x{i.height} @ {i.fps_fraction} fps>"


# ---------------------------------------------------------------------------------------------------
# ffmpeg-decoded sources (files, cameras, URLs, y4m on stdin)


class FfmpegSource(FrameSource):
    """Frames decoded by an ffmpeg child writing raw rgb24 to a pipe.

    ``input_args`` are ffmpeg's arguments up to and including ``-i SRC``. The constructor waits
    until ffmpeg has opened the input and printed its output stream (so size and rate are known),
    or raises :class:`InputError` with ffmpeg's own reason. With ``from_header`` the rate, rotation,
    audio and duration in ``info`` are replaced by what ffmpeg's stream dump says.
    """

    def __init__(self, input_args: list[str], info: StreamInfo, *, stdin=subprocess.DEVNULL,
                 feeder: BinaryIO | None = None, name: str = "", timeout: float = 60.0,
                 from_header: bool = False):
        self._name = name or info.source
        args = [*input_args, "-map", "0:v:0", "-an", "-sn", "-dn", "-fps_mode", "passthrough",
                "-f", "rawvideo", "-pix_fmt", "rgb24", "pipe:1"]
        if feeder is None and stdin is subprocess.DEVNULL:
            args = ["-nostdin", *args]
        args = ["-nostats", "-loglevel", "info", *args]
        self._proc = FfmpegProcess(args, stdin=subprocess.PIPE if feeder is not None else stdin,
                                   stdout=subprocess.PIPE)
        self._finalizer = weakref.finalize(self, self._proc.kill)
        self._feeder = None
        if feeder is not None:
            self._feeder = threading.Thread(target=_feed, args=(feeder, self._proc.proc.stdin),
                                            name="stdin-feeder", daemon=True)
            self._feeder.start()
        self._started = False
        self._closed = False
        if not self._proc.header_ready.wait(timeout):
            self.close()
            raise InputError(f"input {self._name}: no frame after {timeout:.0f} s (is it sending video?)")
        h = self._proc.header()
        if h.out_width is None:
            try:
                self._proc.wait(timeout=5)
            except subprocess.TimeoutExpired:
                pass
            err = self._proc.error()
            self.close()
            raise InputError(f"input {self._name}: {_explain(err)}")
        self.info = _replace(info, width=h.out_width, height=h.out_height)
        rate = h.fps or h.tbr
        if from_header and rate:
            # Cameras, URLs, forced formats: what ffmpeg says is all that is known.
            fr = snap_fps(rate)
            self.info = _replace(self.info, fps=float(fr), fps_fraction=fraction_str(fr), rotation=h.rotation,
                                 has_audio=bool(h.audio_codecs), duration=h.duration)
        self._frame_bytes = h.out_width * h.out_height * 3

    def __iter__(self) -> Iterator[Frame]:
        if self._started:
            raise RuntimeError(f"{self._name}: a video source can be iterated only once")
        self._started = True
        return self._frames()

    def _frames(self) -> Iterator[Frame]:
        w, h = self.info.width, self.info.height
        out = self._proc.proc.stdout
        n = 0
        while not self._closed:
            frame = np.empty((h, w, 3), np.uint8)
            view = memoryview(frame).cast("B")
            got = 0
            try:
                while got < self._frame_bytes:
                    k = out.readinto(view[got:])
                    if not k:
                        break
                    got += k
            except (OSError, ValueError):  # closed under us by close()
                if self._closed:
                    return
                raise
            if got < self._frame_bytes:
                break
            n += 1
            yield frame
        if self._closed:
            return
        rc = self._proc.wait(timeout=30)
        if rc != 0 and not self._proc.killed:
            err = self._proc.error()
            self.close()
            raise InputError(f"input {self._name}: decoding stopped after {n} frames: {_explain(err)}")
        self.close()
        if n == 0:
            raise InputError(f"input {self._name}: no frames could be decoded")

    def close(self) -> None:
        self._closed = True
        self._finalizer()


def _feed(src: BinaryIO, dst: BinaryIO) -> None:
    """Copy ``src`` into ffmpeg's stdin until EOF (then close it, so ffmpeg sees the end)."""
    read = getattr(src, "read1", src.read)
    try:
        while True:
            chunk = read(1 << 20)
            if not chunk:
                break
            dst.write(chunk)
    except (OSError, ValueError):  # ffmpeg gone (killed by close) or src closed
        pass
    finally:
        try:
            dst.close()
        except OSError:
            pass


def _explain(err: str) -> str:
    low = err.lower()
    if "matches no streams" in low:
        return "no video stream"
    if "invalid data found" in low or "moov atom not found" in low:
        return f"not a video ffmpeg can read ({err})"
    if "nothing was written" in low or "output file is empty" in low:
        return "no frames could be decoded"
    return err


def _replace(info: StreamInfo, **kw) -> StreamInfo:
    from dataclasses import replace

    return replace(info, **kw)


def _info(width=0, height=0, fps: Fraction = Fraction(30), **kw) -> StreamInfo:
    return StreamInfo(width=width, height=height, fps=float(fps), fps_fraction=fraction_str(fps), **kw)


def _check_is_file(p: Path, path: str) -> None:
    """InputError unless ``p`` exists and is not a folder (``path`` is how the user wrote it)."""
    if not p.exists():
        raise InputError(f"input {path}: no such file")
    if p.is_dir():
        raise InputError(f"input {path}: is a folder, expected a video or image file")


def _open_video(path: str, allow_damaged: bool = False) -> FrameSource:
    p = Path(path)
    _check_is_file(p, path)
    try:
        size = p.stat().st_size
        with open(p, "rb"):
            pass
    except OSError as e:
        raise InputError(f"input {path}: cannot read it ({e.strerror or e})") from None
    if size == 0:
        raise InputError(f"input {path}: file is empty (0 bytes)")
    pr = probe(p)
    if not pr.ok:
        raise InputError(f"input {path}: {pr.error}")
    if pr.n_frames == 0:
        raise InputError(f"input {path}: the video has no frames")
    if pr.damage and not allow_damaged:
        why = pr.damage.rstrip(".")
        raise InputError(f"input {path}: truncated or corrupt ({why}); about {pr.n_frames} frames are readable")
    h = pr.header
    info = _info(fps=pr.fps or Fraction(30), n_frames=pr.n_frames, duration=pr.duration,
                 rotation=h.rotation, has_audio=bool(h.audio_codecs), source=str(path), kind="video",
                 extra={"codec": h.video_codec, "audio_codecs": list(h.audio_codecs),
                        "coded_size": (h.width, h.height), "container_duration": h.duration})
    return FfmpegSource(["-i", str(p)], info, name=str(path), timeout=OPEN_TIMEOUT["video"])


# ---------------------------------------------------------------------------------------------------
# images


class ImageSource(FrameSource):
    """One still image as one frame (OpenCV decode, EXIF orientation applied, gray/alpha -> RGB)."""

    def __init__(self, path: str):
        p = Path(path)
        _check_is_file(p, path)
        try:
            data = np.fromfile(p, dtype=np.uint8)
        except OSError as e:
            raise InputError(f"input {path}: cannot read it ({e.strerror or e})") from None
        if data.size == 0:
            raise InputError(f"input {path}: file is empty (0 bytes)")
        import cv2

        bgr = cv2.imdecode(data, cv2.IMREAD_COLOR)
        if bgr is None:
            raise InputError(f"input {path}: not an image OpenCV can read")
        self._frame = np.ascontiguousarray(cv2.cvtColor(bgr, cv2.COLOR_BGR2RGB))
        h, w = self._frame.shape[:2]
        self.info = _info(w, h, Fraction(1), n_frames=1, duration=None, source=str(path), kind="image")

    def __iter__(self) -> Iterator[Frame]:
        yield self._frame.copy()


# ---------------------------------------------------------------------------------------------------
# stdin


class RawPipeSource(FrameSource):
    """Raw rgb24 frames of a given size read from a binary stream (no ffmpeg involved)."""

    def __init__(self, stream: BinaryIO, width: int, height: int, fps: Fraction, prefix: bytes = b"",
                 name: str = "stdin"):
        self._stream = stream
        self._prefix = prefix
        self._name = name
        self._started = False
        self.info = _info(width, height, fps, source=name, kind="pipe")

    def __iter__(self) -> Iterator[Frame]:
        if self._started:
            raise RuntimeError("stdin can be iterated only once")
        self._started = True
        return self._frames()

    def _frames(self) -> Iterator[Frame]:
        w, h = self.info.width, self.info.height
        nbytes = w * h * 3
        n = 0
        pending = self._prefix
        self._prefix = b""
        while True:
            frame = np.empty((h, w, 3), np.uint8)
            view = memoryview(frame).cast("B")
            got = len(pending)
            view[:got] = pending
            pending = b""
            while got < nbytes:
                k = self._stream.readinto(view[got:]) if hasattr(self._stream, "readinto") else None
                if k is None:  # a stream without readinto
                    chunk = self._stream.read(nbytes - got)
                    k = len(chunk)
                    view[got:got + k] = chunk
                if not k:
                    break
                got += k
            if got == 0:
                break
            if got < nbytes:
                raise InputError(f"input {self._name}: ended inside a frame ({got} of {nbytes} bytes for "
                                 f"{w}x{h} rgb24) — is --size right?")
            n += 1
            yield frame
        if n == 0:
            raise InputError(f"input {self._name}: no frames (empty input)")


def _parse_y4m_header(line: bytes) -> tuple[int, int, Fraction]:
    fields = line.decode("ascii", "replace").split()
    w = h = None
    fps = Fraction(25)
    for f in fields[1:]:
        if f[0] == "W":
            w = int(f[1:])
        elif f[0] == "H":
            h = int(f[1:])
        elif f[0] == "F" and ":" in f:
            num, den = f[1:].split(":")
            if int(num) > 0 and int(den) > 0:
                fps = Fraction(int(num), int(den))
    if not w or not h:
        raise ValueError("no W/H")
    return w, h, fps


def _read_header_line(stream: BinaryIO, limit: int = 1024) -> bytes:
    buf = bytearray()
    while len(buf) < limit:
        c = stream.read(1)
        if not c:
            break
        buf += c
        if c == b"\n":
            break
    return bytes(buf)


def _open_stdin(stream: BinaryIO | None, size, fps, input_format) -> FrameSource:
    if stream is None:
        if sys.stdin is None or sys.stdin.isatty():
            raise InputError("input stdin: is a terminal; pipe frames in (y4m, or raw rgb24 with --size/--fps)")
        stream = sys.stdin.buffer
    fmt = (input_format or "").lower()
    if fmt not in ("", "y4m", "yuv4mpegpipe", "raw", "rawvideo", "rgb24"):
        raise ConfigError(f"stdin format {input_format!r}: use y4m or raw")
    if fmt in ("raw", "rawvideo", "rgb24"):
        head = b""
    else:
        head = stream.read(9)
        while 0 < len(head) < 9:  # a pipe may deliver fewer bytes than asked
            more = stream.read(9 - len(head))
            if not more:
                break
            head += more
    if head == b"YUV4MPEG2":
        line = head + _read_header_line(stream)
        try:
            w, h, rate = _parse_y4m_header(line)
        except (ValueError, IndexError):
            raise InputError(f"input stdin: bad y4m header {line[:80]!r}") from None
        info = _info(w, h, snap_fps(rate) if rate else Fraction(25), source="stdin", kind="pipe",
                     extra={"format": "y4m"})
        feeder = _Prefixed(line, stream)
        return FfmpegSource(["-f", "yuv4mpegpipe", "-i", "pipe:0"], info, feeder=feeder, name="stdin (y4m)",
                            timeout=OPEN_TIMEOUT["pipe"])
    if fmt in ("y4m", "yuv4mpegpipe"):
        raise InputError("input stdin: not y4m (no YUV4MPEG2 header)")
    if not size or not fps:
        if fmt in ("raw", "rawvideo", "rgb24"):
            raise InputError("input stdin: raw rgb24 frames need --size WxH and --fps N")
        if not head:
            raise InputError("input stdin: no data")
        raise InputError("input stdin: not y4m; for raw rgb24 frames give --size WxH and --fps N")
    w, h = _check_size(size)
    return RawPipeSource(stream, w, h, _check_fps(fps), prefix=head)


class _Prefixed:
    """A read-only stream: ``prefix`` bytes, then ``stream`` (the y4m header we already consumed)."""

    def __init__(self, prefix: bytes, stream: BinaryIO):
        self._prefix = prefix
        self._stream = stream

    def read(self, n: int = -1) -> bytes:
        if self._prefix:
            out, self._prefix = self._prefix, b""
            return out
        read1 = getattr(self._stream, "read1", None)
        return read1(n) if read1 is not None else self._stream.read(n)


def _check_size(size) -> tuple[int, int]:
    if isinstance(size, str):
        try:
            w, h = (int(v) for v in size.lower().split("x"))
        except ValueError:
            raise ConfigError(f"size {size!r}: expected WxH, e.g. 1280x720") from None
    else:
        w, h = (int(v) for v in size)
    if w <= 0 or h <= 0:
        raise ConfigError(f"size {w}x{h}: width and height must be positive")
    return w, h


def _check_fps(fps) -> Fraction:
    try:
        value = Fraction(str(fps)) if not isinstance(fps, Fraction) else fps
    except (ValueError, ZeroDivisionError):
        raise ConfigError(f"fps {fps!r}: expected a number or a fraction like 30000/1001") from None
    if value <= 0:
        raise ConfigError(f"fps {fps!r}: must be positive")
    return snap_fps(value)


# ---------------------------------------------------------------------------------------------------
# cameras and URLs


def camera_device(spec: str) -> str:
    """``cam:N`` -> ``/dev/videoN`` (Linux) or ``N`` (macOS avfoundation); ``/dev/videoN`` unchanged."""
    if spec.startswith("cam:"):
        index = spec[4:]
        return index if sys.platform == "darwin" else f"/dev/video{index}"
    return spec


def _open_camera(spec: str, size, fps, input_format) -> FrameSource:
    dev = camera_device(spec)
    opts: list[str] = []
    if fps:
        opts += ["-framerate", fraction_str(_check_fps(fps))]
    if size:
        w, h = _check_size(size)
        opts += ["-video_size", f"{w}x{h}"]
    if sys.platform == "darwin":
        args = ["-f", "avfoundation", *opts, "-i", f"{dev}:none"]
    elif sys.platform.startswith("linux"):
        p = Path(dev)
        if not p.exists():
            raise InputError(f"input {spec}: camera {dev} not found (no such device)")
        if not os.access(dev, os.R_OK):
            raise InputError(f"input {spec}: camera {dev} is not readable (permission denied; "
                             "is the user in group 'video'?)")
        if input_format:
            opts += ["-input_format", input_format]
        args = ["-f", "v4l2", *opts, "-i", dev]
    else:
        raise InputError(f"input {spec}: cameras are supported on Linux (v4l2) and macOS only")
    info = _info(fps=_check_fps(fps) if fps else Fraction(30), source=spec, kind="camera")
    return FfmpegSource(args, info, name=spec, timeout=OPEN_TIMEOUT["camera"], from_header=not fps)


def _open_url(url: str, size, fps, input_format) -> FrameSource:
    if size or fps:
        raise ConfigError("--size/--fps describe raw stdin or ask a camera; a stream URL says its own")
    args = []
    if input_format:
        args += ["-f", input_format]
    if url.lower().startswith(("rtsp://", "rtsps://")):
        args += ["-rtsp_transport", "tcp"]
    args += ["-i", url]
    info = _info(source=url, kind="stream")
    return FfmpegSource(args, info, name=url, timeout=OPEN_TIMEOUT["stream"], from_header=True)


# ---------------------------------------------------------------------------------------------------


def open_source(spec: str | os.PathLike, *, size=None, fps=None, input_format: str | None = None,
                stdin: BinaryIO | None = None, allow_damaged: bool = False) -> FrameSource:
    """Open any input faceanon takes; frames come out RGB uint8, upright.

    ``spec``: a video file (anything ffmpeg decodes; rotation metadata applied and recorded in
    ``info.rotation``; ``info.n_frames``/``fps_fraction``/``duration`` exact from a demux pass), an
    image file (one frame), ``cam:N`` or ``/dev/videoN`` (v4l2), a stream URL (rtsp/http(s)/udp/...),
    or ``-`` for stdin (``stdin`` may pass another binary stream): y4m is recognised by its
    ``YUV4MPEG2`` header, anything else is raw rgb24 and needs ``size`` (``(W, H)`` or ``"WxH"``)
    and ``fps`` (number or ``"30000/1001"``).

    ``size``/``fps``/``input_format`` (v4l2 ``-input_format``, e.g. ``mjpeg``) are capture requests
    for cameras; ``input_format`` forces ffmpeg's demuxer for URLs and ``y4m``/``raw`` for stdin.
    Giving ``size``/``fps`` for a file or URL is a :class:`ConfigError`.

    Raises :class:`InputError` (one line naming the input) for a missing, empty, unreadable,
    corrupt or frameless input, a missing camera, an unreachable URL. A video file whose demux pass
    reports truncation or corrupt packets is refused too unless ``allow_damaged`` (then the frames
    that decode are delivered).
    """
    s = os.fspath(spec)
    kind = classify(s)
    if kind == "stdin":
        return _open_stdin(stdin, size, fps, input_format)
    if kind == "camera":
        return _open_camera(s, size, fps, input_format)
    if kind == "url":
        return _open_url(s, size, fps, input_format)
    if size or fps:
        raise ConfigError(f"--size/--fps apply to raw stdin and cameras, not to the file {s}")
    if kind == "dir":
        raise InputError(f"input {s}: is a folder, expected a video or image file")
    if s.startswith("file://"):
        s = s[len("file://"):]
    if kind == "image":
        return ImageSource(s)
    if input_format:
        return _open_forced(s, input_format)
    return _open_video(s, allow_damaged)


def _open_forced(path: str, input_format: str) -> FrameSource:
    if not Path(path).exists():
        raise InputError(f"input {path}: no such file")
    fmt = input_format.lower()
    if fmt in ("raw", "rawvideo", "rgb24"):
        raise ConfigError(f"input format {input_format!r} applies to stdin ('-'), not to the file {path}")
    input_format = {"y4m": "yuv4mpegpipe"}.get(fmt, input_format)
    info = _info(source=path, kind="video")
    return FfmpegSource(["-f", input_format, "-i", path], info, name=path, timeout=OPEN_TIMEOUT["video"],
                        from_header=True)
