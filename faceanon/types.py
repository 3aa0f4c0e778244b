"""The few data types every part of faceanon shares.

A :data:`Frame` is the one frame format inside the package: a C-contiguous ``(H, W, 3)`` ``uint8``
array in **RGB** order. Conversion from/to BGR happens only at the media edge (``faceanon.media``).

Boxes are ``(x1, y1, x2, y2)`` in pixels of the frame they refer to, float32, with ``x2 > x1`` and
``y2 > y1``; ``x2``/``y2`` are exclusive (a box covering pixel columns 0..9 is ``x1=0, x2=10``).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

Frame = np.ndarray
"""(H, W, 3) uint8 RGB image."""


def check_frame(frame: np.ndarray) -> Frame:
    """Return ``frame`` if it is an (H, W, 3) uint8 array, else raise ``ValueError``."""
    if not isinstance(frame, np.ndarray) or frame.ndim != 3 or frame.shape[2] != 3 or frame.dtype != np.uint8:
        shape = getattr(frame, "shape", None)
        dtype = getattr(frame, "dtype", None)
        raise ValueError(f"expected an (H, W, 3) uint8 RGB frame, got shape={shape} dtype={dtype}")
    return frame


@dataclass(frozen=True)
class Detections:
    """Faces found in one image.

    ``boxes``: (N, 4) float32 x1, y1, x2, y2 in pixels; ``scores``: (N,) float32 in [0, 1];
    ``landmarks``: (N, 5, 2) float32 pixel (x, y) of right eye, left eye, nose, mouth corners, or
    None when the detector gives none.
    """

    boxes: np.ndarray
    scores: np.ndarray
    landmarks: np.ndarray | None = None

    def __post_init__(self) -> None:
        boxes = np.asarray(self.boxes, dtype=np.float32).reshape(-1, 4)
        scores = np.asarray(self.scores, dtype=np.float32).reshape(-1)
        if len(boxes) != len(scores):
            raise ValueError(f"{len(boxes)} boxes but {len(scores)} scores")
        object.__setattr__(self, "boxes", boxes)
        object.__setattr__(self, "scores", scores)
        if self.landmarks is not None:
            lms = np.asarray(self.landmarks, dtype=np.float32).reshape(-1, 5, 2)
            if len(lms) != len(boxes):
                raise ValueError(f"{len(boxes)} boxes but {len(lms)} landmark sets")
            object.__setattr__(self, "landmarks", lms)

    @staticmethod
    def empty() -> Detections:
        return Detections(np.zeros((0, 4), np.float32), np.zeros((0,), np.float32), None)

    def __len__(self) -> int:
        return len(self.boxes)

    def select(self, index: np.ndarray | list[int]) -> Detections:
        """Subset by integer indices or a boolean mask (order kept)."""
        index = np.asarray(index)
        lms = None if self.landmarks is None else self.landmarks[index]
        return Detections(self.boxes[index], self.scores[index], lms)

    def concat(self, other: Detections) -> Detections:
        if self.landmarks is None or other.landmarks is None:
            lms = None
        else:
            lms = np.concatenate([self.landmarks, other.landmarks])
        return Detections(np.concatenate([self.boxes, other.boxes]), np.concatenate([self.scores, other.scores]), lms)

    def transformed(self, scale_x: float, scale_y: float, dx: float = 0.0, dy: float = 0.0) -> Detections:
        """Coordinates mapped by ``p' = p * scale + offset`` (e.g. crop -> frame)."""
        s = np.array([scale_x, scale_y, scale_x, scale_y], np.float32)
        d = np.array([dx, dy, dx, dy], np.float32)
        lms = None
        if self.landmarks is not None:
            lms = self.landmarks * np.array([scale_x, scale_y], np.float32) + np.array([dx, dy], np.float32)
        return Detections(self.boxes * s + d, self.scores.copy(), lms)


@dataclass(frozen=True)
class StreamInfo:
    """What is known about a frame source before (or while) reading it.

    ``fps`` is frames per second (a float; 30000/1001 is kept exact enough for muxing as
    ``fps_fraction``); ``n_frames`` / ``duration`` are None when unknown (cameras, pipes, URLs).
    ``rotation`` is the display rotation in degrees that was already applied to decoded frames
    (frames are always delivered upright); ``has_audio`` says whether an audio track exists to copy.
    """

    width: int
    height: int
    fps: float
    fps_fraction: str = ""
    n_frames: int | None = None
    duration: float | None = None
    rotation: int = 0
    has_audio: bool = False
    source: str = ""
    kind: str = "video"  # video | image | camera | stream | pipe
    extra: dict = field(default_factory=dict)


# The part-map classes (paper §III-D "Training Dataset": 10 facial components + background).
# G outputs logits over these; G^s takes a one-hot map over these; B() of Algorithm 2 is "label != 0".
PART_LABELS: tuple[str, ...] = (
    "background",  # 0
    "skin",  # 1
    "nose",  # 2
    "eyes",  # 3
    "eyebrows",  # 4
    "ears",  # 5
    "mouth",  # 6  inner mouth
    "lip",  # 7
    "hair",  # 8
    "neck",  # 9
    "eyeglass",  # 10
)
N_PARTS = len(PART_LABELS)
SKIN = PART_LABELS.index("skin")
EYES = PART_LABELS.index("eyes")

PALETTE = np.array([[0, 0, 0], [204, 153, 119], [255, 85, 0], [0, 0, 255], [120, 60, 0], [255, 255, 0],
                    [150, 0, 150], [255, 0, 85], [60, 180, 60], [255, 170, 170], [0, 255, 255]], np.uint8)
"""RGB colour per PART_LABELS entry, for pictures of part maps (sample grids, benchmarks)."""


def colorize(labels: np.ndarray) -> np.ndarray:
    """(..., H, W) int labels -> (..., H, W, 3) uint8 RGB picture."""
    return PALETTE[np.clip(labels, 0, N_PARTS - 1)]
