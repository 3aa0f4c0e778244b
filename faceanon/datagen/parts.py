"""FaceMesh landmarks + a person mask -> a part map over :data:`faceanon.types.PART_LABELS`.

The polygons are ordered index lists over the 468 FaceMesh points (same point numbering as
MediaPipe's FaceMesh topology). Inner parts (skin, nose, eyebrows, eyes, lips, inner mouth) come
from the landmarks; outside the face oval the person mask and a skin-colour model split the rest:

* skin-coloured person pixels above the eyebrows -> skin (forehead above the mesh's top),
* skin-coloured person pixels beside the face between eyebrow and mouth height -> ears within a
  band of 0.15 face widths next to the oval, skin further out,
* skin-coloured person pixels below the mouth -> neck,
* other person pixels -> hair (below the chin only outside the jaw's width; under the chin they
  are clothes -> background).

Eyeglasses (10) are never labelled: FaceMesh says nothing about them.
Rasterization is done at ``supersample`` times the output size and reduced by per-class area
vote, so sub-pixel parts (eyes at 64x64) keep their share.
"""

from __future__ import annotations

import cv2
import numpy as np

from faceanon.partmaps import lab_model, mahalanobis
from faceanon.types import N_PARTS, PART_LABELS

L = {name: i for i, name in enumerate(PART_LABELS)}

FACE_OVAL = (10, 338, 297, 332, 284, 251, 389, 356, 454, 323, 361, 288, 397, 365, 379, 378, 400, 377,
             152, 148, 176, 149, 150, 136, 172, 58, 132, 93, 234, 127, 162, 21, 54, 103, 67, 109)
LIPS_OUTER_UPPER = (61, 185, 40, 39, 37, 0, 267, 269, 270, 409, 291)
LIPS_OUTER_LOWER = (291, 375, 321, 405, 314, 17, 84, 181, 91, 146, 61)
LIPS_INNER_UPPER = (78, 191, 80, 81, 82, 13, 312, 311, 310, 415, 308)
LIPS_INNER_LOWER = (308, 324, 318, 402, 317, 14, 87, 178, 88, 95, 78)
UPPER_LIP = LIPS_OUTER_UPPER + tuple(reversed(LIPS_INNER_UPPER))
LOWER_LIP = LIPS_OUTER_LOWER + tuple(reversed(LIPS_INNER_LOWER))
INNER_MOUTH = LIPS_INNER_UPPER + LIPS_INNER_LOWER[1:-1]
RIGHT_EYE = (33, 246, 161, 160, 159, 158, 157, 173, 133, 155, 154, 153, 145, 144, 163, 7)
LEFT_EYE = (263, 466, 388, 387, 386, 385, 384, 398, 362, 382, 381, 380, 374, 373, 390, 249)
RIGHT_EYEBROW = (70, 63, 105, 66, 107, 55, 65, 52, 53, 46)
LEFT_EYEBROW = (300, 293, 334, 296, 336, 285, 295, 282, 283, 276)
# Nose: convex hull of the bridge line and the ring round tip and alae.
NOSE_POINTS = (168, 6, 197, 195, 5, 4, 1, 19, 94, 2, 98, 97, 326, 327, 294, 278, 344, 440, 275, 45, 220,
               115, 48, 64)
CHIN = 152
MOUTH_CORNERS = (61, 291)
BROW_POINTS = RIGHT_EYEBROW + LEFT_EYEBROW
JAW_SIDES = (172, 397)  # jaw corners: the neck lies between them
OVAL_SIDES = (234, 454)  # widest oval points, next to the ears
EAR_BAND = 0.15  # ear width as a share of the face width

# (label, polygon, convex?) painted in this order; later ones win.
_INNER = (
    ("skin", FACE_OVAL, False),
    ("nose", NOSE_POINTS, True),
    ("eyebrows", RIGHT_EYEBROW, False),
    ("eyebrows", LEFT_EYEBROW, False),
    ("eyes", RIGHT_EYE, False),
    ("eyes", LEFT_EYE, False),
    ("lip", UPPER_LIP, False),
    ("lip", LOWER_LIP, False),
    ("mouth", INNER_MOUTH, False),
)

_SHIFT = 4  # cv2.fillPoly fixed-point bits


def _fill(canvas: np.ndarray, pts: np.ndarray, value: int, convex: bool) -> None:
    p = np.round(pts * (1 << _SHIFT)).astype(np.int32)
    if convex:
        p = cv2.convexHull(p)
    cv2.fillPoly(canvas, [p.reshape(-1, 1, 2)], int(value), lineType=cv2.LINE_8, shift=_SHIFT)


def rasterize_inner(landmarks: np.ndarray, size: int, supersample: int = 4) -> np.ndarray:
    """Landmark polygons only: (size*ss, size*ss) uint8 labels (0 outside the face oval).

    ``landmarks``: (468, 2+) float pixel coordinates in the ``size`` x ``size`` image (pixel
    centre of column j at x = j + 0.5).
    """
    s = size * supersample
    canvas = np.zeros((s, s), np.uint8)
    xy = np.asarray(landmarks, np.float32)[:, :2] * supersample - 0.5
    for name, poly, convex in _INNER:
        _fill(canvas, xy[list(poly)], L[name], convex)
    return canvas


def skin_model(image: np.ndarray, skin_mask: np.ndarray) -> tuple[np.ndarray, np.ndarray] | None:
    """Mean and inverse covariance of skin pixels in CIE Lab (float), or None if too few; fitted on
    the central 80 % in lightness (:func:`faceanon.partmaps.lab_model`)."""
    lab = cv2.cvtColor(image, cv2.COLOR_RGB2LAB).reshape(-1, 3).astype(np.float32)
    return lab_model(lab[skin_mask.reshape(-1)], trim=True, min_px=20)


def skin_likeness(image: np.ndarray, model: tuple[np.ndarray, np.ndarray]) -> np.ndarray:
    """(H, W) squared Mahalanobis distance of every pixel to the skin model."""
    return mahalanobis(cv2.cvtColor(image, cv2.COLOR_RGB2LAB).astype(np.float32), model)


def part_map(image: np.ndarray, landmarks: np.ndarray, person: np.ndarray, supersample: int = 4,
             skin_thr: float = 12.0) -> np.ndarray:
    """The (S, S) uint8 part map of one face.

    ``image``: (S, S, 3) uint8 RGB; ``landmarks``: (468, 2+) float in its pixels; ``person``:
    (S, S) float person probability in [0, 1]. Values are indices into ``PART_LABELS``.
    """
    size = image.shape[0]
    if image.shape[:2] != (size, size) or person.shape != (size, size):
        raise ValueError(f"need a square image and a same-size person mask, got {image.shape}, {person.shape}")
    ss = supersample
    inner = rasterize_inner(landmarks, size, ss)
    big_img = cv2.resize(image, (size * ss, size * ss), interpolation=cv2.INTER_LINEAR)
    big_person = cv2.resize(person, (size * ss, size * ss), interpolation=cv2.INTER_LINEAR) > 0.5
    outside = (inner == 0) & big_person

    model = skin_model(big_img, inner == L["skin"])
    skinlike = (skin_likeness(big_img, model) < skin_thr) if model is not None else np.zeros_like(outside)
    lm = np.asarray(landmarks, np.float32)[:, :2] * ss
    y_brow = float(lm[list(BROW_POINTS), 1].mean())
    y_mouth = float(lm[list(MOUTH_CORNERS), 1].mean())
    y_chin = float(lm[CHIN, 1])
    x_jaw = np.sort(lm[list(JAW_SIDES), 0])
    yy, xx = np.mgrid[0: size * ss, 0: size * ss].astype(np.float32) + 0.5
    under_chin = (xx >= x_jaw[0]) & (xx <= x_jaw[1]) & (yy > y_chin)

    out = inner.copy()
    out[outside & ~skinlike & ~under_chin] = L["hair"]
    out[outside & skinlike & (yy < y_brow)] = L["skin"]
    # ears only in a narrow band beside the oval; skin-coloured pixels further out are cheek skin
    x_oval = np.sort(lm[list(OVAL_SIDES), 0])
    band = EAR_BAND * float(x_oval[1] - x_oval[0])
    beside = ((xx < x_oval[0]) & (xx > x_oval[0] - band)) | ((xx > x_oval[1]) & (xx < x_oval[1] + band))
    lateral = outside & skinlike & (yy >= y_brow) & (yy < y_mouth)
    out[lateral] = L["skin"]
    out[lateral & beside] = L["ears"]
    out[outside & skinlike & (yy >= y_mouth)] = L["neck"]
    return downsample_labels(out, ss)


def downsample_labels(labels: np.ndarray, factor: int) -> np.ndarray:
    """Reduce a label map by ``factor`` with a per-class area vote (ties -> lower label)."""
    if factor == 1:
        return labels.astype(np.uint8)
    h, w = labels.shape[0] // factor, labels.shape[1] // factor
    onehot = np.eye(N_PARTS, dtype=np.float32)[labels[: h * factor, : w * factor]]
    votes = cv2.resize(onehot, (w, h), interpolation=cv2.INTER_AREA)  # area mean of each class
    return np.argmax(votes.reshape(h, w, N_PARTS), axis=-1).astype(np.uint8)
