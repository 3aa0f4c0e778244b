"""Frame sinks: H.264 video files (audio copied from the input), images, image sequences, stdout.

Every file sink writes to a hidden temp file beside the target (``.NAME.partial.EXT``) and renames
it over the target only in :meth:`FrameSink.close`, once ffmpeg has exited cleanly; the target name
therefore never holds a half-written file. :meth:`FrameSink.abort` kills ffmpeg and deletes the temp.

Ctrl-C semantics (decided here, relied on by the CLI): **Ctrl-C leaves no output file.** Used as a
context manager, a sink aborts on *any* exception, ``KeyboardInterrupt`` included, also when it
arrives inside ``close()`` before the rename; ffmpeg runs in its own process group, so the terminal's
SIGINT never reaches it and only the Python side decides (see :mod:`faceanon.media.ffmpeg`). A sink
that is garbage-collected or left open at interpreter exit is aborted too. Only a hard kill of
Python (SIGKILL) can leave a ``.partial`` temp behind, never a file under the final name.
"""

from __future__ import annotations

import os
import subprocess
import sys
import threading
import weakref
from fractions import Fraction
from pathlib import Path
from typing import BinaryIO

import numpy as np

from faceanon.errors import OutputError
from faceanon.media import matroska
from faceanon.media.ffmpeg import FfmpegProcess, fraction_str, probe, snap_fps
from faceanon.media.paths import H264_CONTAINERS, IMAGE_EXTS, check_output
from faceanon.types import Frame, StreamInfo

H264_CODECS = ("libx264", "libx264rgb", "libopenh264", "h264_nvenc", "h264_qsv", "h264_vaapi", "h264_amf")

# Audio codecs each muxer takes as-is (stream copy); anything else is re-encoded to AAC.
_AUDIO_COPY = {
    "mp4": {"aac", "mp3", "alac", "ac3", "eac3", "opus", "flac"},
    "mov": {"aac", "mp3", "alac", "ac3", "eac3", "opus", "flac", "pcm_s16le", "pcm_s24le", "pcm_s16be"},
    "3gp": {"aac", "amr_nb", "amr_wb"},
    "mpegts": {"aac", "mp3", "mp2", "ac3", "eac3", "opus"},
    "avi": {"mp3", "mp2", "ac3", "aac", "pcm_s16le"},
    "flv": {"aac", "mp3"},
}


class FrameSink:
    """Base: ``write(frame)`` RGB uint8 frames, then ``close()`` (finalize) or ``abort()`` (discard).

    As a context manager: a clean exit closes, an exception (``KeyboardInterrupt`` too) aborts.
    ``n_written`` counts frames accepted; ``path`` is the final target (None for stdout).
    """

    path: Path | None = None
    n_written: int = 0

    def write(self, frame: Frame) -> None:  # pragma: no cover - abstract
        raise NotImplementedError

    def close(self) -> Path | None:  # pragma: no cover - abstract
        raise NotImplementedError

    def abort(self) -> None:  # pragma: no cover - abstract
        raise NotImplementedError

    def __enter__(self) -> FrameSink:
        return self

    def __exit__(self, exc_type, exc, tb) -> None:
        if exc_type is None:
            self.close()
        else:
            self.abort()

    def _check(self, frame: Frame, width: int, height: int) -> np.ndarray:
        if not isinstance(frame, np.ndarray) or frame.dtype != np.uint8 or frame.shape != (height, width, 3):
            raise ValueError(f"sink expects ({height}, {width}, 3) uint8 RGB frames, got "
                             f"{getattr(frame, 'shape', None)} {getattr(frame, 'dtype', None)}")
        return np.ascontiguousarray(frame)


def _temp_for(target: Path) -> Path:
    return target.with_name(f".{target.stem}.partial{target.suffix}")


def _rawvideo_input(info: StreamInfo) -> list[str]:
    return ["-f", "rawvideo", "-pix_fmt", "rgb24", "-video_size", f"{info.width}x{info.height}",
            "-framerate", _rate(info), "-i", "pipe:0"]


def _rate(info: StreamInfo) -> str:
    if info.fps_fraction:
        return info.fps_fraction
    return fraction_str(snap_fps(info.fps if info.fps and info.fps > 0 else 30))


def _kill_and_delete(proc: FfmpegProcess | None, temps: list[Path]) -> None:
    if proc is not None:
        proc.kill()
    for t in temps:
        try:
            t.unlink()
        except FileNotFoundError:
            pass
        except OSError:
            pass


# ---------------------------------------------------------------------------------------------------
# video files


class VideoSink(FrameSink):
    """An encoded video file through ffmpeg (see :func:`open_sink` for the options)."""

    def __init__(self, target: Path, info: StreamInfo, *, audio_from=None, crf: int | None = 18,
                 codec: str = "libx264", preset: str | None = "veryfast", pix_fmt: str = "yuv420p",
                 fmt: str | None = None, timeline=None, metadata_from=None, extra_video=()):
        self.path = target
        self.info = info
        self.n_written = 0
        self._timeline = timeline
        self._last_tick: int | None = None
        ext = target.suffix.lower()
        muxer = fmt or H264_CONTAINERS.get(ext)
        if codec in H264_CODECS and muxer is None:
            raise OutputError(f"output {target}: cannot put H.264 into '{ext or 'no extension'}'; "
                              f"use .mp4, .mkv or .mov (or another --codec)")
        self._temp = _temp_for(target)
        args = ["-nostdin", "-nostats", "-loglevel", "error", "-y"]
        if timeline is not None:
            # Each frame at its own timestamp (variable frame rate kept): Matroska on the pipe.
            tb = timeline.time_base
            args += ["-f", "matroska", "-i", "pipe:0"]
        else:
            args += _rawvideo_input(info)
        audio = _audio_plan(audio_from, info, muxer)
        meta_from = None  # input index whose metadata is copied (metadata_from)
        if audio is not None:
            # Audio is cut at the video's length (input -t) instead of -shortest, which would cut
            # the *video* when the audio track is the shorter one.
            dur = info.duration
            if dur is None and info.n_frames:
                dur = float(info.n_frames / Fraction(_rate(info)))
            if dur:
                args += ["-t", f"{dur:.6f}"]
            args += ["-i", os.fspath(audio_from)]
            if metadata_from is not None:
                meta_from = 1
        if metadata_from is not None and not (audio is not None and _samepath(metadata_from, audio_from)):
            if Path(os.fspath(metadata_from)).is_file():
                args += ["-i", os.fspath(metadata_from)]
                meta_from = 2 if audio is not None else 1
        n_inputs = args.count("-i")
        for extra in extra_video:
            args += ["-i", os.fspath(extra)]
        args += ["-map", "0:v:0"]
        for k in range(len(extra_video)):
            args += ["-map", f"{n_inputs + k}:v:0"]  # already anonymized and encoded: copied
        if audio is not None:
            args += ["-map", "1:a?", *audio]
        else:
            args += ["-an"]
        if metadata_from is not None and meta_from is not None:
            args += ["-map_metadata", str(meta_from), "-map_metadata:s:v", f"{meta_from}:s:v:0"]
        else:
            # Location (GPS), device, owner, dates, track names: none of the input's metadata is
            # copied (global, per stream, chapters). Rotation is applied to the pixels instead.
            args += ["-map_metadata", "-1", "-map_chapters", "-1"]
            if audio is not None:
                args += ["-map_metadata:s:a", "-1"]
        if timeline is not None:
            args += ["-fps_mode:v:0", "passthrough", "-enc_time_base:v:0", fraction_str(tb)]
            if muxer in ("mp4", "mov", "3gp") and tb.numerator == 1 and tb.denominator < 2**31:
                args += ["-video_track_timescale", str(tb.denominator)]
        args += ["-c:v:0", codec]
        if extra_video:
            args += ["-c:v", "copy", "-c:v:0", codec]
        if preset and codec in ("libx264", "libx264rgb", "libx265"):
            args += ["-preset", preset]
        if crf is not None:
            args += ["-crf", str(crf)]
        filters = []
        self.padded_size: tuple[int, int] | None = None  # the size written, where it is not info's
        subsampled = pix_fmt.startswith(("yuv4", "nv")) and not pix_fmt.startswith("yuv444")
        if subsampled and (info.width % 2 or info.height % 2):
            # 4:2:0 needs even sizes, and H.264 can crop only in 2 px steps there: pad 1 px.
            filters.append("pad=ceil(iw/2)*2:ceil(ih/2)*2")
            self.padded_size = (info.width + info.width % 2, info.height + info.height % 2)
        if pix_fmt.startswith(("yuv", "nv")):
            # RGB -> Y'CbCr with the BT.709 matrix, and say so in the stream (players then agree).
            filters += ["scale=out_color_matrix=bt709:out_range=tv", f"format={pix_fmt}",
                        "setparams=range=tv:colorspace=bt709:color_primaries=bt709:color_trc=bt709"]
        else:
            filters.append(f"format={pix_fmt}")
        args += ["-filter:v:0", ",".join(filters), "-pix_fmt:v:0", pix_fmt]
        if muxer in ("mp4", "mov"):
            args += ["-movflags", "+faststart"]
        if muxer:
            args += ["-f", muxer]
        args += [os.fspath(self._temp)]
        self._proc = FfmpegProcess(args, stdin=subprocess.PIPE, stdout=subprocess.DEVNULL)
        self._finalizer = weakref.finalize(self, _kill_and_delete, self._proc, [self._temp])
        self._done = self._aborted = False
        if timeline is not None:
            self._send(matroska.stream_header(info.width, info.height))

    def _send(self, data) -> None:
        try:
            self._proc.proc.stdin.write(data)
        except (BrokenPipeError, OSError, ValueError):
            self._fail()

    def write(self, frame: Frame) -> None:
        """Encode one (H, W, 3) uint8 RGB frame of the size in ``info`` (at the timestamp the
        timeline gives the n-th frame, when the sink has one)."""
        if self._done:
            raise ValueError(f"sink {self.path} is closed")
        frame = self._check(frame, self.info.width, self.info.height)
        if self._timeline is not None:
            ns, dur_ns = self._frame_time(self.n_written)
            self._send(matroska.frame_header(ns, dur_ns, frame.nbytes))
            self._send(frame.data)
            self._send(matroska.frame_trailer(dur_ns))
        else:
            self._send(frame.data)
        self.n_written += 1

    def _frame_time(self, i: int) -> tuple[int, int | None]:
        """Frame ``i``'s timestamp and duration in ns, kept on the time base's ticks and strictly
        increasing (an encoder refuses a repeated timestamp; a broken file may have one)."""
        tl = self._timeline
        tb = tl.time_base
        if i < len(tl):
            tick, dur = tl.pts[i], tl.durations[i]
        else:  # more frames than timestamps: continue at the last frame's duration
            dur = tl.durations[-1] if len(tl) else max(1, round(1 / (tb * Fraction(_rate(self.info)))))
            tick = (self._last_tick + dur) if self._last_tick is not None else 0
        tick = max(tick, 0)
        if self._last_tick is not None and tick <= self._last_tick:
            tick = self._last_tick + 1
        self._last_tick = tick
        ns = round(tick * tb * 1_000_000_000)
        return ns, (round(dur * tb * 1_000_000_000) if dur and dur > 0 else None)

    def _fail(self, context: str = "ffmpeg failed") -> None:
        try:
            self._proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            pass
        rc = self._proc.proc.returncode
        err = self._proc.error()
        if rc is not None and rc < 0 and err == "ffmpeg failed without a message":
            err = f"ffmpeg was killed by signal {-rc}"
        self.abort()
        raise OutputError(f"output {self.path}: {context}: {err}")

    def close(self) -> Path:
        """Finish encoding, rename the temp over the target and return it. An error or a Ctrl-C
        before the rename aborts (no file is left)."""
        if self._done:
            if self._aborted:
                raise OutputError(f"output {self.path}: aborted, nothing written")
            return self.path
        try:
            if self.n_written == 0:
                self.abort()
                raise OutputError(f"output {self.path}: no frames to write")
            try:
                self._proc.proc.stdin.close()
            except (BrokenPipeError, OSError):
                self._fail()
            rc = self._proc.wait()
            if rc != 0:
                self._fail()
            try:
                os.replace(self._temp, self.path)
            except OSError as e:
                self.abort()
                raise OutputError(f"output {self.path}: cannot rename the finished file ({e.strerror or e})") from None
            self._done = True
            self._finalizer.detach()
            self._proc.kill()  # reap bookkeeping only: it has exited
        except BaseException:
            self.abort()
            raise
        return self.path

    def abort(self) -> None:
        """Kill ffmpeg and delete the temp file (idempotent; a closed sink keeps its file)."""
        if self._done:
            return
        self._done = self._aborted = True
        self._finalizer()


def _audio_plan(audio_from, info: StreamInfo, muxer: str | None) -> list[str] | None:
    """ffmpeg audio codec args for copying ``audio_from``'s audio into ``muxer``, or None (no audio)."""
    if audio_from is None:
        return None
    p = Path(os.fspath(audio_from))
    if not p.is_file():
        return None
    if info.source and info.extra.get("audio_codecs") is not None and _samepath(info.source, p):
        codecs = list(info.extra["audio_codecs"])
    else:
        codecs = probe(p, count=False).header.audio_codecs
    if not codecs:
        return None
    allowed = _AUDIO_COPY.get(muxer or "")
    if muxer == "matroska" or (allowed is not None and all(c in allowed for c in codecs)):
        return ["-c:a", "copy"]
    return ["-c:a", "aac", "-b:a", "192k"]


def _samepath(a, b) -> bool:
    try:
        return os.path.samefile(a, b)
    except OSError:
        return False


# ---------------------------------------------------------------------------------------------------
# stdout


class StdoutSink(FrameSink):
    """Frames to a binary stream (default: stdout): y4m (via ffmpeg, 4:2:0 BT.601) or raw rgb24.

    A reader that goes away (``| head``) surfaces as ``BrokenPipeError``, which the CLI treats as
    the normal end of a pipe, not as an error.
    """

    def __init__(self, info: StreamInfo, *, fmt: str = "y4m", pix_fmt: str = "yuv420p",
                 stream: BinaryIO | None = None):
        self.path = None
        self.info = info
        self.n_written = 0
        self.fmt = fmt
        self._stream = stream if stream is not None else sys.stdout.buffer
        self._proc = None
        self._copier = None
        self._done = False
        if fmt == "raw":
            return
        if fmt != "y4m":
            raise OutputError(f"stdout format {fmt!r}: use y4m or raw")
        try:
            fd = self._stream.fileno()
        except (AttributeError, OSError, ValueError):
            fd = None
        self._stream.flush()
        args = ["-nostdin", "-nostats", "-loglevel", "error", *_rawvideo_input(info), "-f", "yuv4mpegpipe",
                "-pix_fmt", pix_fmt, "pipe:1"]
        if fd is not None:
            self._proc = FfmpegProcess(args, stdin=subprocess.PIPE, stdout=fd)
        else:  # an in-memory stream: copy ffmpeg's output into it from a thread
            self._proc = FfmpegProcess(args, stdin=subprocess.PIPE, stdout=subprocess.PIPE)
            self._copier = threading.Thread(target=_copy, args=(self._proc.proc.stdout, self._stream),
                                            name="y4m-copier", daemon=True)
            self._copier.start()
        self._finalizer = weakref.finalize(self, _kill_and_delete, self._proc, [])

    def write(self, frame: Frame) -> None:
        if self._done:
            raise ValueError("stdout sink is closed")
        frame = self._check(frame, self.info.width, self.info.height)
        if self._proc is None:
            self._stream.write(frame.data)
        else:
            try:
                self._proc.proc.stdin.write(frame.data)
            except (BrokenPipeError, OSError):
                self.abort()
                raise BrokenPipeError("stdout: the reader closed the pipe") from None
        self.n_written += 1

    def close(self) -> None:
        if self._done:
            return None
        self._done = True
        if self._proc is None:
            self._stream.flush()
            return None
        try:
            self._proc.proc.stdin.close()
        except (BrokenPipeError, OSError):
            pass
        rc = self._proc.wait()
        if self._copier is not None:
            self._copier.join()
        self._finalizer.detach()
        self._proc.kill()
        if rc != 0:
            err = self._proc.error()
            if "broken pipe" in err.lower():
                raise BrokenPipeError("stdout: the reader closed the pipe")
            raise OutputError(f"output stdout: ffmpeg failed: {err}")
        return None

    def abort(self) -> None:
        if self._done and self._proc is None:
            return
        self._done = True
        if self._proc is not None:
            self._finalizer()


def _copy(src: BinaryIO, dst: BinaryIO) -> None:
    while True:
        chunk = src.read(1 << 20)
        if not chunk:
            break
        dst.write(chunk)


# ---------------------------------------------------------------------------------------------------
# images


def _encode_image(frame: np.ndarray, ext: str, target: Path) -> bytes:
    import cv2

    params = []
    if ext in (".jpg", ".jpeg"):
        params = [cv2.IMWRITE_JPEG_QUALITY, 95]
    ok, buf = cv2.imencode(ext, cv2.cvtColor(frame, cv2.COLOR_RGB2BGR), params)
    if not ok:
        raise OutputError(f"output {target}: OpenCV cannot write '{ext}' images")
    return buf.tobytes()


class _RenamingSink(FrameSink):
    """Sinks that write finished files to hidden temps (``self._pending``: (temp, final) pairs) and
    rename them all at ``close()``; ``abort()`` deletes the temps."""

    path: Path
    n_written: int
    _pending: list[tuple[Path, Path]]
    _done: bool

    def close(self) -> Path:
        if self._done:
            return self.path
        try:
            if not self.n_written:
                raise OutputError(f"output {self.path}: no frames to write")
            for temp, final in self._pending:
                os.replace(temp, final)
        except OSError as e:
            self.abort()
            raise OutputError(f"output {self.path}: cannot rename the finished file ({e.strerror or e})") from None
        except BaseException:
            self.abort()
            raise
        self._done = True
        return self.path

    def abort(self) -> None:
        if self._done:
            return
        self._done = True
        _kill_and_delete(None, [t for t, _ in self._pending])


class ImageSink(_RenamingSink):
    """One image file (png/jpg/... by extension; RGB -> BGR for OpenCV). Takes exactly one frame."""

    def __init__(self, target: Path, info: StreamInfo):
        self.path = target
        self.info = info
        self.n_written = 0
        self._pending = [(_temp_for(target), target)]
        self._done = False

    def write(self, frame: Frame) -> None:
        if self._done:
            raise ValueError(f"sink {self.path} is closed")
        if self.n_written:
            self.abort()
            raise OutputError(f"output {self.path}: an image holds one frame; write videos to .mp4 "
                              "or to an image pattern like frames/%06d.png")
        frame = self._check(frame, self.info.width, self.info.height)
        data = _encode_image(frame, self.path.suffix.lower(), self.path)
        try:
            self._pending[0][0].write_bytes(data)
        except OSError as e:
            self.abort()
            raise OutputError(f"output {self.path}: cannot write ({e.strerror or e})") from None
        self.n_written = 1



class ImageSequenceSink(_RenamingSink):
    """Numbered image files from a printf pattern (``frames/%06d.png``), numbered from 1 like
    ffmpeg. Each frame goes to a hidden temp; all are renamed at ``close()``, deleted on abort."""

    def __init__(self, pattern: Path, info: StreamInfo):
        self.path = pattern
        self.info = info
        self.n_written = 0
        self._pending: list[tuple[Path, Path]] = []
        self._done = False
        try:
            pattern.name % 1
        except (TypeError, ValueError):
            raise OutputError(f"output {pattern}: expected one %d-style number in the file name") from None

    def write(self, frame: Frame) -> None:
        if self._done:
            raise ValueError(f"sink {self.path} is closed")
        frame = self._check(frame, self.info.width, self.info.height)
        final = self.path.with_name(self.path.name % (self.n_written + 1))
        temp = _temp_for(final)
        data = _encode_image(frame, self.path.suffix.lower(), final)
        try:
            temp.write_bytes(data)
        except OSError as e:
            self.abort()
            raise OutputError(f"output {final}: cannot write ({e.strerror or e})") from None
        self._pending.append((temp, final))
        self.n_written += 1



# ---------------------------------------------------------------------------------------------------


def open_sink(target: str | os.PathLike, info: StreamInfo, *, audio_from=None, crf: int | None = 18,
              codec: str = "libx264", preset: str | None = "veryfast", pix_fmt: str = "yuv420p",
              fmt: str | None = None, stdout: BinaryIO | None = None, timeline=None,
              metadata_from=None, extra_video=()) -> FrameSink:
    """Open where frames of ``info``'s size (RGB uint8) go.

    ``target``:
      * a video file: H.264 ``pix_fmt`` (yuv420p) in the container its extension names (``.mp4``
        default choice; ``.mkv``, ``.mov``, ``.avi``, ``.ts`` also take H.264), at exactly
        ``info.fps_fraction`` fps, one output frame per ``write``, BT.709-tagged; odd sizes are
        padded by one pixel for 4:2:0. ``audio_from`` (the input path): its audio tracks are copied
        (re-encoded to AAC only where the container cannot hold them), cut at the video's duration,
        never cutting the video. ``fmt`` forces the ffmpeg muxer. ``timeline`` (a source's
        :class:`~faceanon.media.Timeline`): the n-th frame written is shown at the timeline's n-th
        timestamp, in its time base (variable frame rate and gaps kept); without one, frames are
        numbered at ``info.fps_fraction``. No metadata of the input is copied (GPS location,
        device, dates, titles, per-stream tags, chapters) unless ``metadata_from`` names the file to
        copy it from. ``extra_video``: finished video files whose first video stream is copied in
        as further video streams (a multi-stream input's other streams, anonymized before).
      * an image file (``.png``, ``.jpg``, ...): one frame via OpenCV.
      * an image pattern (``frames/%06d.png``): one numbered image per frame, from 1.
      * ``-``: stdout (or the ``stdout`` stream given) as y4m (``fmt="y4m"``, default) or raw rgb24
        (``fmt="raw"``).

    File targets are written to ``.NAME.partial.EXT`` beside the target and renamed on ``close()``.
    Raises :class:`OutputError` if the target is ``audio_from`` itself, is a folder or its folder
    is missing/unwritable (see :func:`faceanon.media.check_output`).
    """
    t = os.fspath(target)
    if t == "-":
        return StdoutSink(info, fmt=fmt or "y4m", pix_fmt=pix_fmt, stream=stdout)
    path = check_output(t, [audio_from] if audio_from is not None else [])
    ext = path.suffix.lower()
    if ext in IMAGE_EXTS:
        if "%" in path.name:
            return ImageSequenceSink(path, info)
        return ImageSink(path, info)
    return VideoSink(path, info, audio_from=audio_from, crf=crf, codec=codec, preset=preset, pix_fmt=pix_fmt,
                     fmt=fmt, timeline=timeline, metadata_from=metadata_from, extra_video=extra_video)
