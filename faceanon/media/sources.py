"""Frame sources: video files, images, cameras, stream URLs and stdin, as RGB uint8 frames.

Every source is an iterable of :data:`faceanon.types.Frame` (fresh ``(H, W, 3)`` uint8 RGB arrays,
upright: rotation metadata is applied by the decoder) with ``.info`` (:class:`StreamInfo`),
``.close()`` and context-manager support. Iteration may stop early; ``close()`` (also on garbage
collection and interpreter exit) kills and reaps the ffmpeg child. BGR/YUV never leave this module.
"""

from __future__ import annotations

import os
import re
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
from faceanon.media.ffmpeg import FfmpegProcess, explain, fraction_str, probe, snap_fps
from faceanon.media.paths import classify
from faceanon.types import Frame, StreamInfo

OPEN_TIMEOUT = {"video": 60.0, "camera": 20.0, "stream": 30.0, "pipe": 60.0}
"""Seconds to wait for ffmpeg's first frame before giving up on a source (InputError)."""


_SHOWINFO_RE = re.compile(r"\bn:\s*\d+\s+pts:\s*(-?\d+)\s.*?\bduration:\s*(-?\d+)")


class Timeline:
    """Each delivered frame's own presentation timestamp and duration, in units of ``time_base``
    (as the decoder gives them: the container's start time is already subtracted)."""

    def __init__(self, time_base: Fraction):
        self.time_base = time_base
        self.pts: list[int] = []
        self.durations: list[int] = []

    def append(self, pts: int, duration: int) -> None:
        self.pts.append(pts)
        self.durations.append(duration)

    def __len__(self) -> int:
        return len(self.pts)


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
                 from_header: bool = False, timed: bool = False, expected_pts: list[int] | None = None,
                 strict: bool = False, video_map: str = "0:v:0"):
        self._name = name or info.source
        self._strict = strict
        self.timeline: Timeline | None = None
        self._decoded: list[tuple[int, int]] = []  # (pts, duration) per decoded frame, from showinfo
        self._decoded_cv = threading.Condition()
        self._stderr_done = False
        self._concealed = self._corrupt = 0
        self._expected = expected_pts
        # frames the decoder lost (repeated in their place) and frames it decoded with errors
        self.damaged_missing = 0
        vf: list[str] = []
        if timed:
            tb = info.extra.get("time_base")
            self.timeline = Timeline(Fraction(tb) if tb else Fraction(1, 90000))
            vf = ["-vf", "showinfo=checksum=0"]  # one log line per frame: its own pts and duration
        args = [*input_args, "-map", video_map, "-an", "-sn", "-dn", *vf, "-fps_mode", "passthrough",
                "-f", "rawvideo", "-pix_fmt", "rgb24", "pipe:1"]
        if feeder is None and stdin is subprocess.DEVNULL:
            args = ["-nostdin", *args]
        args = ["-nostats", "-loglevel", "info", *args]
        self._proc = FfmpegProcess(args, stdin=subprocess.PIPE if feeder is not None else stdin,
                                   stdout=subprocess.PIPE, on_line=self._on_line)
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
            raise InputError(f"input {self._name}: {explain(err, self._proc.tail)}")
        self.info = _replace(info, width=h.out_width, height=h.out_height)
        rate = h.fps or h.tbr
        if from_header and rate:
            # Cameras, URLs, forced formats: what ffmpeg says is all that is known.
            fr = snap_fps(rate)
            self.info = _replace(self.info, fps=float(fr), fps_fraction=fraction_str(fr), rotation=h.rotation,
                                 has_audio=bool(h.audio_codecs), duration=h.duration)
        self._frame_bytes = h.out_width * h.out_height * 3

    @property
    def damaged(self) -> int:
        """Frames that were damaged so far: lost by the decoder (each replaced by a repeat of the
        frame before it, at its own timestamp) or decoded with errors (concealed)."""
        return self.damaged_missing + max(self._concealed, self._corrupt)

    def _on_line(self, line: str | None) -> bool:
        if line is None:
            with self._decoded_cv:
                self._stderr_done = True
                self._decoded_cv.notify_all()
            return True
        if line.startswith("[Parsed_showinfo"):
            m = _SHOWINFO_RE.search(line)
            if m:
                with self._decoded_cv:
                    self._decoded.append((int(m.group(1)), int(m.group(2))))
                    self._decoded_cv.notify_all()
            return True
        low = line.lower()
        if "concealing" in low and "errors" in low:
            self._concealed += 1
        elif "corrupt decoded frame" in low:
            self._corrupt += 1
        return False

    def _decoded_time(self, i: int) -> tuple[int, int] | None:
        """(pts, duration) of decoded frame ``i``: its showinfo line precedes the frame's bytes."""
        with self._decoded_cv:
            self._decoded_cv.wait_for(lambda: len(self._decoded) > i or self._stderr_done, timeout=10)
            return self._decoded[i] if len(self._decoded) > i else None

    def __iter__(self) -> Iterator[Frame]:
        if self._started:
            raise RuntimeError(f"{self._name}: a video source can be iterated only once")
        self._started = True
        frames = self._frames()
        return frames if self.timeline is None else self._timed(frames)

    def _timed(self, frames: Iterator[Frame]) -> Iterator[Frame]:
        """Record each frame's own timestamp in ``timeline``; where the decoder lost frames (pts
        the demuxer listed but no decoded frame has), repeat the previous frame at their pts so the
        output keeps the input's frame count and timing."""
        tl = self.timeline
        expected = self._expected or []
        known = set(expected)
        nxt = 0  # index into expected of the next pts not yet delivered
        prev: np.ndarray | None = None
        last_pts = None
        for i, frame in enumerate(frames):
            t = self._decoded_time(i)
            if t is None:  # no showinfo line (should not happen): continue at the last duration
                d = tl.durations[-1] if tl.durations else 1
                t = ((last_pts + d) if last_pts is not None else 0, d)
            pts, dur = t
            if expected and pts not in known:
                expected = []  # the decoder's timeline does not match the demuxer's: no gap filling
            if expected:
                while nxt < len(expected) and expected[nxt] < pts:
                    self._check_strict("a frame could not be decoded")
                    filler = prev if prev is not None else frame
                    tl.append(expected[nxt], expected[nxt + 1] - expected[nxt] if nxt + 1 < len(expected) else dur)
                    self.damaged_missing += 1
                    yield filler.copy()
                    nxt += 1
                if nxt < len(expected) and expected[nxt] == pts:
                    nxt += 1
            if self._strict and self.damaged:
                self._check_strict("damaged frames")
            tl.append(pts, dur)
            last_pts = pts
            prev = frame
            yield frame
        if self._strict and self.damaged:
            self._check_strict("damaged frames")
        if expected and prev is not None:
            while nxt < len(expected):
                self._check_strict("a frame could not be decoded")
                tl.append(expected[nxt], tl.durations[-1])
                self.damaged_missing += 1
                yield prev.copy()
                nxt += 1

    def _check_strict(self, what: str) -> None:
        if self._strict:
            self.close()
            raise InputError(f"input {self._name}: {what} (--strict refuses damaged input)")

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
            raise InputError(f"input {self._name}: decoding stopped after {n} frames: "
                             f"{explain(err, self._proc.tail)}")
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


def _open_video(path: str, strict: bool = False, stream: int = 0) -> FrameSource:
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
    pr = probe(p, stream=stream)
    if not pr.ok:
        raise InputError(f"input {path}: {pr.error}")
    if pr.n_frames == 0:
        raise InputError(f"input {path}: the video has no frames")
    if pr.damage and strict:
        why = pr.damage.rstrip(".")
        raise InputError(f"input {path}: truncated or corrupt ({why}); about {pr.n_frames} frames are readable "
                         "(--strict refuses damaged input)")
    h = pr.header
    # Drones record wide + zoom or thermal as separate streams: video_streams says how many there
    # are (the caller opens each with ``stream=N``; none may be dropped in silence).
    extra = {"codec": h.video_codec, "audio_codecs": list(h.audio_codecs), "coded_size": (h.width, h.height),
             "container_duration": h.duration, "damage": pr.damage, "video_streams": h.n_video,
             "stream": stream}
    timed = pr.time_base is not None
    if timed:
        extra["time_base"] = str(pr.time_base)
    info = _info(fps=pr.fps or Fraction(30), n_frames=pr.n_frames, duration=pr.duration,
                 rotation=h.rotation, has_audio=bool(h.audio_codecs), source=str(path), kind="video", extra=extra)
    name = str(path) if stream == 0 else f"{path} (video stream {stream})"
    return FfmpegSource(["-i", str(p)], info, name=name, timeout=OPEN_TIMEOUT["video"], timed=timed,
                        expected_pts=pr.pts or None, strict=strict, video_map=f"0:V:{stream}")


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
    w, h = parse_size(size)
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


def parse_size(size) -> tuple[int, int]:
    """``"1280x720"`` or ``(1280, 720)`` -> ``(1280, 720)``; :class:`ConfigError` (one line) unless
    both are positive integers."""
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
        w, h = parse_size(size)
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
                stdin: BinaryIO | None = None, strict: bool = False, stream: int = 0) -> FrameSource:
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
    corrupt or frameless input, a missing camera, an unreachable URL.

    A video file may hold several video streams (``info.extra["video_streams"]``); ``stream=N``
    opens the N-th (not counting cover art), 0 by default.

    Video files: frames keep their own timestamps (``source.timeline``, filled as frames are
    delivered, for the sink). A damaged file (truncated, corrupt packets) delivers every frame that
    decodes; a frame the decoder loses is replaced by a repeat of the frame before it at the lost
    frame's own timestamp, so frame count and timing stay the input's; ``source.damaged`` counts
    lost and concealed frames. With ``strict`` a damaged file raises :class:`InputError` instead
    (at open, or at the first damaged frame).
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
    return _open_video(s, strict, stream)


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
