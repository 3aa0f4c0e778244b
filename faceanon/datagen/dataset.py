"""The on-disk part dataset, format ``faceanon.parts/1``::

    DIR/images/<id>.png   RGB uint8 face crop, S x S (S = 64 or 128)
    DIR/parts/<id>.png    uint8 single-channel label map, same size, values 0..10 = PART_LABELS
    DIR/meta.jsonl        one JSON object per sample: {"id": "...", "seed": int, ...}
    DIR/dataset.json      {"format": "faceanon.parts/1", "size": S, "labels": [...PART_LABELS],
                           "n": N, "source": "...", "command": "...", "seed": ...}

``dataset.json`` is written last (by :meth:`PartDatasetWriter.close`), so a folder without it is
an unfinished run. The writer resumes such a run: ids already in ``meta.jsonl`` are kept.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import cv2
import numpy as np

from faceanon.datagen import DATASET_FORMAT
from faceanon.errors import OutputError
from faceanon.types import N_PARTS, PART_LABELS


class PartDatasetWriter:
    """Append samples to ``root``; :meth:`close` writes ``dataset.json``."""

    def __init__(self, root: str | Path, size: int, **info: Any) -> None:
        self.root = Path(root)
        self.size = int(size)
        self.info = info
        try:
            (self.root / "images").mkdir(parents=True, exist_ok=True)
            (self.root / "parts").mkdir(parents=True, exist_ok=True)
        except OSError as e:
            raise OutputError(f"cannot create dataset folder {self.root}: {e.strerror}") from None
        self.ids: list[str] = []
        meta = self.root / "meta.jsonl"
        if meta.exists():  # resume: keep complete samples only
            for line in meta.read_text().splitlines():
                try:
                    rec = json.loads(line)
                except ValueError:
                    continue  # a line cut off by an interruption
                if (self.root / "images" / f"{rec['id']}.png").exists():
                    self.ids.append(rec["id"])
            self._rewrite_meta(meta)
        self._meta = open(meta, "a")

    def _rewrite_meta(self, meta: Path) -> None:
        keep = set(self.ids)
        lines = [ln for ln in meta.read_text().splitlines() if _id_of(ln) in keep]
        meta.write_text("".join(ln + "\n" for ln in lines))

    def __contains__(self, sample_id: str) -> bool:
        return sample_id in set(self.ids)

    def write(self, sample_id: str, image: np.ndarray, parts: np.ndarray, **meta: Any) -> None:
        """image (S, S, 3) uint8 RGB; parts (S, S) uint8 in 0..10; meta: JSON-able values."""
        s = self.size
        if image.shape != (s, s, 3) or image.dtype != np.uint8:
            raise ValueError(f"image must be ({s}, {s}, 3) uint8, got {image.shape} {image.dtype}")
        if parts.shape != (s, s) or parts.dtype != np.uint8 or int(parts.max(initial=0)) >= N_PARTS:
            raise ValueError(f"parts must be ({s}, {s}) uint8 < {N_PARTS}, got {parts.shape} {parts.dtype}")
        ok = cv2.imwrite(str(self.root / "parts" / f"{sample_id}.png"), parts)
        ok &= cv2.imwrite(str(self.root / "images" / f"{sample_id}.png"), cv2.cvtColor(image, cv2.COLOR_RGB2BGR))
        if not ok:
            raise OutputError(f"cannot write sample {sample_id} into {self.root}")
        self._meta.write(json.dumps({"id": sample_id, **meta}) + "\n")
        self._meta.flush()
        self.ids.append(sample_id)

    def close(self, **extra: Any) -> dict[str, Any]:
        """Write ``dataset.json`` and return it."""
        self._meta.close()
        head = {"format": DATASET_FORMAT, "size": self.size, "labels": list(PART_LABELS), "n": len(self.ids),
                **self.info, **extra}
        tmp = self.root / "dataset.json.tmp"
        tmp.write_text(json.dumps(head, indent=2) + "\n")
        tmp.replace(self.root / "dataset.json")
        return head

    def __enter__(self) -> PartDatasetWriter:
        return self

    def __exit__(self, *exc: Any) -> None:
        if not self._meta.closed:
            self._meta.close()


def _id_of(line: str) -> str | None:
    try:
        return json.loads(line)["id"]
    except (ValueError, KeyError, TypeError):
        return None

# The reader is faceanon.training.data.PartsDataset (one reader for the format).
