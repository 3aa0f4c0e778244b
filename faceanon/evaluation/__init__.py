"""Evaluation: identity distance, leaks, preserved perception and speed (paper §IV).

* :mod:`~faceanon.evaluation.identity` -- dlib ResNet descriptors (the ``eval`` extra), Euclidean
  distance, the same-person / different-people criterion, re-identification rate at 0.6.
* :mod:`~faceanon.evaluation.perception` -- ORB keypoints inside / outside face regions, pixels
  outside them (exact and beyond codec noise), monocular visual odometry and trajectory error.
* :mod:`~faceanon.evaluation.evaluate` -- pairing inputs, the per-file evaluator (leaks, crops),
  :func:`evaluate_pairs` (files on disk), :func:`evaluate_run` (anonymize, then evaluate),
  :func:`build_report`.
* :mod:`~faceanon.evaluation.report` -- ``report.json`` + ``report.md`` with PNG plots.
* :mod:`~faceanon.evaluation.synthetic` -- a moving-camera clip with known motion (VO checks).

    >>> from faceanon.evaluation import EvalOptions, build_report, evaluate_pairs, match_inputs
"""

from faceanon.evaluation.evaluate import (
    DEFINITIONS,
    EvalOptions,
    ItemEvaluator,
    Pair,
    build_report,
    evaluate_pairs,
    evaluate_run,
    list_inputs,
    match_inputs,
)
from faceanon.evaluation.identity import REID_THRESHOLD, dlib_available, load_recognizer
from faceanon.evaluation.report import write_report

__all__ = [
    "DEFINITIONS",
    "REID_THRESHOLD",
    "EvalOptions",
    "ItemEvaluator",
    "Pair",
    "build_report",
    "dlib_available",
    "evaluate_pairs",
    "evaluate_run",
    "list_inputs",
    "load_recognizer",
    "match_inputs",
    "write_report",
]
