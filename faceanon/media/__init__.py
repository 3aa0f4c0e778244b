"""Media edge of faceanon: every frame enters and leaves the package here, as RGB uint8.

* :func:`open_source` - video files, images, cameras (``cam:N``, ``/dev/videoN``), stream URLs,
  ``-`` (y4m or raw rgb24 on stdin) -> :class:`FrameSource` (iterable of frames, ``.info``).
* :func:`open_sink` - video files (H.264 + copied audio), images, image patterns, ``-`` (y4m/raw
  on stdout) -> :class:`FrameSink` (``write``, ``close`` = temp-then-rename, ``abort``).
* :func:`classify`, :func:`list_media`, :func:`default_output`, :func:`mirrored_output`,
  :func:`check_output` - path logic.

One real ffmpeg (imageio-ffmpeg's static binary) does all decoding and encoding through pipes; see
:mod:`faceanon.media.ffmpeg` for how stream facts are probed without ffprobe and why children run in
their own process group. Ctrl-C semantics are documented in :mod:`faceanon.media.sinks`.
"""

from faceanon.media.ffmpeg import ffmpeg_exe, probe, snap_fps
from faceanon.media.paths import (
    H264_CONTAINERS,
    IMAGE_EXTS,
    VIDEO_EXTS,
    check_output,
    classify,
    default_output,
    list_media,
    mirrored_output,
    output_ext,
)
from faceanon.media.sinks import FrameSink, ImageSequenceSink, ImageSink, StdoutSink, VideoSink, open_sink
from faceanon.media.sources import (
    FfmpegSource,
    FrameSource,
    ImageSource,
    RawPipeSource,
    Timeline,
    open_source,
    parse_size,
)

__all__ = [
    "open_source", "open_sink", "FrameSource", "FrameSink", "FfmpegSource", "ImageSource", "RawPipeSource",
    "VideoSink", "ImageSink", "ImageSequenceSink", "StdoutSink", "classify", "list_media", "default_output",
    "mirrored_output", "output_ext", "check_output", "probe", "snap_fps", "ffmpeg_exe", "IMAGE_EXTS",
    "VIDEO_EXTS", "H264_CONTAINERS", "Timeline", "parse_size",
]
