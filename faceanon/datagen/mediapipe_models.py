"""MediaPipe FaceMesh and selfie segmentation through ``ai-edge-litert`` (no ``mediapipe`` import).

* FaceMesh (``face_landmark.tflite``): input (1, 192, 192, 3) float32 RGB in [0, 1] of a face crop
  with some margin; outputs 468 x (x, y, z) in input pixels and a face-presence logit.
* Selfie segmentation (``selfie_segmentation.tflite``): input (1, 256, 256, 3) float32 RGB in
  [0, 1]; output (1, 256, 256, 1) person probability.
"""

from __future__ import annotations

from pathlib import Path

import cv2
import numpy as np

from faceanon.errors import ConfigError

N_LANDMARKS = 468


def _interpreter(path: Path, threads: int):
    try:
        from ai_edge_litert.interpreter import Interpreter
    except ImportError:
        raise ConfigError("the data engine needs ai-edge-litert: pip install 'faceanon[data]'") from None
    it = Interpreter(model_path=str(path), num_threads=threads)
    it.allocate_tensors()
    return it


def _to_input(image: np.ndarray, size: int) -> np.ndarray:
    x = cv2.resize(image, (size, size), interpolation=cv2.INTER_CUBIC if image.shape[0] < size else cv2.INTER_AREA)
    return (x.astype(np.float32) / 255.0)[None]


class FaceMesh:
    """468 FaceMesh landmarks of the face filling an RGB crop.

    ``margin`` (fraction of the crop side) is added on every side by edge replication before the
    crop is resized to 192x192, because FaceMesh was trained on crops with margin around the face
    and tight 64x64 DCGAN faces otherwise get lower presence scores.
    """

    def __init__(self, model_path: Path, threads: int = 1, margin: float = 0.1) -> None:
        self.it = _interpreter(model_path, threads)
        self.margin = margin
        self._in = self.it.get_input_details()[0]["index"]
        outs = {int(np.prod(d["shape"])): d["index"] for d in self.it.get_output_details()}
        self._lm, self._score = outs[N_LANDMARKS * 3], outs[1]

    def __call__(self, image: np.ndarray) -> tuple[np.ndarray, float]:
        """image (H, W, 3) uint8 RGB -> (landmarks (468, 3) float32 in image pixels, presence in [0,1]).

        x, y are in pixels of ``image`` (pixel centres at integer + 0.5 convention of the model's
        input grid, mapped back linearly); z is relative depth in the same scale as x.
        """
        h, w = image.shape[:2]
        py, px = int(round(h * self.margin)), int(round(w * self.margin))
        padded = cv2.copyMakeBorder(image, py, py, px, px, cv2.BORDER_REPLICATE) if py or px else image
        self.it.set_tensor(self._in, _to_input(padded, 192))
        self.it.invoke()
        lm = self.it.get_tensor(self._lm).reshape(N_LANDMARKS, 3).astype(np.float32)
        sx, sy = padded.shape[1] / 192.0, padded.shape[0] / 192.0
        lm[:, 0] = lm[:, 0] * sx - px
        lm[:, 1] = lm[:, 1] * sy - py
        lm[:, 2] *= sx
        logit = float(self.it.get_tensor(self._score).reshape(()))
        return lm, float(1.0 / (1.0 + np.exp(-logit)))


class SelfieSegmenter:
    """Person probability map of an RGB image."""

    def __init__(self, model_path: Path, threads: int = 1) -> None:
        self.it = _interpreter(model_path, threads)
        self._in = self.it.get_input_details()[0]["index"]
        self._out = self.it.get_output_details()[0]["index"]

    def __call__(self, image: np.ndarray, out_size: int | None = None) -> np.ndarray:
        """image (H, W, 3) uint8 RGB -> (out_size or H, out_size or W) float32 in [0, 1]."""
        self.it.set_tensor(self._in, _to_input(image, 256))
        self.it.invoke()
        prob = self.it.get_tensor(self._out)[0, :, :, 0]
        h, w = (out_size, out_size) if out_size else image.shape[:2]
        return cv2.resize(prob, (w, h), interpolation=cv2.INTER_LINEAR).clip(0.0, 1.0)
