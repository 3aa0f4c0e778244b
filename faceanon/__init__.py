"""faceanon: replace every face in video with a synthesized face that belongs to nobody.

Implements Lee et al., "Privacy-Protection Drone Patrol System based on Face Anonymization":
face detection with repeated tight detection, a segmentation generator G (photo -> part map), a
synthesis generator G^s (part map -> new face) and background-preserving compositing (Algorithm 2).

    >>> from faceanon import load_anonymizer
    >>> anonymize = load_anonymizer(mode="blur")
    >>> out = anonymize(frame)          # frame: (H, W, 3) uint8 RGB

Importing ``faceanon`` is cheap; torch and the detector load on first use.
"""

from __future__ import annotations

__version__ = "0.1.0"
__all__ = ["Anonymizer", "load_anonymizer", "Detections", "StreamInfo", "__version__"]

from faceanon.types import Detections, StreamInfo


def __getattr__(name: str):
    # Lazy: `import faceanon` must not import torch/cv2 networks (CLI start-up, --help).
    if name in ("Anonymizer", "load_anonymizer"):
        from faceanon import pipeline

        return getattr(pipeline, name)
    raise AttributeError(f"module 'faceanon' has no attribute {name!r}")
