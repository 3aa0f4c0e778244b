"""The ffmpeg child process: locating the binary, probing streams, running and reaping it.

faceanon drives one real ffmpeg through pipes: imageio-ffmpeg's static binary
(``imageio_ffmpeg.get_ffmpeg_exe()``, which also honours ``IMAGEIO_FFMPEG_EXE``), else an ``ffmpeg``
on PATH. ffprobe is not shipped with imageio-ffmpeg, so stream facts come from ffmpeg itself:

* the stream header ffmpeg prints to stderr on ``-i`` (duration, codecs, size, fps, the display
  matrix "rotation of X degrees", audio streams), parsed by :func:`parse_header`;
* for files, one demux-only pass ``-map 0:V:N -c copy -f framecrc -`` (no decoding: it reads the
  file at disk speed) whose per-packet lines give the exact number of video frames and their
  timestamps, hence the exact average frame rate (``30000/1001`` stays ``30000/1001``).

Every child is started in its own session/process group, so a terminal Ctrl-C (SIGINT to the
foreground group) reaches only Python; Python then kills the children it owns (sources) or aborts
them (sinks). That makes "Ctrl-C leaves no output file" race-free: an ffmpeg decoder can never see
the SIGINT first, end early, and make a truncated video look finished.
"""

from __future__ import annotations

import collections
import os
import re
import shutil
import subprocess
import threading
from dataclasses import dataclass, field
from fractions import Fraction
from functools import lru_cache

try:
    import fcntl
except ImportError:  # Windows
    fcntl = None

from faceanon.errors import FaceanonError


@lru_cache(maxsize=1)
def ffmpeg_exe() -> str:
    """Path of the ffmpeg binary (imageio-ffmpeg's static build, else ``ffmpeg`` on PATH)."""
    try:
        import imageio_ffmpeg

        return imageio_ffmpeg.get_ffmpeg_exe()
    except Exception:  # not installed, or no binary for this platform
        found = shutil.which("ffmpeg")
        if found:
            return found
    raise FaceanonError("ffmpeg not found: install imageio-ffmpeg (pip install imageio-ffmpeg) or put ffmpeg on PATH")


# ---------------------------------------------------------------------------------------------------
# frame rates


_NTSC_BASES = (24, 30, 48, 60, 72, 96, 120, 240)


def snap_fps(value: float | Fraction, rel_tol: float = 3e-4) -> Fraction:
    """The frame rate as an exact fraction, snapped to the rate it was meant to be.

    ffmpeg prints rates rounded to 2 decimals (``29.97``, ``23.98``) and averaged timestamps are
    slightly off; both snap to integers or to the NTSC rates ``N*1000/1001`` within ``rel_tol``.
    Anything else becomes the nearest fraction with a denominator up to 1001.
    """
    value = Fraction(value)
    if value <= 0:
        raise ValueError(f"frame rate must be positive, got {float(value)}")
    nearest = Fraction(round(value))
    if nearest and abs(value - nearest) <= rel_tol * value:
        return nearest
    for base in _NTSC_BASES:
        cand = Fraction(base * 1000, 1001)
        if abs(value - cand) <= rel_tol * value:
            return cand
    halves = Fraction(round(value * 2), 2)
    if halves and abs(value - halves) <= rel_tol * value:
        return halves
    return value.limit_denominator(1001)


def fraction_str(fps: Fraction) -> str:
    """``Fraction(30000, 1001)`` -> ``"30000/1001"``, ``Fraction(30)`` -> ``"30"`` (ffmpeg syntax)."""
    return str(fps.numerator) if fps.denominator == 1 else f"{fps.numerator}/{fps.denominator}"


def _parse_rate(text: str) -> float | None:
    """ffmpeg's printed rate (``29.97``, ``30``, ``1k``) as a float."""
    try:
        if text.endswith("k"):
            return float(text[:-1]) * 1000
        return float(text)
    except ValueError:
        return None


# ---------------------------------------------------------------------------------------------------
# stderr header parsing


@dataclass
class Header:
    """What ffmpeg's stderr stream dump says about input #0 and output #0 (None = not printed)."""

    duration: float | None = None
    video_codec: str | None = None
    width: int | None = None
    height: int | None = None
    fps: float | None = None  # the "fps" field (average frame rate)
    tbr: float | None = None  # the "tbr" field (base frame rate)
    rotation: int = 0  # display rotation, clockwise degrees (the legacy `rotate` tag convention)
    audio_codecs: list[str] = field(default_factory=list)
    out_width: int | None = None  # size of output #0's first stream (after autorotate / scaling)
    out_height: int | None = None
    n_video: int = 0  # video streams of input #0 that are not attached pictures (cover art)
    start: float | None = None  # the container's start time (seconds), which ffmpeg subtracts


_STREAM_RE = re.compile(r"^\s*Stream #(\d+):(\d+)\S*: (Video|Audio|Subtitle|Data|Attachment): ([\w-]+)")
_SIZE_RE = re.compile(r", (\d{1,5})x(\d{1,5})[\s,\]]")
_FPS_RE = re.compile(r"([\d.]+k?) fps")
_TBR_RE = re.compile(r"([\d.]+k?) tbr")
_DUR_RE = re.compile(r"Duration: (\d+):(\d\d):(\d\d(?:\.\d+)?)")
_ROT_RE = re.compile(r"rotation of (-?[\d.]+) degrees", re.IGNORECASE)
_START_RE = re.compile(r"start: (-?\d+(?:\.\d+)?)")


def parse_header(lines: list[str], video_index: int = 0) -> Header:
    """Parse ffmpeg's ``Input #0`` / ``Output #0`` stream dump (stderr lines, loglevel info).

    Only video stream ``video_index`` of input #0 (counting streams that are not attached pictures,
    i.e. cover art: ffmpeg's ``0:V:N``) counts; every audio stream of input #0 is listed in
    ``audio_codecs``; ``n_video`` counts the video streams.
    """
    h = Header()
    section = None  # "in" | "out"
    in_video = False  # inside the chosen video stream's block (for its side data)
    have_video = False
    have_out = False
    for line in lines:
        if line.startswith("Input #"):
            section = "in" if line.startswith("Input #0") else None
            in_video = False
            continue
        if line.startswith("Output #"):
            section = "out" if line.startswith("Output #0") else None
            in_video = False
            continue
        if section is None:
            continue
        m = _STREAM_RE.match(line)
        if m:
            in_video = False
            kind, codec = m.group(3), m.group(4)
            if section == "in":
                if kind == "Audio":
                    h.audio_codecs.append(codec)
                elif kind == "Video" and "(attached pic)" not in line:
                    h.n_video += 1
                    if have_video or h.n_video - 1 != video_index:
                        continue
                    have_video = in_video = True
                    h.video_codec = codec
                    s = _SIZE_RE.search(line)
                    if s:
                        h.width, h.height = int(s.group(1)), int(s.group(2))
                    f = _FPS_RE.search(line)
                    h.fps = _parse_rate(f.group(1)) if f else None
                    t = _TBR_RE.search(line)
                    h.tbr = _parse_rate(t.group(1)) if t else None
            elif section == "out" and kind == "Video" and not have_out:
                have_out = True
                s = _SIZE_RE.search(line)
                if s:
                    h.out_width, h.out_height = int(s.group(1)), int(s.group(2))
            continue
        if section == "in":
            d = _DUR_RE.search(line)
            if d and h.duration is None:
                h.duration = int(d.group(1)) * 3600 + int(d.group(2)) * 60 + float(d.group(3))
            st = _START_RE.search(line) if line.lstrip().startswith("Duration:") else None
            if st and h.start is None:
                h.start = float(st.group(1))
            if in_video:
                r = _ROT_RE.search(line)
                if r:
                    # ffmpeg reports the display matrix counter-clockwise; the `rotate` tag and
                    # phones speak clockwise. rotate=90 <-> "rotation of -90.00 degrees".
                    h.rotation = int(round(-float(r.group(1)))) % 360
    return h


_NOISE_PREFIXES = ("frame=", "size=", "video:", "Press [q]", "Stream mapping", "  Stream #", "Input #",
                   "Output #", "  Metadata", "  Duration", "Side data", "    ")
_ERROR_WORDS = ("error", "invalid", "no such", "permission", "denied", "no space", "not found", "unable",
                "could not", "cannot", "failed", "unknown", "not supported", "incorrect", "does not",
                "timed out", "refused", "broken pipe", "matches no streams", "unrecognized")
_ADDR_RE = re.compile(r"^(\[[^\]]*@ 0x[0-9a-f]+\]\s*)+")
# ffmpeg's follow-up lines that repeat that something failed without saying what.
_GENERIC = ("error opening input", "error opening output", "conversion failed", "error while opening encoder",
            "nothing was written", "error closing", "error parsing options", "task finished with error",
            "terminating thread with return code", "error sending frames to consumers", "could not open encoder",
            "error selecting an encoder", "error while filtering", "error while decoding", "exiting normally",
            "to ignore this, add a trailing", "failed to set value")


def meaningful_error(lines: list[str] | collections.deque) -> str:
    """The line of ffmpeg's stderr most worth showing a user, without ``[mov @ 0x..]`` prefixes.

    Among the last dozen error lines, the first that is not one of ffmpeg's generic follow-ups
    ("Error opening input files: ...", "Task finished with error code ...") - that is the line that
    says what failed; else the last error line; else the last non-progress line.
    """
    cleaned = [_ADDR_RE.sub("", ln).strip() for ln in lines]
    cleaned = [ln for ln in cleaned if ln and not ln.startswith(_NOISE_PREFIXES)]
    errs = [ln for ln in cleaned if any(w in ln.lower() for w in _ERROR_WORDS)]
    if errs:
        specific = [ln for ln in errs[-12:] if not ln.lower().startswith(_GENERIC)]
        return specific[0] if specific else errs[-1]
    return cleaned[-1] if cleaned else "ffmpeg failed without a message"


# ---------------------------------------------------------------------------------------------------
# child processes


def _session_kwargs() -> dict:
    # Own session/process group: the terminal's SIGINT goes to Python only (see module docstring).
    if os.name == "nt":
        return {"creationflags": subprocess.CREATE_NEW_PROCESS_GROUP}
    return {"start_new_session": True}


def _grow_pipe(pipe, size: int = 1 << 20) -> None:
    # A frame is megabytes; a 1 MiB pipe (Linux's unprivileged maximum) instead of 64 KiB means
    # far fewer wake-ups per frame. Best effort: other platforms keep their default.
    if pipe is None or fcntl is None or not hasattr(fcntl, "F_SETPIPE_SZ"):
        return
    try:
        fcntl.fcntl(pipe.fileno(), fcntl.F_SETPIPE_SZ, size)
    except OSError:
        pass


class FfmpegProcess:
    """One ffmpeg child with its stderr drained by a thread (a full stderr pipe would block it).

    ``args`` excludes the binary. ``header_ready`` is set once ffmpeg has printed its output
    stream dump (or exited); ``header_lines`` holds stderr up to there, ``tail`` the last lines.
    """

    def __init__(self, args: list[str], *, stdin=None, stdout=None, on_line=None):
        self.args = [ffmpeg_exe(), "-hide_banner", *args]
        # on_line(line) -> True when it consumed a per-frame log line (kept out of ``tail``).
        self._on_line = on_line
        self.header_lines: list[str] = []
        self.tail: collections.deque[str] = collections.deque(maxlen=60)
        self.header_ready = threading.Event()
        self.killed = False
        self.proc = subprocess.Popen(self.args, stdin=stdin, stdout=stdout, stderr=subprocess.PIPE,
                                     **_session_kwargs())
        for pipe in (self.proc.stdin, self.proc.stdout):
            _grow_pipe(pipe)
        self._thread = threading.Thread(target=self._drain, name="ffmpeg-stderr", daemon=True)
        self._thread.start()

    def _drain(self) -> None:
        seen_output = False
        buf = b""
        stream = self.proc.stderr
        try:
            while True:
                chunk = stream.read1(65536) if hasattr(stream, "read1") else stream.read(65536)
                if not chunk:
                    break
                buf += chunk
                # ffmpeg ends progress lines with \r; treat both as line ends.
                *lines, buf = re.split(rb"\r\n|\r|\n", buf)
                for raw in lines:
                    line = raw.decode("utf-8", "replace")
                    if self._on_line is not None and self._on_line(line):
                        continue
                    self.tail.append(line)
                    if not self.header_ready.is_set():
                        self.header_lines.append(line)
                        if line.startswith("Output #0"):
                            seen_output = True
                        elif seen_output and _STREAM_RE.match(line):
                            self.header_ready.set()
                        elif len(self.header_lines) > 5000:
                            self.header_ready.set()
        except (OSError, ValueError):
            pass
        finally:
            if self._on_line is not None:
                self._on_line(None)  # end of stderr: nothing more will come
            if buf:
                self.tail.append(buf.decode("utf-8", "replace"))
                if not self.header_ready.is_set():
                    self.header_lines.append(self.tail[-1])
            self.header_ready.set()

    def header(self, video_index: int = 0) -> Header:
        return parse_header(self.header_lines, video_index)

    def error(self) -> str:
        """The most meaningful stderr line so far (waits briefly for stderr to be drained)."""
        if self.proc.poll() is not None:
            self._thread.join(timeout=2)
        return meaningful_error(list(self.tail))

    def alive(self) -> bool:
        return self.proc.poll() is None

    def kill(self) -> None:
        """Kill (if still running), close the pipes and reap. Idempotent."""
        if self.proc.poll() is None:
            self.killed = True
            try:
                self.proc.kill()
            except OSError:
                pass
        for pipe in (self.proc.stdin, self.proc.stdout):
            if pipe is not None:
                try:
                    pipe.close()
                except OSError:
                    pass
        try:
            self.proc.wait(timeout=10)
        except subprocess.TimeoutExpired:  # pragma: no cover - a kill -9 that did not take
            pass
        self._thread.join(timeout=2)

    def wait(self, timeout: float | None = None) -> int:
        rc = self.proc.wait(timeout=timeout)
        self._thread.join(timeout=2)
        return rc


# ---------------------------------------------------------------------------------------------------
# probing files


@dataclass
class Probe:
    """Facts about a media file: the stderr header plus the demux pass (None where unknown)."""

    header: Header
    n_frames: int | None = None
    fps: Fraction | None = None
    duration: float | None = None  # of the video stream (frames / fps), else the container's
    ok: bool = True
    error: str = ""
    damage: str = ""  # the demuxer's complaint if the file is truncated or has corrupt packets
    pts: list[int] = field(default_factory=list)  # every shown frame's pts, sorted (units of time_base)
    time_base: Fraction | None = None


_DAMAGE_MARKERS = ("partial file", "file ended prematurely", "corrupt input packet", "packet corrupt",
                   "truncating packet", "invalid nal unit size", "error splitting the input")


def probe(path: str | os.PathLike, *, count: bool = True, timeout: float = 120.0, stream: int = 0) -> Probe:
    """Probe a local media file with one demux-only ffmpeg pass (no decoding).

    ``ok`` is False (and ``error`` the reason) when ffmpeg cannot open the file or it has no video
    stream. With ``count`` the packets of the first video stream are listed (``-c copy -f
    framecrc``): their number is ``n_frames`` (packets marked discard are skipped) and their
    timestamps give the exact average frame rate. Past ``timeout`` seconds the count is dropped
    and ``n_frames`` estimated from duration * fps.
    """
    path = os.fspath(path)
    args = ["-nostdin", "-nostats", "-loglevel", "info", "-i", path]
    if count:
        args += ["-map", f"0:V:{stream}", "-c", "copy", "-f", "framecrc", "-"]
    proc = FfmpegProcess(args, stdin=subprocess.DEVNULL, stdout=subprocess.PIPE)
    timer = threading.Timer(timeout, proc.kill)
    timer.start()
    n = 0
    tb: Fraction | None = None
    durations_ok = True
    sum_dur = 0
    pts_min = pts_max = None
    last_dur = 0  # duration of the last frame shown
    all_pts: list[int] = []
    try:
        for raw in proc.proc.stdout:
            if raw.startswith(b"#"):
                if raw.startswith(b"#tb 0:"):
                    num, den = raw.split(b":", 1)[1].strip().split(b"/")
                    tb = Fraction(int(num), int(den))
                continue
            parts = raw.split(b",")
            if len(parts) < 6 or parts[0].strip() != b"0":
                continue
            if len(parts) > 6 and b"F=" in parts[6]:
                flags = int(parts[6].split(b"=")[1], 16)
                if flags & 0x4:  # AV_PKT_FLAG_DISCARD: dropped by an edit list, never shown
                    continue
            n += 1
            # framecrc columns: stream, dts, pts, duration, size, crc[, flags]
            pts, dur = int(parts[2]), int(parts[3])
            if dur <= 0:
                durations_ok = False
            sum_dur += dur
            all_pts.append(pts)
            pts_min = pts if pts_min is None else min(pts_min, pts)
            if pts_max is None or pts >= pts_max:
                pts_max, last_dur = pts, dur
        rc = proc.wait()
    finally:
        timer.cancel()
        proc.kill()
    header = proc.header(stream)
    timed_out = proc.killed
    if header.width is None or (count and rc != 0 and not timed_out and n == 0):
        return Probe(header, ok=False, error=explain(proc.error(), proc.tail, local_file=True))
    result = Probe(header, time_base=tb)
    if count and not timed_out:
        result.pts = sorted(all_pts)
    for line in proc.tail:
        if any(m in line.lower() for m in _DAMAGE_MARKERS):
            result.damage = _ADDR_RE.sub("", line).strip()
            break
    printed = header.fps or header.tbr
    exact = None  # the video's own duration from its packets (variable frame rate included)
    if count and not timed_out:
        result.n_frames = n
        if tb is not None and n > 0:
            if durations_ok and sum_dur > 0:
                # first frame shown to the end of the last one (a gap between frames counts)
                exact = (pts_max - pts_min + last_dur) * tb
                result.fps = snap_fps(Fraction(n) / (sum_dur * tb))
            elif n > 1 and pts_max > pts_min:
                exact = (pts_max - pts_min) * tb * n / (n - 1)
                result.fps = snap_fps(Fraction(n - 1) / ((pts_max - pts_min) * tb))
    if result.fps is None and printed:
        result.fps = snap_fps(printed)
    if result.n_frames is None and header.duration and result.fps:
        result.n_frames = int(round(header.duration * result.fps))
    if result.n_frames and result.fps:
        result.duration = float(result.n_frames / result.fps)
        # A variable frame rate (or a gap) is not n / average rate: keep the packets' own sum.
        if exact is not None and abs(result.duration - exact) > 0.5 / result.fps:
            result.duration = float(exact)
    else:
        result.duration = header.duration
    return result


def explain(msg: str, lines=(), *, local_file: bool = False) -> str:
    """ffmpeg's most meaningful error line (``msg``) said the way faceanon's messages say it.

    ``lines`` (ffmpeg's stderr tail) is searched for what the message alone may not show: a stream
    map that matched nothing means the input has no video stream; for a ``local_file`` that ffmpeg
    failed to open, whatever the reason, it is not a video ffmpeg can read.
    """
    low = msg.lower()
    everything = "\n".join([msg, *lines]).lower()
    if "matches no streams" in everything or "does not contain any stream" in everything:
        return "no video stream"
    if "permission denied" in low or "no such file" in low:
        return msg
    if ("invalid data found" in low or "moov atom not found" in low
            or (local_file and "error opening input" in everything)):
        return f"not a video ffmpeg can read ({msg})"
    if "nothing was written" in low or "output file is empty" in low:
        return "no frames could be decoded"
    return msg
