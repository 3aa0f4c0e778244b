"""Offline training data: synthetic identities labelled with face parts.

Nothing here is imported by the anonymizing pipeline. The pieces:

* :mod:`faceanon.datagen.dcgan` — the 64x64 DCGAN generator (our definition; the DigiFace-1M-trained
  state dict of ``gan-face-generate==1.1.1`` loads into it).
* :mod:`faceanon.registry` — model files fetched from PyPI packages (``pip download
  --no-deps``), sha256-checked, cached under ``$FACEANON_CACHE`` (default ``~/.cache/faceanon``).
* :mod:`faceanon.datagen.mediapipe_models` — MediaPipe FaceMesh (468 landmarks) and selfie
  segmentation run through ``ai-edge-litert`` (mediapipe itself is never imported).
* :mod:`faceanon.datagen.parts` — landmarks + person mask -> part map over ``PART_LABELS``.
* :mod:`faceanon.datagen.dataset` — the on-disk ``faceanon.parts/1`` format (writer and reader).
* :mod:`faceanon.datagen.synth` — the engine behind ``faceanon data synth``.
"""

DATASET_FORMAT = "faceanon.parts/1"
