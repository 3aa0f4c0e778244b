"""Agreement of two part maps over ``faceanon.types.PART_LABELS``: confusion matrix, per-class IoU, mIoU."""

from __future__ import annotations

import numpy as np

from faceanon.types import N_PARTS, PART_LABELS


def confusion(pred: np.ndarray, truth: np.ndarray) -> np.ndarray:
    """(N_PARTS, N_PARTS) int64 counts: row = true label, column = predicted label."""
    idx = truth.reshape(-1).astype(np.int64) * N_PARTS + pred.reshape(-1)
    return np.bincount(idx, minlength=N_PARTS ** 2).reshape(N_PARTS, N_PARTS)


def iou_table(cm: np.ndarray) -> dict[str, float]:
    """IoU per class present in the truth (by label name), "mIoU" (their mean) and "pixel_acc"."""
    out = {}
    for c in range(N_PARTS):
        gt, pr, tp = cm[c].sum(), cm[:, c].sum(), cm[c, c]
        if gt > 0:
            out[PART_LABELS[c]] = float(tp / (gt + pr - tp))
    out["mIoU"] = float(np.mean(list(out.values()))) if out else float("nan")
    out["pixel_acc"] = float(np.trace(cm) / max(1, cm.sum()))
    return out
