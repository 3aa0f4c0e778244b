"""G^s ∘ G on face crops: crop -> (part map, new face). Batched and device-aware.

G (segmentation generator) maps a photo to part-map logits over ``PART_LABELS``; the arg-max map
is one-hot encoded and G^s (synthesis generator) renders a new face from it (paper Fig. 3). The
crop's identity never reaches G^s except through the part map, which carries shape and layout only.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from faceanon import weights
from faceanon.device import resolve_device  # noqa: F401 (pipeline calls synthesis.resolve_device)
from faceanon.errors import OutputError, WeightsError
from faceanon.types import N_PARTS, PART_LABELS, SKIN

G_FILE = "G.pt"
G_S_FILE = "G_s.pt"
DONORS_FILE = "donor_parts.npz"
PARTS_MODES = ("donor", "own")

# The face proper (its outline is kept from G's map) and the parts inside it that carry identity.
INNER = tuple(PART_LABELS.index(n) for n in ("nose", "eyes", "eyebrows", "mouth", "lip", "eyeglass"))
FACE = (SKIN, *INNER)


def generators_installed(directory: Path | None = None) -> bool:
    """Whether G and G^s weight files are listed in the manifest and present."""
    return weights.has(G_FILE, directory) and weights.has(G_S_FILE, directory)


def face_hull(labels: np.ndarray, min_share: float = 0.05) -> np.ndarray | None:
    """(S, S) bool: convex hull of the largest connected face region (skin and inner parts) of a
    part map, or None when there is none covering ``min_share`` of the map. The hull ignores the
    isolated hair/neck pixels G scatters over the skin."""
    import cv2

    mask = np.isin(labels, FACE).astype(np.uint8)
    n, cc, stats, _ = cv2.connectedComponentsWithStats(mask, connectivity=8)
    if n < 2:
        return None
    k = 1 + int(np.argmax(stats[1:, cv2.CC_STAT_AREA]))
    if stats[k, cv2.CC_STAT_AREA] < min_share * labels.size:
        return None
    pts = np.argwhere(cc == k)[:, ::-1].astype(np.int32)
    hull = np.zeros_like(mask)
    cv2.fillConvexPoly(hull, cv2.convexHull(pts), 1)
    return hull.astype(bool)


def majority(labels: np.ndarray, k: int) -> np.ndarray:
    """k x k majority (mode) filter of a part map."""
    import cv2

    onehot = np.eye(N_PARTS, dtype=np.float32)[labels]
    return np.argmax(cv2.blur(onehot, (k, k), borderType=cv2.BORDER_REPLICATE), axis=-1).astype(np.uint8)


def hull_box(hull: np.ndarray) -> tuple[int, int, int, int]:
    """(x0, y0, x1, y1), inclusive, of a face hull's pixels."""
    ys, xs = np.nonzero(hull)
    return int(xs.min()), int(ys.min()), int(xs.max()), int(ys.max())


def donor_box(donor: np.ndarray) -> tuple[int, int, int, int]:
    """The face box (:func:`hull_box`) of a donor part map; ValueError when it has no face."""
    h = face_hull(donor)
    if h is None:
        raise ValueError("donor part map has no face region")
    return hull_box(h)


def transplant_parts(own: np.ndarray, donor: np.ndarray, box: tuple[int, int, int, int] | None = None) -> np.ndarray:
    """The part map G^s renders in "donor" mode: ``own``'s (G's map of the face) background, hair,
    ears and neck (5x5 majority-filtered against G's dot pattern) and its face outline, with the
    eyes, brows, nose and mouth of ``donor`` (a synthetic face's map), scaled from the donor's face
    box (``box``, :func:`donor_box`; computed when not given) into the own face's box.

    The inner geometry is what a recognizer keys on beyond texture; taking it from a donor keeps
    nothing of it from the original. When G's map has no face region the donor map is used whole
    (the crop is centred on the detected face, so it still lands on it)."""
    import cv2

    h_own = face_hull(own)
    if h_own is None:
        return donor.copy()
    xd0, yd0, xd1, yd1 = donor_box(donor) if box is None else box
    xs0, ys0, xs1, ys1 = hull_box(h_own)
    sx = (xs1 - xs0 + 1) / (xd1 - xd0 + 1)
    sy = (ys1 - ys0 + 1) / (yd1 - yd0 + 1)
    m = np.array([[sx, 0, xs0 - sx * xd0], [0, sy, ys0 - sy * yd0]], np.float32)
    size = (own.shape[1], own.shape[0])
    moved = cv2.warpAffine(donor, m, size, flags=cv2.INTER_NEAREST, borderValue=0)
    out = majority(own, 5)  # outside the face: G's map without its scattered dots
    out[h_own] = SKIN
    put = h_own & np.isin(moved, INNER)
    out[put] = moved[put]
    return out


def donors_installed(directory: Path | None = None) -> bool:
    return weights.has(DONORS_FILE, directory)


def load_donors(directory: Path | None = None) -> np.ndarray:
    """(K, S, S) uint8 donor part maps from ``weights/donor_parts.npz`` (sha256-verified)."""
    path = weights.resolve(DONORS_FILE, directory)
    try:
        with np.load(path, allow_pickle=False) as z:
            parts = np.asarray(z["parts"])
    except (OSError, KeyError, ValueError) as e:
        raise WeightsError(f"{path}: not a donor part-map file ({e})") from None
    if parts.ndim != 3 or parts.shape[0] == 0 or parts.dtype != np.uint8 or parts.max() >= N_PARTS:
        raise WeightsError(f"{path}: expected (K, S, S) uint8 part maps, got {parts.shape} {parts.dtype}")
    if any(face_hull(p) is None for p in parts):
        raise WeightsError(f"{path}: a donor part map has no face region")
    return parts


def save_donors(path: Path, parts: np.ndarray, **provenance) -> Path:
    """Write donor part maps (K, S, S) uint8 and record them in the folder's manifest."""
    import io
    import zipfile

    parts = np.ascontiguousarray(parts, np.uint8)
    path = Path(path)
    tmp = path.with_name(path.name + ".tmp")
    buf = io.BytesIO()
    np.lib.format.write_array(buf, parts, allow_pickle=False)
    # an .npz numpy reads, written with a fixed timestamp so the same maps give the same sha256
    try:
        with zipfile.ZipFile(tmp, "w", zipfile.ZIP_DEFLATED) as z:
            z.writestr(zipfile.ZipInfo("parts.npy", date_time=(1980, 1, 1, 0, 0, 0)), buf.getvalue(),
                       compress_type=zipfile.ZIP_DEFLATED)
        tmp.replace(path)
    except OSError as e:
        tmp.unlink(missing_ok=True)
        raise OutputError(f"cannot write {path}: {e.strerror}") from None
    weights.add_to_manifest(path, role="donor part maps", shape=list(parts.shape), **provenance)
    return path


class Synthesizer:
    """Wraps ready G and G^s modules (eval mode, float32, on ``device``).

    ``input_size`` is S: crops must be (N, S, S, 3) uint8 RGB. ``seed`` fixes the noise z G^s draws
    (when it takes any), so a run is reproducible; with ``keys`` (the tracker's ids) each face's z
    depends only on (seed, key), so a tracked face keeps one new identity from frame to frame.
    ``smooth_parts`` applies a 3x3 majority vote to G's part map before G^s. ``donors``: (K, S, S)
    part maps; when given, each face's eyes, brows, nose and mouth come from donor ``key % K``
    (:func:`transplant_parts`) instead of from G's map of the face itself (the paper).
    """

    def __init__(self, G, G_s, *, input_size: int, device: str = "cpu", seed: int = 0, smooth_parts: bool = False,
                 donors: np.ndarray | None = None):
        import torch

        self.G = G.to(device).eval()
        self.G_s = G_s.to(device).eval()
        self.input_size = int(input_size)
        self.device = device
        self.z_dim = int(getattr(G_s, "z_dim", 0) or 0)
        self.smooth_parts = smooth_parts
        self.donors = donors
        self._count = 0
        self.seed = int(seed)
        self._gen = torch.Generator(device="cpu").manual_seed(self.seed)

    @property
    def donors(self) -> np.ndarray | None:
        """(K, S, S) donor part maps, or None (G's own maps). Settable: e.g. one donor for all faces."""
        return self._donors

    @donors.setter
    def donors(self, donors: np.ndarray | None) -> None:
        if donors is not None and tuple(donors.shape[1:]) != (self.input_size, self.input_size):
            raise WeightsError(f"donor part maps are {donors.shape[1:]}, the generators work at {self.input_size}")
        self._donor_boxes = [donor_box(d) for d in donors] if donors is not None else []
        self._donors = donors

    def __call__(self, crops: np.ndarray, keys=None) -> tuple[np.ndarray, np.ndarray]:
        """(N, S, S, 3) uint8 crops -> ((N, S, S, 3) uint8 new faces, (N, S, S) uint8 part maps).

        ``keys``: N ints (track ids) that fix each face's noise z and donor; None draws z from the
        running generator and takes donors in turn."""
        import torch

        crops = np.asarray(crops)
        n, s = crops.shape[0], self.input_size
        if crops.shape[1:] != (s, s, 3) or crops.dtype != np.uint8:
            raise ValueError(f"expected (N, {s}, {s}, 3) uint8 crops, got {crops.shape} {crops.dtype}")
        if n == 0:
            return np.zeros((0, s, s, 3), np.uint8), np.zeros((0, s, s), np.uint8)
        with torch.inference_mode():
            x = torch.from_numpy(crops).to(self.device).permute(0, 3, 1, 2).float() / 127.5 - 1.0
            labels = self.G(x).argmax(1)
            if self.smooth_parts:
                # 3x3 majority vote against the isolated pixels (a dotted pattern) in G's maps.
                # Off by default: with the shipped weights it raised identity distance but cut the
                # share of results dlib's HOG still finds as faces from 5/5 to 2/5 (weights/README.md).
                voted = np.stack([majority(m, 3) for m in labels.byte().cpu().numpy()])
                labels = torch.from_numpy(voted).long().to(self.device)
            if self.donors is not None:
                donor_keys = keys
                if donor_keys is None:
                    donor_keys = range(self._count, self._count + n)
                    self._count += n
                own = labels.cpu().numpy().astype(np.uint8)
                picks = [int(k) % len(self.donors) for k in donor_keys]
                mixed = np.stack([transplant_parts(o, self.donors[d], self._donor_boxes[d])
                                  for o, d in zip(own, picks, strict=True)])
                labels = torch.from_numpy(mixed).long().to(self.device)
            onehot = torch.nn.functional.one_hot(labels, N_PARTS).permute(0, 3, 1, 2).float()
            if self.z_dim:
                z = self._noise(n, keys).to(self.device)
                fake = self.G_s(onehot, z=z)
            else:
                fake = self.G_s(onehot)
            faces = ((fake.clamp(-1, 1) + 1) * 127.5).round().byte().permute(0, 2, 3, 1).cpu().numpy()
        return faces, labels.byte().cpu().numpy()

    def _noise(self, n: int, keys):
        """(n, z_dim) float32 CPU noise: from the running generator, or one fixed z per key."""
        import torch

        if keys is None:
            return torch.randn(n, self.z_dim, generator=self._gen)
        keys = [int(k) for k in keys]
        if len(keys) != n:
            raise ValueError(f"expected {n} keys, got {len(keys)}")
        g = torch.Generator(device="cpu")
        return torch.stack([torch.randn(self.z_dim, generator=g.manual_seed(self.seed * 1_000_003 + k))
                            for k in keys])


def load_synthesizer(directory: Path | None = None, *, device: str = "cpu", seed: int = 0,
                     parts: str = "auto") -> Synthesizer:
    """Build the Synthesizer from ``weights/G.pt`` and ``weights/G_s.pt`` (sha256-verified).

    ``parts``: "donor" (inner parts from ``weights/donor_parts.npz``), "own" (G's map only, the
    paper) or "auto" (donor when the donor file is installed)."""
    from faceanon.weights import load_generator

    if not generators_installed(directory):
        raise WeightsError(
            "no generator weights are installed (weights/G.pt and weights/G_s.pt); "
            "use --mode blur, or train them with `faceanon train` and `faceanon export`"
        )
    g_blob = weights.load_named(G_FILE, directory)
    s_blob = weights.load_named(G_S_FILE, directory)
    size = int(g_blob.get("meta", {}).get("input_size", 0))
    if size <= 0 or size != int(s_blob.get("meta", {}).get("input_size", size)):
        raise WeightsError("G.pt and G_s.pt disagree on (or lack) meta.input_size")
    try:
        G, G_s = load_generator(g_blob), load_generator(s_blob)
    except (KeyError, RuntimeError, TypeError, ValueError) as e:
        raise WeightsError(f"generator weights do not fit their architecture: {e}") from None
    if parts == "auto":
        parts = "donor" if donors_installed(directory) else "own"
    if parts not in PARTS_MODES:
        raise WeightsError(f"unknown parts mode '{parts}' (choose from auto, {', '.join(PARTS_MODES)})")
    if parts == "donor" and not donors_installed(directory):
        raise WeightsError(f"--parts donor needs {DONORS_FILE} in the weights folder "
                           "(make it with `faceanon data donors`), or use --parts own")
    donors = load_donors(directory) if parts == "donor" else None
    return Synthesizer(G, G_s, input_size=size, device=device, seed=seed, donors=donors)
