"""What an input spec is, which files a folder holds, where outputs go, and whether they may.

Pure path logic (no ffmpeg): :func:`classify`, :func:`list_media`, :func:`default_output`,
:func:`mirrored_output`, :func:`check_output`.
"""

from __future__ import annotations

import os
import re
from pathlib import Path

from faceanon.errors import InputError, OutputError

IMAGE_EXTS = frozenset({".jpg", ".jpeg", ".png", ".bmp", ".tif", ".tiff", ".webp", ".jp2", ".pbm", ".pgm",
                        ".ppm", ".pnm", ".exr", ".hdr"})
"""Still images, read and written with OpenCV (one frame)."""

VIDEO_EXTS = frozenset({".mp4", ".m4v", ".mov", ".mkv", ".webm", ".avi", ".wmv", ".flv", ".mpg", ".mpeg",
                        ".m2v", ".ts", ".mts", ".m2ts", ".3gp", ".3g2", ".ogv", ".mxf", ".y4m", ".gif",
                        ".h264", ".264", ".hevc", ".h265", ".dv", ".vob", ".asf", ".rm", ".rmvb", ".nut"})
"""Extensions :func:`list_media` picks up as videos. A file passed by name is tried with ffmpeg whatever
its extension."""

BAG_SUFFIXES = (".bag", ".db3", ".mcap")
"""ROS bag files (ROS 1 ``.bag``; ROS 2 ``.db3`` / ``.mcap``). A ROS 2 bag is usually a folder
holding ``metadata.yaml`` and its storage files."""


def is_bag(spec: str | os.PathLike) -> bool:
    """Whether ``spec`` names a ROS bag: a ``.bag``/``.db3``/``.mcap`` file or a ROS 2 bag folder
    (one holding ``metadata.yaml``). Looks at the file system only for folders."""
    p = Path(os.fspath(spec))
    if p.suffix.lower() in BAG_SUFFIXES and not p.is_dir():
        return True
    return p.is_dir() and (p / "metadata.yaml").is_file()


H264_CONTAINERS = {".mp4": "mp4", ".m4v": "mp4", ".mov": "mov", ".mkv": "matroska", ".avi": "avi",
                   ".ts": "mpegts", ".m2ts": "mpegts", ".mts": "mpegts", ".flv": "flv", ".3gp": "3gp"}
"""Video output extension -> ffmpeg muxer, for containers that take H.264 (any other ext -> .mp4)."""

URL_SCHEMES = ("rtsp", "rtsps", "rtmp", "rtmps", "rtp", "srt", "udp", "tcp", "http", "https", "mms", "mmsh")

_CAM_RE = re.compile(r"^cam:(\d+)$")
_DEV_RE = re.compile(r"^/dev/video\d+$")
_URL_RE = re.compile(r"^([a-zA-Z][a-zA-Z0-9+.-]*)://")


def classify(spec: str | os.PathLike) -> str:
    """What kind of input ``spec`` names: ``"stdin"`` (``-``), ``"camera"`` (``cam:N``,
    ``/dev/videoN``), ``"url"`` (rtsp/rtmp/srt/udp/tcp/http(s)...), ``"dir"`` (an existing folder),
    ``"image"`` (an image extension) or ``"video"`` (anything else: ffmpeg decides).

    Only ``"dir"`` looks at the file system; a missing ``x.mp4`` is a ``"video"`` (opening it fails).
    """
    s = os.fspath(spec)
    if s == "-":
        return "stdin"
    if _CAM_RE.match(s) or _DEV_RE.match(s):
        return "camera"
    m = _URL_RE.match(s)
    if m and m.group(1).lower() in URL_SCHEMES:
        return "url"
    if m and m.group(1).lower() == "file":
        s = s[len("file://"):]
    p = Path(s)
    if p.is_dir():
        return "dir"
    if p.suffix.lower() in IMAGE_EXTS:
        return "image"
    return "video"


def list_media(folder: str | os.PathLike, *, bags: bool = False) -> list[Path]:
    """Every image and video under ``folder`` (recursive), by extension, sorted by relative path.
    With ``bags``, ROS bags too: bag files by :data:`BAG_SUFFIXES`, and each ROS 2 bag folder (one
    holding ``metadata.yaml``) as one entry, its storage files not listed on their own.

    Hidden files and folders (a leading ``.``, e.g. faceanon's own ``.x.partial.mp4`` temps) are
    skipped. Raises :class:`InputError` if ``folder`` is missing or not a folder.
    """
    root = Path(folder)
    if not root.exists():
        raise InputError(f"input folder {root}: no such folder")
    if not root.is_dir():
        raise InputError(f"input {root}: not a folder")
    exts = IMAGE_EXTS | VIDEO_EXTS | (frozenset(BAG_SUFFIXES) if bags else frozenset())
    found = []
    for dirpath, dirnames, filenames in os.walk(root, followlinks=False):
        if bags and Path(dirpath) != root and is_bag(dirpath):
            found.append(Path(dirpath))  # a ROS 2 bag folder: one input
            dirnames[:] = []
            continue
        dirnames[:] = [d for d in dirnames if not d.startswith(".")]
        for name in filenames:
            if name.startswith("."):
                continue
            p = Path(dirpath) / name
            if p.suffix.lower() in exts and p.is_file():
                found.append(p)
    return sorted(found, key=lambda p: p.relative_to(root).as_posix())


def output_ext(path: str | os.PathLike) -> str:
    """The extension an output for input ``path`` gets: images keep theirs; videos keep theirs if
    ffmpeg can put H.264 into it (:data:`H264_CONTAINERS`), else ``.mp4``."""
    ext = Path(path).suffix.lower()
    if ext in IMAGE_EXTS:
        return Path(path).suffix
    if ext in H264_CONTAINERS:
        return Path(path).suffix
    return ".mp4"


def default_output(path: str | os.PathLike) -> Path:
    """``<stem>_anonymized<ext>`` beside the input (a folder ``d`` gives ``d_anonymized`` beside it).

    Raises :class:`OutputError` for cameras, URLs and stdin, which have no place to put a file beside.
    """
    kind = classify(path)
    if kind in ("camera", "url", "stdin"):
        raise OutputError(f"input {os.fspath(path)} ({kind}) has no default output: give -o OUT")
    p = Path(path)
    if kind == "dir":
        p = p.resolve() if p.name in ("", ".", "..") else p
        return p.with_name(p.name + "_anonymized")
    return p.with_name(p.stem + "_anonymized" + output_ext(p))


def mirrored_output(path: str | os.PathLike, in_root: str | os.PathLike, out_root: str | os.PathLike) -> Path:
    """Where file ``path`` found under folder ``in_root`` goes in the output tree ``out_root``:
    same relative path, extension by :func:`output_ext` (``a/b/c.avi`` -> ``out/b/c.mp4``)."""
    rel = Path(path).relative_to(in_root)
    return Path(out_root) / rel.with_suffix(output_ext(path))


def _same(a: Path, b: Path) -> bool:
    try:
        if a.exists() and b.exists():
            return os.path.samefile(a, b)
    except OSError:
        pass
    return a.resolve() == b.resolve()


def check_output(target: str | os.PathLike, inputs=(), *, make_dirs: bool = False) -> Path | None:
    """Check that ``target`` may be written; returns it as a Path (None for ``-``, stdout).

    Refuses (:class:`OutputError`, one line): a target that is, after resolving symlinks and hard
    links (``samefile``), any of ``inputs``; a target that is an existing folder; a target whose
    folder is missing (created instead with ``make_dirs``), not a folder, or not writable. Inputs
    that are not local paths (``-``, ``cam:0``, URLs) are ignored.
    """
    t = os.fspath(target)
    if t == "-":
        return None
    tp = Path(t)
    for inp in inputs:
        s = os.fspath(inp)
        if classify(s) in ("camera", "url", "stdin"):
            continue
        if _same(tp, Path(s)):
            raise OutputError(f"output {tp} is the input {s}: refusing to overwrite it, choose another -o")
    if tp.is_dir():
        raise OutputError(f"output {tp} is a folder, expected a file name")
    parent = tp.parent if str(tp.parent) else Path(".")
    if not parent.exists():
        if make_dirs:
            try:
                parent.mkdir(parents=True, exist_ok=True)
            except OSError as e:
                raise OutputError(f"output folder {parent}: cannot create it ({e.strerror or e})") from None
        else:
            raise OutputError(f"output folder {parent} does not exist")
    if not parent.is_dir():
        raise OutputError(f"output {tp}: {parent} is not a folder")
    if not os.access(parent, os.W_OK | os.X_OK):
        raise OutputError(f"output folder {parent} is not writable")
    return tp
