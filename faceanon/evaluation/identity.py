"""Identity distance with an independent recognizer: dlib's ResNet face descriptor.

The pipeline never uses this model, so it can judge the pipeline. It plays the part of the paper's
siamese network (§IV, Table 1): a face becomes a 128-d descriptor and two faces are compared by
:data:`DISTANCE_DEFINITION`. dlib's convention (LFW 99.38 %) is that two faces closer than
:data:`REID_THRESHOLD` = 0.6 are the same person.

Files come from the ``face-recognition-models==0.3.0`` package (CC0; the ``faceanon[eval]``
extra installs it with ``dlib``): ``dlib_face_recognition_resnet_model_v1.dat`` and
``shape_predictor_5_face_landmarks.dat``. Nothing here imports dlib until :func:`load_recognizer`
is called, so the rest of the evaluation works (and reports identity as unavailable) without it.
"""

from __future__ import annotations

import importlib.util
import itertools
import os
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from faceanon import geometry
from faceanon.errors import ConfigError, WeightsError
from faceanon.types import Detections, check_frame

REID_THRESHOLD = 0.6
DISTANCE_DEFINITION = (
    "Euclidean (L2) distance between the 128-d dlib ResNet face descriptors "
    "(dlib_face_recognition_resnet_model_v1, 150x150 chip aligned on the 5-point shape predictor, "
    "padding 0.25, no jitter) of the two faces; 0 = identical face image; dlib's convention is that "
    f"a distance < {REID_THRESHOLD} means the same person"
)
INSTALL_HINT = "install the evaluation extra: pip install 'faceanon[eval]' (dlib, face-recognition-models==0.3.0)"

RECOGNIZER_FILE = "dlib_face_recognition_resnet_model_v1.dat"
PREDICTOR_FILE = "shape_predictor_5_face_landmarks.dat"
# sha256 of the two files as shipped in face-recognition-models==0.3.0 (checked before loading).
MODEL_SHA256 = {
    RECOGNIZER_FILE: "55533b28a95800a551ba546ba62fe69625c7e95a7061c338adffead08719da30",
    PREDICTOR_FILE: "c4b1e9804792707d3a405c2c16a80a20269e6675021f64a41d30fffafbc41888",
}
_ENV = "FACEANON_DLIB_MODELS"


def dlib_available() -> bool:
    """Whether ``dlib`` and ``face_recognition_models`` can be imported (without importing them)."""
    return importlib.util.find_spec("dlib") is not None and model_dir() is not None


def model_dir() -> Path | None:
    """Folder holding the two ``.dat`` files: ``$FACEANON_DLIB_MODELS`` if set, else the installed
    ``face_recognition_models/models`` package folder; None when neither exists."""
    env = os.environ.get(_ENV)
    if env:
        return Path(env)
    spec = importlib.util.find_spec("face_recognition_models")
    if spec is None or not spec.submodule_search_locations:
        return None
    path = Path(next(iter(spec.submodule_search_locations))) / "models"
    return path if path.is_dir() else None


def _checked(directory: Path, name: str) -> str:
    from faceanon.weights import verify

    path = directory / name
    if not path.is_file():
        raise WeightsError(f"dlib model file {path} is missing; {INSTALL_HINT}")
    if MODEL_SHA256.get(name):
        verify(path, MODEL_SHA256[name])
    return str(path)


def dlib_rect(box) -> Any:
    """dlib.rectangle for a float x1y1x2y2 box (exclusive ends; dlib's right/bottom are inclusive)."""
    import dlib

    x1, y1, x2, y2 = geometry.to_int(box)
    return dlib.rectangle(x1, y1, max(x1, x2 - 1), max(y1, y2 - 1))


@dataclass
class FaceRecognizer:
    """dlib's 5-point shape predictor + ResNet descriptor + HOG frontal face detector.

    Built from ready dlib objects (see :func:`load_recognizer`). Frames are (H, W, 3) uint8 RGB,
    which is what dlib expects; boxes are float x1y1x2y2 frame pixels, exclusive ends.
    """

    predictor: Any
    recognizer: Any
    hog: Any

    def landmarks(self, frame: np.ndarray, boxes) -> np.ndarray:
        """(N, 5, 2) float32 dlib 5-point landmarks (eye corners, nose base) for each box."""
        frame = np.ascontiguousarray(check_frame(frame))
        out = []
        for box in geometry.as_boxes(boxes):
            shape = self.predictor(frame, dlib_rect(box))
            out.append([(shape.part(i).x, shape.part(i).y) for i in range(shape.num_parts)])
        return np.asarray(out, np.float32).reshape(-1, 5, 2)

    def embed(self, frame: np.ndarray, boxes) -> np.ndarray:
        """(N, 128) float64 descriptors of the faces in ``boxes`` of ``frame``.

        The shape predictor always places its 5 points inside the given box, so every box gets a
        descriptor (also a blurred or replaced face: that is the point of measuring it).
        """
        import dlib

        frame = np.ascontiguousarray(check_frame(frame))
        boxes = geometry.as_boxes(boxes)
        if len(boxes) == 0:
            return np.zeros((0, 128), np.float64)
        shapes = dlib.full_object_detections()
        for box in boxes:
            shapes.append(self.predictor(frame, dlib_rect(box)))
        descs = self.recognizer.compute_face_descriptor(frame, shapes, 0, 0.25)
        return np.asarray([np.asarray(d) for d in descs], np.float64).reshape(-1, 128)

    def detect(self, frame: np.ndarray, upsample: int = 1) -> Detections:
        """Faces found by dlib's HOG frontal detector (independent of the pipeline's detector).

        ``upsample`` doubles the image that many times first (the HOG window is 80 px: upsample 1
        finds faces down to ~40 px). Scores are the SVM margins mapped to (0, 1) by a sigmoid.
        """
        frame = np.ascontiguousarray(check_frame(frame))
        rects, scores, _ = self.hog.run(frame, int(upsample), 0.0)
        if not rects:
            return Detections.empty()
        h, w = frame.shape[:2]
        boxes = np.array([[r.left(), r.top(), r.right() + 1, r.bottom() + 1] for r in rects], np.float32)
        boxes = geometry.clip(boxes, w, h)
        keep = (boxes[:, 2] > boxes[:, 0]) & (boxes[:, 3] > boxes[:, 1])
        s = 1.0 / (1.0 + np.exp(-np.asarray(scores, np.float32)))
        return Detections(boxes[keep], s[keep])


def load_recognizer(directory: Path | None = None) -> FaceRecognizer:
    """Load the dlib models. Raises :class:`ConfigError` when dlib is not installed and
    :class:`WeightsError` when the model files are missing or fail their sha256."""
    if importlib.util.find_spec("dlib") is None:
        raise ConfigError(f"identity evaluation needs dlib; {INSTALL_HINT}")
    directory = directory or model_dir()
    if directory is None:
        raise WeightsError(f"the dlib model files were not found; {INSTALL_HINT}")
    import dlib

    predictor = dlib.shape_predictor(_checked(directory, PREDICTOR_FILE))
    recognizer = dlib.face_recognition_model_v1(_checked(directory, RECOGNIZER_FILE))
    return FaceRecognizer(predictor, recognizer, dlib.get_frontal_face_detector())


def distances(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """(N, M) Euclidean distances between descriptors ``a`` (N, D) and ``b`` (M, D)."""
    a = np.asarray(a, np.float64).reshape(-1, 128)
    b = np.asarray(b, np.float64).reshape(-1, 128)
    return np.sqrt(np.maximum(((a[:, None, :] - b[None, :, :]) ** 2).sum(-1), 0.0))


def summarize(values) -> dict[str, float | int | None]:
    """{"n", "mean", "std", "min", "max"} of a list of distances (None entries when empty)."""
    v = np.asarray(list(values), np.float64)
    if v.size == 0:
        return {"n": 0, "mean": None, "std": None, "min": None, "max": None}
    return {"n": int(v.size), "mean": float(v.mean()), "std": float(v.std()), "min": float(v.min()),
            "max": float(v.max())}


def criterion(embeddings: np.ndarray, identities: list[str]) -> dict[str, dict]:
    """The paper's "criterion" columns from data with known identities.

    ``embeddings`` (N, 128) of original faces, ``identities`` N labels (e.g. the folder a photo
    is in). Every unordered pair is used once: pairs with equal labels go to ``same_person``,
    others to ``different_people``. Two faces of the same label that are the same image are
    still counted (the caller passes one face per photo).
    """
    same, diff = [], []
    emb = np.asarray(embeddings, np.float64).reshape(-1, 128)
    if len(emb) != len(identities):
        raise ValueError(f"{len(emb)} embeddings but {len(identities)} identity labels")
    d = distances(emb, emb)
    for i, j in itertools.combinations(range(len(emb)), 2):
        (same if identities[i] == identities[j] else diff).append(float(d[i, j]))
    return {"same_person": summarize(same), "different_people": summarize(diff)}


def reid_rate(original_vs_anonymized, threshold: float = REID_THRESHOLD) -> float | None:
    """Share of faces whose anonymized version is still closer than ``threshold`` to the original."""
    v = np.asarray(list(original_vs_anonymized), np.float64)
    return None if v.size == 0 else float((v < threshold).mean())


def found_at(dets: Detections, box, min_iou: float = 0.3) -> bool:
    """Whether one of ``dets`` overlaps ``box`` with IoU > ``min_iou``."""
    return bool(len(dets) and float(np.max(geometry.iou(box, dets.boxes))) > min_iou)


def hog_finds(recognizer: FaceRecognizer, frame: np.ndarray, box, upsample: int | None = None) -> bool:
    """Whether dlib's HOG finds a face at ``box``; ``upsample`` None picks it from the box height so
    the 80 px HOG window reaches faces down to ~20 px."""
    if upsample is None:
        h = float(box[3] - box[1])
        upsample = 0 if h >= 80 else 1 if h >= 40 else 2
    return found_at(recognizer.detect(frame, upsample=upsample), box)


def distance_at(recognizer: FaceRecognizer, original: np.ndarray, anonymized: np.ndarray, box) -> float:
    """dlib distance between the face at ``box`` of ``original`` and the same box of ``anonymized``."""
    e = recognizer.embed(original, box)[0], recognizer.embed(anonymized, box)[0]
    return float(np.linalg.norm(e[0] - e[1]))
