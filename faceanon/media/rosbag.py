"""ROS bags in and out: ROS 1 ``.bag``, ROS 2 bags (a folder with ``metadata.yaml`` and ``.db3``
(SQLite) or ``.mcap`` storage, or a bare ``.db3``/``.mcap`` file), through the pure-Python
``rosbags`` library (the ``faceanon[ros]`` extra).

:func:`anonymize_bag` copies a bag message by message: every ``sensor_msgs/Image`` and
``sensor_msgs/CompressedImage`` message of the selected topics is decoded to an RGB frame, passed
to that topic's own anonymizer and encoded back in its own encoding/format, with its header,
timestamp and connection; every other message is copied unchanged, byte for byte, with its
timestamp and connection. Only pixels the anonymizer changed are written back into the message
(so uncompressed images keep every other pixel exactly; JPEG messages are re-encoded).

Fail closed: an image message that cannot be decoded, an image encoding that cannot be anonymized
(depth, YUV, ...) on a selected topic, or any error while anonymizing stops the run and leaves no
output; image topics that are not selected are left out of the output, never copied with faces.
The output is written to a hidden partial beside the target and renamed when complete.

This module does not import the pipeline: the caller passes ``make_anonymizer(topic)``, returning
an object whose ``process(frame)`` gives a result with ``.frame``, ``.regions``, ``.held`` and
``.fallbacks`` (a :class:`faceanon.pipeline.FrameResult`).
"""

from __future__ import annotations

import os
import shutil
import time
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from faceanon.errors import ConfigError, InputError, OutputError
from faceanon.media.paths import is_bag  # noqa: F401 - part of this module's API
from faceanon.types import Frame

RAW_IMAGE = ("sensor_msgs/msg/Image", "sensor_msgs/Image")
COMPRESSED_IMAGE = ("sensor_msgs/msg/CompressedImage", "sensor_msgs/CompressedImage")

# encoding -> (channels, dtype, how the channels map to RGB). OpenCV's 8UC3/8UC4 are BGR(A).
ENCODINGS: dict[str, tuple[int, str, str]] = {
    "rgb8": (3, "u1", "rgb"), "bgr8": (3, "u1", "bgr"), "rgba8": (4, "u1", "rgba"), "bgra8": (4, "u1", "bgra"),
    "mono8": (1, "u1", "mono"), "8UC1": (1, "u1", "mono"), "8UC3": (3, "u1", "bgr"), "8UC4": (4, "u1", "bgra"),
    "rgb16": (3, "u2", "rgb"), "bgr16": (3, "u2", "bgr"), "rgba16": (4, "u2", "rgba"), "bgra16": (4, "u2", "bgra"),
    "mono16": (1, "u2", "mono"),
    "bayer_rggb8": (1, "u1", "bayer_rggb"), "bayer_bggr8": (1, "u1", "bayer_bggr"),
    "bayer_gbrg8": (1, "u1", "bayer_gbrg"), "bayer_grbg8": (1, "u1", "bayer_grbg"),
}
"""The raw image encodings that are anonymized (the common camera encodings of
``sensor_msgs/image_encodings``). Others (16UC1/32FC1 depth, YUV 4:2:2, ...) are refused on a
selected topic."""


def rosbags_available() -> bool:
    import importlib.util

    return importlib.util.find_spec("rosbags") is not None


def _need_rosbags() -> None:
    if not rosbags_available():
        raise ConfigError("ROS bags need the ros extra: pip install 'faceanon[ros]'")


def _is_ros1(p: Path) -> bool:
    return p.suffix.lower() == ".bag"


def default_output(spec: str | os.PathLike) -> Path:
    """``flight.bag`` -> ``flight_anonymized.bag``; a ROS 2 bag (``flight/``, ``flight.db3``) ->
    the bag folder ``flight_anonymized``."""
    p = Path(os.fspath(spec))
    if _is_ros1(p):
        return p.with_name(p.stem + "_anonymized.bag")
    if p.is_dir():
        p = p.resolve() if p.name in ("", ".", "..") else p
        return p.with_name(p.name + "_anonymized")
    return p.with_name(p.stem + "_anonymized")


def _storage_plugin(src: Path, target: Path):
    from rosbags.rosbag2 import StoragePlugin

    suffix = target.suffix.lower()
    if suffix == ".mcap":
        return StoragePlugin.MCAP
    if suffix == ".db3":
        return StoragePlugin.SQLITE3
    files = [src] if src.is_file() else sorted(src.glob("*.mcap")) + sorted(src.glob("*.db3"))
    return StoragePlugin.MCAP if files and files[0].suffix.lower() == ".mcap" else StoragePlugin.SQLITE3


def _open_reader(src: Path):
    """An opened rosbags reader (ROS 1 or ROS 2) and a typestore that knows every type in the bag."""
    from rosbags.highlevel import AnyReader
    from rosbags.typesys import Stores, get_typestore

    if not src.exists():
        raise InputError(f"input {src}: no such file")
    if src.is_file() and src.stat().st_size == 0:
        raise InputError(f"input {src}: file is empty (0 bytes)")
    default = get_typestore(Stores.ROS1_NOETIC if _is_ros1(src) else Stores.ROS2_HUMBLE)
    try:
        reader = AnyReader([src], default_typestore=default)
        reader.open()
    except Exception as e:  # noqa: BLE001 - rosbags raises several unrelated types for bad files
        raise InputError(f"input {src}: not a ROS bag rosbags can read ({' '.join(str(e).split())[:200]})") from None
    return reader


# ---------------------------------------------------------------------------------------------------
# image messages <-> RGB frames


@dataclass
class _Decoded:
    frame: Frame  # (H, W, 3) uint8 RGB handed to the anonymizer
    native: np.ndarray  # the message's own pixels (for writing back only the changed ones)
    layout: str
    codec: str = ""  # for compressed images: ".jpg" | ".png"


# The colours of each 2x2 Bayer cell, row by row, as ROS names the pattern (its first row).
_BAYER_CELLS = {"bayer_rggb": "RGGB", "bayer_bggr": "BGGR", "bayer_gbrg": "GBRG", "bayer_grbg": "GRBG"}


def _to_rgb8(native: np.ndarray, layout: str) -> Frame:
    """The message's pixels as the (H, W, 3) uint8 RGB frame the anonymizer sees (16-bit: top byte)."""
    img = native
    if img.dtype != np.uint8:
        img = (img >> 8).astype(np.uint8)
    if layout == "mono":
        return np.ascontiguousarray(np.repeat(img[..., None], 3, axis=2))
    if layout.startswith("bayer"):
        cells = _BAYER_CELLS[layout]
        rgb = np.zeros((*img.shape, 3), np.uint8)
        # Nearest-neighbour demosaic in RGB order built from the pattern itself (no OpenCV naming
        # ambiguity): every pixel of a 2x2 cell gets that cell's R, mean G and B.
        h2, w2 = img.shape[0] // 2 * 2, img.shape[1] // 2 * 2
        cell = {}
        for k, (dy, dx) in enumerate(((0, 0), (0, 1), (1, 0), (1, 1))):
            cell.setdefault(cells[k], []).append(img[dy:h2:2, dx:w2:2].astype(np.uint16))
        small = np.stack([cell["R"][0], (cell["G"][0] + cell["G"][1]) // 2, cell["B"][0]], axis=2).astype(np.uint8)
        rgb[:h2, :w2] = np.repeat(np.repeat(small, 2, axis=0), 2, axis=1)
        if h2 < img.shape[0]:
            rgb[h2:] = rgb[h2 - 1:h2] if h2 else 0
        if w2 < img.shape[1]:
            rgb[:, w2:] = rgb[:, w2 - 1:w2] if w2 else 0
        return rgb
    if layout in ("bgr", "bgra"):
        img = img[..., 2::-1]
    return np.ascontiguousarray(img[..., :3])


def _write_back(native: np.ndarray, layout: str, before: Frame, after: Frame) -> np.ndarray:
    """``native`` with the pixels the anonymizer changed (``before`` -> ``after``) replaced."""
    changed = np.any(before != after, axis=2)
    if not changed.any():
        return native
    out = native.copy()
    scale = 257 if native.dtype != np.uint8 else 1
    ys, xs = np.nonzero(changed)
    px = after[ys, xs].astype(np.uint32)
    if layout == "mono":
        gray = (px[:, 0] * 299 + px[:, 1] * 587 + px[:, 2] * 114 + 500) // 1000
        out[ys, xs] = (gray * scale).astype(native.dtype)
    elif layout.startswith("bayer"):
        cells = _BAYER_CELLS[layout]
        which = cells[0] + cells[1], cells[2] + cells[3]
        chan = {"R": 0, "G": 1, "B": 2}
        pick = np.array([[chan[c] for c in which[0]], [chan[c] for c in which[1]]])[ys % 2, xs % 2]
        out[ys, xs] = px[np.arange(len(px)), pick].astype(native.dtype)
    else:
        order = [2, 1, 0] if layout in ("bgr", "bgra") else [0, 1, 2]
        out[ys, xs, :3] = (px[:, order] * scale).astype(native.dtype)
    return out


def decode_raw(msg) -> _Decoded:
    """A ``sensor_msgs/Image`` -> RGB frame (InputError for an encoding that is not anonymized)."""
    enc = str(msg.encoding)
    if enc not in ENCODINGS:
        raise ConfigError(f"image encoding {enc!r} cannot be anonymized")
    ch, kind, layout = ENCODINGS[enc]
    h, w, step = int(msg.height), int(msg.width), int(msg.step)
    dtype = np.dtype(kind).newbyteorder(">" if msg.is_bigendian and kind != "u1" else "<")
    row = w * ch * dtype.itemsize
    data = np.asarray(msg.data, np.uint8)
    if h == 0 or w == 0 or step < row or data.size < step * (h - 1) + row:
        raise InputError(f"image message {w}x{h} {enc} with step {step} holds only {data.size} bytes")
    rows = np.stack([data[y * step:y * step + row] for y in range(h)]) if step != row else \
        data[: h * row].reshape(h, row)
    flat = np.ascontiguousarray(rows).view(dtype)
    native = flat.reshape(h, w, ch) if ch > 1 else flat.reshape(h, w)
    native = native.astype(dtype.newbyteorder("=")) if dtype.itemsize > 1 else native
    return _Decoded(_to_rgb8(native, layout), native, layout)


def encode_raw(msg, dec: _Decoded, frame: Frame):
    """The message with its pixels replaced where ``frame`` differs from what was decoded."""
    from dataclasses import replace

    native = _write_back(dec.native, dec.layout, dec.frame, frame)
    dtype = native.dtype.newbyteorder(">" if msg.is_bigendian and native.dtype.itemsize > 1 else "<")
    data = np.ascontiguousarray(native.astype(dtype)).view(np.uint8).reshape(-1)
    return replace(msg, data=data, step=int(msg.width) * (native.shape[2] if native.ndim == 3 else 1) * dtype.itemsize)


def decode_compressed(msg) -> _Decoded:
    """A ``sensor_msgs/CompressedImage`` (jpeg / png) -> RGB frame."""
    import cv2

    fmt = str(msg.format).lower()
    if "compresseddepth" in fmt:
        raise ConfigError(f"compressed format {msg.format!r} (depth) cannot be anonymized")
    codec = ".png" if "png" in fmt else ".jpg" if ("jpeg" in fmt or "jpg" in fmt or fmt == "") else ""
    if not codec:
        raise ConfigError(f"compressed format {msg.format!r} cannot be anonymized (jpeg and png can)")
    native = cv2.imdecode(np.asarray(msg.data, np.uint8), cv2.IMREAD_UNCHANGED)
    if native is None:
        raise InputError(f"a {codec[1:]} image message cannot be decoded (damaged?)")
    layout = "mono" if native.ndim == 2 else "bgra" if native.shape[2] == 4 else "bgr"
    return _Decoded(_to_rgb8(native, layout), native, layout, codec)


def encode_compressed(msg, dec: _Decoded, frame: Frame):
    from dataclasses import replace

    import cv2

    native = _write_back(dec.native, dec.layout, dec.frame, frame)
    params = [cv2.IMWRITE_JPEG_QUALITY, 95] if dec.codec == ".jpg" else []
    ok, buf = cv2.imencode(dec.codec, native, params)
    if not ok:
        raise OutputError(f"cannot encode a {dec.codec[1:]} image message")
    return replace(msg, data=np.asarray(buf, np.uint8).reshape(-1))


# ---------------------------------------------------------------------------------------------------
# the bag


@dataclass
class TopicStats:
    topic: str
    msgtype: str
    messages: int = 0
    faces: int = 0
    held: int = 0
    fallbacks: int = 0


@dataclass
class BagResult:
    """What :func:`anonymize_bag` did: per image topic counters, copied and left-out messages."""

    target: Path
    images: dict[str, TopicStats] = field(default_factory=dict)
    copied: int = 0
    left_out: dict[str, int] = field(default_factory=dict)  # image topics not selected -> messages
    seconds: float = 0.0

    @property
    def frames(self) -> int:
        return sum(t.messages for t in self.images.values())

    @property
    def faces(self) -> int:
        return sum(t.faces for t in self.images.values())


def image_topics(spec: str | os.PathLike) -> dict[str, str]:
    """Image topics of a bag: topic -> message type."""
    _need_rosbags()
    reader = _open_reader(Path(os.fspath(spec)))
    try:
        return {c.topic: c.msgtype for c in reader.connections if c.msgtype in RAW_IMAGE + COMPRESSED_IMAGE}
    finally:
        reader.close()


def _partial_for(target: Path) -> Path:
    return target.with_name(f".{target.name}.partial")


class _BagWriter:
    """Writes the output bag into a hidden partial beside ``target``; ``commit`` renames it."""

    def __init__(self, src: Path, target: Path, typestore, overwrite: bool):
        self.target = target
        self.ros1 = _is_ros1(src)
        if self.ros1 != (target.suffix.lower() == ".bag"):
            want = "a .bag file" if self.ros1 else "a ROS 2 bag folder (no .bag suffix)"
            raise OutputError(f"output {target}: a {'ROS 1' if self.ros1 else 'ROS 2'} bag is written as {want}")
        if target.exists() and not overwrite:
            raise OutputError(f"{target} already exists (use --overwrite to replace it)")
        if target.exists() and not self.ros1 and not (target / "metadata.yaml").is_file():
            raise OutputError(f"output {target} exists and is not a ROS 2 bag: refusing to replace it")
        self.typestore = typestore
        self.partial = _partial_for(target)
        _remove(self.partial)
        self.map: dict[int, object] = {}
        if self.ros1:
            from rosbags.rosbag1 import Writer

            self.path = self.partial
            self.writer = Writer(self.path)
        else:
            from rosbags.rosbag2 import Writer

            self.partial.mkdir()
            # The bag folder inside the partial gets the target's name (its storage file is named after it).
            self.path = self.partial / target.name
            self.writer = Writer(self.path, version=9, storage_plugin=_storage_plugin(src, target))
        try:
            self.writer.open()
        except Exception as e:  # noqa: BLE001
            _remove(self.partial)
            raise OutputError(f"output {target}: cannot create it ({e})") from None

    def connection(self, conn):
        """The output connection for input connection ``conn`` (same topic, type, definition, QoS)."""
        if conn.id in self.map:
            return self.map[conn.id]
        msgdef = conn.msgdef.data or None
        digest = conn.digest or None
        if self.ros1:
            ext = conn.ext
            out = self.writer.add_connection(conn.topic, conn.msgtype, typestore=self.typestore, msgdef=msgdef,
                                             md5sum=digest, callerid=getattr(ext, "callerid", None),
                                             latching=getattr(ext, "latching", None))
        else:
            ext = conn.ext
            out = self.writer.add_connection(
                conn.topic, conn.msgtype, typestore=self.typestore, msgdef=msgdef, rihs01=digest,
                serialization_format=getattr(ext, "serialization_format", "cdr"),
                offered_qos_profiles=getattr(ext, "offered_qos_profiles", ()))
        self.map[conn.id] = out
        return out

    def write(self, conn, timestamp: int, data) -> None:
        self.writer.write(self.connection(conn), timestamp, data)

    def commit(self) -> Path:
        self.writer.close()
        if self.target.exists():
            old = self.target.with_name(f".{self.target.name}.old")
            _remove(old)
            os.replace(self.target, old)
            os.replace(self.path, self.target)
            _remove(old)
        else:
            os.replace(self.path, self.target)
        _remove(self.partial)
        return self.target

    def abort(self) -> None:
        try:
            self.writer.close()
        except Exception:  # noqa: BLE001 - it is being thrown away
            pass
        _remove(self.partial)


def _remove(p: Path) -> None:
    if p.is_dir() and not p.is_symlink():
        shutil.rmtree(p, ignore_errors=True)
    else:
        try:
            p.unlink()
        except FileNotFoundError:
            pass


def anonymize_bag(src: str | os.PathLike, target: str | os.PathLike, make_anonymizer: Callable[[str], object], *,
                  topics: list[str] | None = None, overwrite: bool = False,
                  progress: Callable[[str, object], None] | None = None) -> BagResult:
    """Copy bag ``src`` to ``target`` with every image message of ``topics`` (default: all image
    topics) anonymized by ``make_anonymizer(topic)`` (called once per topic: its own tracker).

    ``target``: a ``.bag`` file for a ROS 1 input, a bag folder for ROS 2 (``.mcap``/``.db3``
    suffix picks the storage, default: the input's). ``progress(topic, result)`` is called after
    each image message. Raises InputError / ConfigError / OutputError (no output left).
    """
    _need_rosbags()
    src, target = Path(os.fspath(src)), Path(os.fspath(target))
    from faceanon.media.paths import _same

    if _same(src, target):
        raise OutputError(f"output {target} is the input {src}: refusing to overwrite it, choose another -o")
    start = time.perf_counter()
    reader = _open_reader(src)
    try:
        found = {c.topic: c.msgtype for c in reader.connections if c.msgtype in RAW_IMAGE + COMPRESSED_IMAGE}
        if topics:
            missing = [t for t in topics if t not in found]
            if missing:
                have = ", ".join(sorted(found)) or "none"
                raise ConfigError(f"--topics {','.join(missing)}: no such image topic in {src} (image topics: {have})")
            chosen = set(topics)
        else:
            chosen = set(found)
        _preflight(reader, chosen)
        result = BagResult(target)
        for t in sorted(chosen):
            result.images[t] = TopicStats(t, found[t])
        anonymizers: dict[str, object] = {}
        out = _BagWriter(src, target, reader.typestore, overwrite)
        try:
            for conn, timestamp, raw in reader.messages():
                if conn.msgtype not in RAW_IMAGE + COMPRESSED_IMAGE:
                    out.write(conn, timestamp, raw)
                    result.copied += 1
                    continue
                if conn.topic not in chosen:
                    result.left_out[conn.topic] = result.left_out.get(conn.topic, 0) + 1
                    continue
                if conn.topic not in anonymizers:
                    anon = make_anonymizer(conn.topic)
                    anon.reset()
                    anonymizers[conn.topic] = anon
                data = _anonymize_message(reader, conn, raw, anonymizers[conn.topic], result.images[conn.topic],
                                          progress)
                out.write(conn, timestamp, data)
            out.commit()
        except BaseException:
            out.abort()
            raise
    finally:
        reader.close()
    result.seconds = time.perf_counter() - start
    return result


def _preflight(reader, chosen: set[str]) -> None:
    """Decode the first message of every chosen topic, so an encoding that cannot be anonymized
    is refused before anything is written."""
    for topic in sorted(chosen):
        conns = [c for c in reader.connections if c.topic == topic]
        for conn, _, raw in reader.messages(connections=conns):
            _decode(reader, conn, raw)
            break


def _decode(reader, conn, raw):
    msg = reader.deserialize(raw, conn.msgtype)
    try:
        return msg, decode_compressed(msg) if conn.msgtype in COMPRESSED_IMAGE else decode_raw(msg)
    except (ConfigError, InputError) as e:
        raise type(e)(f"topic {conn.topic}: {e} (choose the topics to anonymize with --topics; "
                      "image topics not chosen are left out)") from None


def _anonymize_message(reader, conn, raw, anonymizer, stats: TopicStats, progress):
    compressed = conn.msgtype in COMPRESSED_IMAGE
    msg, dec = _decode(reader, conn, raw)
    res = anonymizer.process(dec.frame)
    new = encode_compressed(msg, dec, res.frame) if compressed else encode_raw(msg, dec, res.frame)
    stats.messages += 1
    stats.faces += len(res.regions) - res.held
    stats.held += res.held
    stats.fallbacks += res.fallbacks
    if progress is not None:
        progress(conn.topic, res)
    ts = reader.typestore
    if reader.is2:
        return bytes(ts.serialize_cdr(new, conn.msgtype, little_endian=bytes(raw[1:2]) == b"\x01"))
    return bytes(ts.serialize_ros1(new, conn.msgtype))


# ---------------------------------------------------------------------------------------------------
# a bag as a frame source (faceanon live)


class BagSource:
    """Frames of one image topic of a bag, RGB uint8, at the recorded rate (``realtime``): each
    frame is yielded when its timestamp is due, measured from the first. ``info`` like other sources."""

    def __init__(self, spec: str | os.PathLike, topic: str | None = None, realtime: bool = True):
        from faceanon.media.sources import _info

        _need_rosbags()
        self.path = Path(os.fspath(spec))
        self.realtime = realtime
        found = image_topics(self.path)
        if not found:
            raise InputError(f"input {self.path}: the bag has no sensor_msgs/Image or CompressedImage topic")
        if topic is not None and topic not in found:
            raise InputError(f"input {self.path}: no image topic {topic} (image topics: {', '.join(sorted(found))})")
        self.topic = topic or sorted(found)[0]
        self._reader = _open_reader(self.path)
        conns = [c for c in self._reader.connections if c.topic == self.topic]
        first = next(self._messages(conns), None)
        if first is None:
            self._reader.close()
            raise InputError(f"input {self.path}: topic {self.topic} has no messages")
        count = sum(c.msgcount for c in conns) or 1
        from fractions import Fraction

        # The rate from the topic's own first timestamps (up to 100 messages).
        stamps = []
        for _, t, _ in self._reader.messages(connections=conns):
            stamps.append(t)
            if len(stamps) >= 100:
                break
        span = (stamps[-1] - stamps[0]) / 1e9
        fps = Fraction(len(stamps) - 1) / Fraction(span).limit_denominator(100000) if span > 0 else Fraction(30)
        span = (self._reader.end_time - self._reader.start_time) / 1e9
        h, w = first[1].shape[:2]
        self.info = _info(w, h, fps.limit_denominator(1001), n_frames=count, duration=span or None,
                          source=str(self.path), kind="bag", extra={"topic": self.topic})
        self._conns = conns
        self._closed = False

    def _messages(self, conns) -> Iterator[tuple[int, Frame]]:
        compressed = {c.id: c.msgtype in COMPRESSED_IMAGE for c in conns}
        for conn, timestamp, raw in self._reader.messages(connections=conns):
            msg = self._reader.deserialize(raw, conn.msgtype)
            dec = decode_compressed(msg) if compressed[conn.id] else decode_raw(msg)
            yield timestamp, dec.frame

    def __iter__(self) -> Iterator[Frame]:
        t0 = wall0 = None
        for timestamp, frame in self._messages(self._conns):
            if self._closed:
                return
            if self.realtime:
                if t0 is None:
                    t0, wall0 = timestamp, time.monotonic()
                delay = (timestamp - t0) / 1e9 - (time.monotonic() - wall0)
                if delay > 0:
                    time.sleep(delay)
            yield frame

    def close(self) -> None:
        if not self._closed:
            self._closed = True
            try:
                self._reader.close()
            except Exception:  # noqa: BLE001 - already closed
                pass

    def __enter__(self) -> BagSource:
        return self

    def __exit__(self, *exc) -> None:
        self.close()


def topic_file_name(topic: str) -> str:
    """``/camera/image_raw`` -> ``camera_image_raw`` (a file name for a topic's frames)."""
    return "_".join(p for p in topic.split("/") if p) or "root"


def export_topics(spec: str | os.PathLike, folder: str | os.PathLike,
                  topics: list[str] | None = None) -> dict[str, Path]:
    """Write each image topic of a bag (default: all) as a lossless video (FFV1 RGB in Matroska)
    ``folder/<topic>.mkv``, one frame per message; returns topic -> file. For ``faceanon eval``."""
    from faceanon.media.sinks import open_sink

    out = Path(os.fspath(folder))
    out.mkdir(parents=True, exist_ok=True)
    chosen = topics if topics is not None else sorted(image_topics(spec))
    files = {}
    for topic in chosen:
        target = out / (topic_file_name(topic) + ".mkv")
        with BagSource(spec, topic, realtime=False) as src:
            with open_sink(target, src.info, codec="ffv1", crf=None, preset=None, pix_fmt="bgr0") as sink:
                for frame in src:
                    sink.write(frame)
        files[topic] = target
    return files
