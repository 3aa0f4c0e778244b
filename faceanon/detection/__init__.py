"""Face detection: the :class:`Detector` protocol, the shipped CenterFace detector, small-face
tiling/recheck, and :func:`refine` (the paper's repeated tight detection, Algorithm 2 step 2).

    >>> from faceanon.config import DetectionConfig, RefineConfig
    >>> from faceanon.detection import load_detector, refine_all
    >>> detector = load_detector(DetectionConfig())          # verifies weights/centerface.onnx
    >>> faces = detector.detect(frame)                        # frame: (H, W, 3) uint8 RGB
    >>> faces = refine_all(detector, frame, faces, RefineConfig())
"""

from faceanon.detection.base import Detector, cut, detect_many
from faceanon.detection.centerface import CenterFaceDetector, OpenCVNet, OrtNet
from faceanon.detection.load import load_detector, onnxruntime_available
from faceanon.detection.refine import Refined, refine, refine_all
from faceanon.detection.tiled import TiledDetector

__all__ = [
    "CenterFaceDetector",
    "Detector",
    "OpenCVNet",
    "OrtNet",
    "Refined",
    "TiledDetector",
    "cut",
    "detect_many",
    "load_detector",
    "onnxruntime_available",
    "refine",
    "refine_all",
]
