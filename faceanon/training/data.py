"""Training data: the ``faceanon.parts/1`` reader, the CelebAMask-HQ reader (merged to the paper's
10 components + background, on face-detector crops), and the Algorithm-1 sampler that draws
(x, y) and x~ ≠ x with the paper's several-resolutions augmentation.

On-disk ``faceanon.parts/1`` (shared with ``faceanon data``)::

    DIR/images/<id>.png   RGB uint8 face crop, S x S
    DIR/parts/<id>.png    uint8 single-channel label map, same size, values 0..10 = PART_LABELS
    DIR/meta.jsonl        one JSON object per sample: {"id": "...", ...}
    DIR/dataset.json      {"format": "faceanon.parts/1", "size": S, "labels": [...], "n": N, "source": ...}
"""

from __future__ import annotations

import json
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import cv2
import numpy as np
import torch
import torch.nn.functional as F

from faceanon import compositing, geometry
from faceanon.errors import ConfigError, InputError
from faceanon.training import augment
from faceanon.types import N_PARTS, PART_LABELS

DATASET_FORMAT = "faceanon.parts/1"
_PRELOAD_BYTES = 1 << 30  # datasets smaller than this are held in memory

# CelebAMask-HQ's 19 classes (index = its label id; file suffix = the name) and the paper's merge
# (§III-D "Training Dataset") to PART_LABELS: l/r merged, u_lip + l_lip → lip, eye_g → eyeglass;
# hat, ear_r (earring), neck_l (necklace) and cloth are not face components → background. Masks are
# painted in CelebAMask-HQ's own class order, so neck (17) covers a necklace (16) where both are set.
CELEBA_LABELS = ("background", "skin", "nose", "eye_g", "l_eye", "r_eye", "l_brow", "r_brow", "l_ear", "r_ear",
                 "mouth", "u_lip", "l_lip", "hair", "hat", "ear_r", "neck_l", "neck", "cloth")
CELEBA_TO_PART = {
    "background": "background", "skin": "skin", "nose": "nose", "eye_g": "eyeglass", "l_eye": "eyes",
    "r_eye": "eyes", "l_brow": "eyebrows", "r_brow": "eyebrows", "l_ear": "ears", "r_ear": "ears",
    "mouth": "mouth", "u_lip": "lip", "l_lip": "lip", "hair": "hair", "hat": "background",
    "ear_r": "background", "neck_l": "background", "neck": "neck", "cloth": "background",
}
CELEBA_LUT = np.array([PART_LABELS.index(CELEBA_TO_PART[n]) for n in CELEBA_LABELS], np.uint8)


def _resize_pair(image: np.ndarray, parts: np.ndarray, size: int) -> tuple[np.ndarray, np.ndarray]:
    if image.shape[0] == size and image.shape[1] == size:
        return image, parts
    shrink = image.shape[0] > size
    image = cv2.resize(image, (size, size), interpolation=cv2.INTER_AREA if shrink else cv2.INTER_LINEAR)
    parts = cv2.resize(parts, (size, size), interpolation=cv2.INTER_NEAREST)
    return image, parts


class PartsDataset:
    """A ``faceanon.parts/1`` folder. ``load(i) -> (image (S, S, 3) uint8 RGB, parts (S, S) uint8)``
    at ``size`` (resized area / nearest when the stored size differs). Raises InputError for a
    folder that is not one, or for a sample that is missing, unreadable or has labels > 10."""

    def __init__(self, root: str | Path, size: int | None = None) -> None:
        self.root = Path(root)
        head = self.root / "dataset.json"
        if not head.is_file():
            raise InputError(f"{self.root} is not a faceanon.parts/1 dataset (no dataset.json)")
        try:
            self.info = json.loads(head.read_text())
        except ValueError as e:
            raise InputError(f"{head} is not valid JSON: {e}") from None
        if self.info.get("format") != DATASET_FORMAT:
            raise InputError(f"{head}: format {self.info.get('format')!r}, expected {DATASET_FORMAT}")
        if list(self.info.get("labels", PART_LABELS)) != list(PART_LABELS):
            raise InputError(f"{head}: labels differ from faceanon.types.PART_LABELS")
        self.stored_size = int(self.info.get("size", 0))
        self.size = int(size or self.stored_size)
        meta = self.root / "meta.jsonl"
        try:
            self.meta = [json.loads(ln) for ln in meta.read_text().splitlines() if ln.strip()]
            self.ids = [str(m["id"]) for m in self.meta]
        except (OSError, ValueError, KeyError, TypeError) as e:
            raise InputError(f"{meta} cannot be read: {e}") from None
        if len(self.ids) < 2:
            raise InputError(f"{self.root} has {len(self.ids)} samples; training needs at least 2 (x and x~)")
        self._cache: list[tuple[np.ndarray, np.ndarray]] | None = None
        if len(self.ids) * self.size * self.size * 4 < _PRELOAD_BYTES:
            self._cache = [self._read(i) for i in range(len(self.ids))]

    @property
    def source(self) -> str:
        return str(self.info.get("source", self.root))

    def __len__(self) -> int:
        return len(self.ids)

    def _read(self, i: int) -> tuple[np.ndarray, np.ndarray]:
        sid = self.ids[i]
        img = cv2.imread(str(self.root / "images" / f"{sid}.png"), cv2.IMREAD_COLOR)
        parts = cv2.imread(str(self.root / "parts" / f"{sid}.png"), cv2.IMREAD_UNCHANGED)
        if img is None or parts is None:
            raise InputError(f"sample {sid} of {self.root} is missing or unreadable")
        if parts.ndim != 2 or parts.shape != img.shape[:2]:
            raise InputError(f"sample {sid}: part map {parts.shape} does not match image {img.shape}")
        if parts.max(initial=0) >= N_PARTS:
            raise InputError(f"sample {sid}: part labels must be 0..{N_PARTS - 1}, found {int(parts.max())}")
        return _resize_pair(cv2.cvtColor(img, cv2.COLOR_BGR2RGB), parts, self.size)

    def load(self, i: int) -> tuple[np.ndarray, np.ndarray]:
        return self._cache[i] if self._cache is not None else self._read(i)

    __getitem__ = load


# ---------------------------------------------------------------- CelebAMask-HQ


def is_celebamask_hq(root: Path) -> bool:
    root = Path(root)
    return (root / "CelebA-HQ-img").is_dir() and (root / "CelebAMask-HQ-mask-anno").is_dir()


def celeba_label_map(root: Path, i: int, mask_size: int = 512) -> np.ndarray:
    """Sample ``i``'s (mask_size, mask_size) uint8 map over PART_LABELS, merged from its per-class
    binary masks ``CelebAMask-HQ-mask-anno/<i // 2000>/<%05d i>_<name>.png``. Masks are painted in
    CelebAMask-HQ's class order (later classes cover earlier ones, e.g. hat over hair), then mapped
    through :data:`CELEBA_LUT`."""
    folder = Path(root) / "CelebAMask-HQ-mask-anno" / str(i // 2000)
    raw = np.zeros((mask_size, mask_size), np.uint8)
    for label, name in enumerate(CELEBA_LABELS[1:], start=1):
        path = folder / f"{i:05d}_{name}.png"
        if not path.is_file():
            continue
        m = cv2.imread(str(path), cv2.IMREAD_GRAYSCALE)
        if m is None:
            raise InputError(f"{path} is unreadable")
        if m.shape != raw.shape:
            m = cv2.resize(m, (mask_size, mask_size), interpolation=cv2.INTER_NEAREST)
        raw[m > 127] = label
    return CELEBA_LUT[raw]


def celeba_crop_box(image: np.ndarray, crop: str, crop_scale: float, detector: Any = None) -> tuple[int, ...] | None:
    """The square crop (x1, y1, x2, y2) of ``image`` to train on, in the pipeline's convention (the
    face box grown by ``crop_scale``, squared). ``crop="detector"`` uses the most confident face of
    ``detector`` (None when it finds none); ``"center"`` is for already-aligned photos such as
    CelebA-HQ: a centred square of side ``0.5 · crop_scale`` of the image (CelebA-HQ faces span
    about half the image)."""
    h, w = image.shape[:2]
    if crop == "detector":
        dets = detector.detect(image)
        if len(dets) == 0:
            return None
        box = dets.boxes[int(np.argmax(dets.scores))]
    elif crop == "center":
        side = 0.5 * min(h, w)
        box = np.array([(w - side) / 2, (h - side) / 2, (w + side) / 2, (h + side) / 2], np.float32)
    else:
        raise ConfigError(f"unknown crop {crop!r} (detector or center)")
    return geometry.to_int(geometry.square(geometry.expand(box, crop_scale)))


def prepare_celebamask_hq(root: str | Path, out: str | Path, size: int, *, crop: str = "detector",
                          crop_scale: float = 1.3, limit: int | None = None, detector: Any = None,
                          progress: Callable[[int, int], None] | None = None) -> Path:
    """Convert CelebAMask-HQ at ``root`` into a ``faceanon.parts/1`` folder ``out`` of S×S crops.

    Photos (``CelebA-HQ-img/<i>.jpg``, 1024²) are resized to the 512² of the masks, cropped with
    :func:`celeba_crop_box` (``detector`` is a ``faceanon.detection`` Detector; built with the
    default DetectionConfig when None and crop is "detector"), resized to ``size``. Photos where no
    face is found are skipped. Writing is resumable; ``dataset.json`` is written last, so a folder
    with it is complete. ``progress(done, total)`` is called after each sample.
    """
    root, out = Path(root), Path(out)
    if (out / "dataset.json").is_file():
        return out
    if not is_celebamask_hq(root):
        raise InputError(f"{root} does not look like CelebAMask-HQ (CelebA-HQ-img/, CelebAMask-HQ-mask-anno/)")
    if crop == "detector" and detector is None:
        try:
            from faceanon.config import DetectionConfig
            from faceanon.detection import load_detector
        except ImportError as e:
            raise ConfigError(f"face-detector crops need faceanon.detection ({e}); use crop 'center'") from None
        detector = load_detector(DetectionConfig(tile="off"))
    img_dir = root / "CelebA-HQ-img"
    indices = sorted(int(p.stem) for p in img_dir.glob("*.jpg") if p.stem.isdigit())
    if limit is not None:
        indices = indices[:limit]
    (out / "images").mkdir(parents=True, exist_ok=True)
    (out / "parts").mkdir(parents=True, exist_ok=True)
    kept, skipped = [], 0
    for k, i in enumerate(indices):
        sid = f"{i:05d}"
        if not ((out / "images" / f"{sid}.png").is_file() and (out / "parts" / f"{sid}.png").is_file()):
            bgr = cv2.imread(str(img_dir / f"{i}.jpg"), cv2.IMREAD_COLOR)
            if bgr is None:
                raise InputError(f"{img_dir / f'{i}.jpg'} is unreadable")
            rgb = cv2.resize(cv2.cvtColor(bgr, cv2.COLOR_BGR2RGB), (512, 512), interpolation=cv2.INTER_AREA)
            box = celeba_crop_box(rgb, crop, crop_scale, detector)
            if box is None:
                skipped += 1
                if progress:
                    progress(k + 1, len(indices))
                continue
            labels = celeba_label_map(root, i)
            face = compositing.cut(rgb, box)
            parts = compositing.cut(labels, box, cv2.BORDER_CONSTANT)
            face, parts = _resize_pair(face, parts, size)
            cv2.imwrite(str(out / "parts" / f"{sid}.png"), parts)
            cv2.imwrite(str(out / "images" / f"{sid}.png"), cv2.cvtColor(face, cv2.COLOR_RGB2BGR))
        kept.append(sid)
        if progress:
            progress(k + 1, len(indices))
    (out / "meta.jsonl").write_text("".join(json.dumps({"id": s, "celeba_index": int(s)}) + "\n" for s in kept))
    head = {"format": DATASET_FORMAT, "size": size, "labels": list(PART_LABELS), "n": len(kept),
            "source": f"CelebAMask-HQ at {root} (research use only), {crop} crops x{crop_scale}",
            "licence": "CelebAMask-HQ: non-commercial research use", "skipped_no_face": skipped}
    tmp = out / "dataset.json.tmp"
    tmp.write_text(json.dumps(head, indent=2) + "\n")
    tmp.replace(out / "dataset.json")
    return out


def open_dataset(path: str | Path, size: int, *, celeba_crop: str = "detector", cache: Path | None = None,
                 progress: Callable[[int, int], None] | None = None) -> PartsDataset:
    """A ``faceanon.parts/1`` folder as is, or a CelebAMask-HQ folder converted once into the cache
    (``<cache>/celebamask-hq-<size>-<crop>``)."""
    path = Path(path)
    if (path / "dataset.json").is_file():
        return PartsDataset(path, size)
    if is_celebamask_hq(path):
        from faceanon.registry import cache_dir

        out = Path(cache or cache_dir()) / f"celebamask-hq-{size}-{celeba_crop}"
        return PartsDataset(prepare_celebamask_hq(path, out, size, crop=celeba_crop, progress=progress), size)
    raise InputError(f"{path} is neither a faceanon.parts/1 dataset (dataset.json) nor CelebAMask-HQ")


# ---------------------------------------------------------------- Algorithm-1 sampling


@dataclass
class Batch:
    """One Algorithm-1 selection, tensors on the CPU.

    x (N, 3, S, S) float in [-1, 1] (the photo, full resolution); x_in the same photo after the
    several-resolutions augmentation (what G sees); y (N, L, S, S) float one-hot; y_idx (N, S, S)
    int64; x_t / y_t_idx: x~ (another sample, never x) and its label map; idx / idx_t dataset
    indices.
    """

    x: torch.Tensor
    x_in: torch.Tensor
    y: torch.Tensor
    y_idx: torch.Tensor
    x_t: torch.Tensor
    y_t_idx: torch.Tensor
    idx: torch.Tensor
    idx_t: torch.Tensor

    def to(self, device: str | torch.device) -> Batch:
        return Batch(**{k: v.to(device) for k, v in self.__dict__.items()})


def _to_tensors(pairs: list[tuple[np.ndarray, np.ndarray]]) -> tuple[torch.Tensor, torch.Tensor]:
    img = torch.from_numpy(np.stack([p[0] for p in pairs])).permute(0, 3, 1, 2).float() / 127.5 - 1.0
    lab = torch.from_numpy(np.stack([p[1] for p in pairs]).astype(np.int64))
    return img, lab


def degrade(x: torch.Tensor, factor: float) -> torch.Tensor:
    """Several-resolutions augmentation: (N, 3, S, S) → downscale by ``factor`` (area) and back up
    to S (bilinear), i.e. the same face at a lower resolution."""
    s = x.shape[-1]
    small = max(4, round(s * factor))
    if small >= s:
        return x
    low = F.interpolate(x, size=(small, small), mode="area")
    return F.interpolate(low, size=(s, s), mode="bilinear", align_corners=False).clamp(-1, 1)


class PairSampler:
    """Draws Algorithm 1's (x, y, x~) batches: x runs through a fresh random permutation per epoch
    (the paper's ``for i = 1 : N_data``), x~ is a uniformly drawn *other* sample. All randomness
    comes from the sampler's own ``torch.Generator``, so ``state_dict()`` / ``load_state_dict()``
    resume the exact sequence."""

    def __init__(self, dataset: PartsDataset, batch_size: int, seed: int, *, resolutions: tuple[float, ...] = (),
                 p_lowres: float = 0.0, flip: bool = False, photometric: bool = False) -> None:
        if len(dataset) < 2:
            raise InputError("training needs at least 2 samples (x and x~ != x)")
        self.dataset, self.batch_size = dataset, batch_size
        self.resolutions, self.p_lowres, self.flip = tuple(resolutions), float(p_lowres), flip
        self.photometric = photometric
        self.gen = torch.Generator().manual_seed(int(seed))
        self.epoch, self.pos = 0, 0
        self.perm = torch.randperm(len(dataset), generator=self.gen)

    def _next_index(self) -> int:
        if self.pos >= len(self.perm):
            self.epoch += 1
            self.pos = 0
            self.perm = torch.randperm(len(self.dataset), generator=self.gen)
        i = int(self.perm[self.pos])
        self.pos += 1
        return i

    def next(self) -> Batch:
        n = len(self.dataset)
        idx = [self._next_index() for _ in range(self.batch_size)]
        idx_t = [(i + int(torch.randint(1, n, (1,), generator=self.gen))) % n for i in idx]
        x, y_idx = _to_tensors([self.dataset.load(i) for i in idx])
        x_t, y_t_idx = _to_tensors([self.dataset.load(i) for i in idx_t])
        if self.flip:
            for imgs, labs in ((x, y_idx), (x_t, y_t_idx)):
                fl = torch.rand(len(idx), generator=self.gen) < 0.5
                imgs[fl] = imgs[fl].flip(-1)
                labs[fl] = labs[fl].flip(-1)
        x_in = x.clone()
        if self.resolutions and self.p_lowres > 0:
            for b in range(len(idx)):
                if float(torch.rand(1, generator=self.gen)) < self.p_lowres:
                    r = self.resolutions[int(torch.randint(len(self.resolutions), (1,), generator=self.gen))]
                    x_in[b: b + 1] = degrade(x[b: b + 1], r)
        if self.photometric:
            # Only G's input is degraded; x stays the clean target of D_X, D^s and the VGG loss.
            x_in = augment.photometric(x_in, self.gen)
        y = F.one_hot(y_idx, N_PARTS).permute(0, 3, 1, 2).float()
        return Batch(x=x, x_in=x_in, y=y, y_idx=y_idx, x_t=x_t, y_t_idx=y_t_idx,
                     idx=torch.tensor(idx), idx_t=torch.tensor(idx_t))

    def state_dict(self) -> dict[str, Any]:
        return {"gen": self.gen.get_state(), "epoch": self.epoch, "pos": self.pos, "perm": self.perm.clone()}

    def load_state_dict(self, state: dict[str, Any]) -> None:
        self.gen.set_state(state["gen"])
        self.epoch, self.pos, self.perm = int(state["epoch"]), int(state["pos"]), state["perm"].clone()
