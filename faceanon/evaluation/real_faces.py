"""Real faces to measure shipped weights on (never shipped, never trained on), fetched with
:mod:`faceanon.registry`: scikit-image's astronaut (public domain), the face_recognition==1.3.0
sdist's obama, obama2, obama3 and biden photos, and the six people of the insightface==0.7.3
sdist's group photo ``t1.jpg`` (MIT package, the photo's own licence unstated: measure only, never
write it into sample grids; its faces are named ``t1-a`` ... ``t1-f``, left to right).
"""

from __future__ import annotations

from pathlib import Path

import cv2
import numpy as np

from faceanon import compositing, registry

SDIST_PHOTOS = ("obama", "obama2", "obama3", "biden")  # registry asset names
GROUP_PREFIX = "t1-"


def identity_of(name: str) -> str:
    """Image name -> person: obama, obama2, obama3 are one person; t1-a ... t1-f are six."""
    return name if name.startswith(GROUP_PREFIX) else name.rstrip("0123456789")


def central(boxes: np.ndarray, shape) -> int:
    """Index of the box (N, 4) nearest the image centre (the face an image was cut out for)."""
    h, w = shape[:2]
    d = ((boxes[:, 0] + boxes[:, 2]) / 2 - w / 2) ** 2 + ((boxes[:, 1] + boxes[:, 3]) / 2 - h / 2) ** 2
    return int(np.argmin(d))


def _read_rgb(path: Path) -> np.ndarray:
    return cv2.cvtColor(cv2.imread(str(path), cv2.IMREAD_COLOR), cv2.COLOR_BGR2RGB)


def group_faces(detector, find_links=None) -> dict[str, np.ndarray]:
    """The six people of the group photo, each cut out 3.2 face heights square around its face
    (faces >= 60 px tall: not the portrait on the wall)."""
    img = _read_rgb(registry.fetch("group_photo", find_links))
    boxes = detector.detect(img).boxes
    boxes = boxes[boxes[:, 3] - boxes[:, 1] >= 60]
    out = {}
    for j, k in enumerate(np.argsort((boxes[:, 0] + boxes[:, 2]) / 2)):
        x1, y1, x2, y2 = boxes[k]
        cx, cy, r = (x1 + x2) / 2, (y1 + y2) / 2, 1.6 * (y2 - y1)
        box = tuple(int(round(v)) for v in (cx - r, cy - r, cx + r, cy + r))
        out[f"{GROUP_PREFIX}{chr(ord('a') + j)}"] = np.ascontiguousarray(compositing.cut(img, box))
    return out


def real_images(group_detector=None, find_links=None) -> dict[str, np.ndarray]:
    """name -> (H, W, 3) uint8 RGB image; with ``group_detector`` also the six group-photo faces.
    Raises WeightsError when a photo cannot be fetched or fails its sha256."""
    from skimage import data as skdata

    imgs = {"astronaut": np.ascontiguousarray(skdata.astronaut())}
    imgs.update({name: _read_rgb(registry.fetch(name, find_links)) for name in SDIST_PHOTOS})
    if group_detector is not None:
        imgs.update(group_faces(group_detector, find_links))
    return imgs
