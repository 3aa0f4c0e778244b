"""Evaluation: identity distance, leaks, preserved perception and speed (paper §IV).

* :mod:`~faceanon.evaluation.identity` -- dlib ResNet descriptors (the ``eval`` extra), Euclidean
  distance, the same-person / different-people criterion, re-identification rate at 0.6.
* :mod:`~faceanon.evaluation.perception` -- ORB keypoints inside / outside face regions, pixels
  outside them (exact and beyond codec noise), monocular visual odometry and trajectory error.
* :mod:`~faceanon.evaluation.pairing` -- which files are compared (:func:`match_inputs`, :func:`list_inputs`).
* :mod:`~faceanon.evaluation.frame_measure` -- one frame: :func:`measure` -> :class:`FrameMeasure` (faces,
  identity distance, leaks, ORB, background).
* :mod:`~faceanon.evaluation.evaluate` -- the per-file evaluator (crops, VO), :func:`evaluate_pairs`
  (files on disk), :func:`evaluate_run` (anonymize, then evaluate).
* :mod:`~faceanon.evaluation.report` -- :func:`build_report`, ``report.json`` + ``report.md`` with PNG plots.
* :mod:`~faceanon.evaluation.synthetic` -- a moving-camera clip with known motion (VO checks).
* :mod:`~faceanon.evaluation.segmentation` -- part-map agreement (mIoU); :mod:`~faceanon.evaluation.real_faces`
  -- the public real faces the shipped weights are measured on (benchmarks/eval_default_weights.py).

    >>> from faceanon.evaluation import EvalOptions, build_report, evaluate_pairs, match_inputs
"""

from faceanon.evaluation.evaluate import ItemEvaluator, evaluate_pairs, evaluate_run
from faceanon.evaluation.frame_measure import DEFINITIONS, EvalOptions, FrameMeasure, measure
from faceanon.evaluation.identity import REID_THRESHOLD, dlib_available, load_recognizer
from faceanon.evaluation.pairing import Pair, list_inputs, match_inputs
from faceanon.evaluation.report import build_report, write_report

__all__ = [
    "DEFINITIONS",
    "REID_THRESHOLD",
    "EvalOptions",
    "FrameMeasure",
    "ItemEvaluator",
    "Pair",
    "build_report",
    "dlib_available",
    "evaluate_pairs",
    "evaluate_run",
    "list_inputs",
    "load_recognizer",
    "match_inputs",
    "measure",
    "write_report",
]
