"""A minimal Matroska writer for one uncompressed rgb24 video track, streamed into ffmpeg's stdin.

Raw video on a pipe (``-f rawvideo``) carries no timestamps: ffmpeg would number the frames at one
constant rate, which re-times variable-frame-rate video. Matroska carries each frame's own
timestamp, and its live-streaming form (a Segment of unknown size, one Cluster per frame, no cues,
no seeking) is small enough to write here: EBML header, Info (TimestampScale 1 ns), one TrackEntry
(``V_UNCOMPRESSED``, ColourSpace ``RGB\\x18`` = rgb24, which ffmpeg's demuxer maps to rawvideo
rgb24), then per frame a Cluster holding a BlockGroup (Block + BlockDuration).

Element ids and layout follow the Matroska specification (RFC 9559).
"""

from __future__ import annotations

_UNKNOWN_SIZE = bytes.fromhex("01FFFFFFFFFFFFFF")


def _size(n: int) -> bytes:
    """EBML variable-length size (the all-ones value of each length is reserved for 'unknown')."""
    for k in range(1, 9):
        if n < (1 << (7 * k)) - 1:
            return (n | (1 << (7 * k))).to_bytes(k, "big")
    raise ValueError(f"EBML size {n} too large")


def _id(element: int) -> bytes:
    return element.to_bytes((element.bit_length() + 7) // 8, "big")


def _el(element: int, payload: bytes) -> bytes:
    return _id(element) + _size(len(payload)) + payload


def _uint(element: int, value: int) -> bytes:
    return _el(element, value.to_bytes(max(1, (value.bit_length() + 7) // 8), "big"))


def stream_header(width: int, height: int) -> bytes:
    """EBML header + Segment (unknown size) + Info + Tracks for ``width`` x ``height`` rgb24."""
    ebml = _el(0x1A45DFA3, _uint(0x4286, 1) + _uint(0x42F7, 1) + _uint(0x42F2, 4) + _uint(0x42F3, 8)
               + _el(0x4282, b"matroska") + _uint(0x4287, 4) + _uint(0x4285, 2))
    info = _el(0x1549A966, _uint(0x2AD7B1, 1) + _el(0x4D80, b"faceanon") + _el(0x5741, b"faceanon"))
    video = _el(0xE0, _uint(0xB0, width) + _uint(0xBA, height) + _el(0x2EB524, b"RGB\x18"))
    track = _el(0xAE, _uint(0xD7, 1) + _uint(0x73C5, 1) + _uint(0x83, 1) + _el(0x86, b"V_UNCOMPRESSED") + video)
    return ebml + _id(0x18538067) + _UNKNOWN_SIZE + info + _el(0x1654AE6B, track)


def frame_header(time_ns: int, duration_ns: int | None, nbytes: int) -> bytes:
    """The bytes that precede ``nbytes`` of frame data: Cluster(Timestamp, BlockGroup(Block ...)).

    The frame data itself is written right after (so a 36 MB frame is never copied to prepend
    this); BlockDuration, when given, follows the Block inside the group, so the caller appends
    :func:`frame_trailer` after the data.
    """
    block_head = b"\x81\x00\x00\x00"  # track 1, relative timestamp 0, no flags
    block = _id(0xA1) + _size(len(block_head) + nbytes) + block_head
    trailer = frame_trailer(duration_ns)
    group = _id(0xA0) + _size(len(block) + nbytes + len(trailer))
    body_len = len(_uint(0xE7, time_ns)) + len(group) + len(block) + nbytes + len(trailer)
    return _id(0x1F43B675) + _size(body_len) + _uint(0xE7, time_ns) + group + block


def frame_trailer(duration_ns: int | None) -> bytes:
    return _uint(0x9B, duration_ns) if duration_ns else b""
