"""G^s ∘ G on face crops: crop -> (part map, new face). Batched and device-aware.

G (segmentation generator) maps a photo to part-map logits over ``PART_LABELS``; the arg-max map
is one-hot encoded and G^s (synthesis generator) renders a new face from it (paper Fig. 3). The
crop's identity never reaches G^s except through the part map, which carries shape and layout only.
"""

from __future__ import annotations

import copy
import hashlib
import json
import os
import shutil
import subprocess
import sys
import warnings
from pathlib import Path
from typing import NamedTuple

import cv2
import numpy as np

from faceanon import picker, weights
from faceanon.config import PICK, SYNTH_PRECISION
from faceanon.device import cpu_bf16
from faceanon.errors import ConfigError, DeviceError, OutputError, WeightsError
from faceanon.partmaps import (
    HAIR,
    MOUTH,
    anchors,
    donor_box,
    face_hull,
    face_mask,
    forehead_hair,
    oval,
    own_part,
    resize_labels,
    transplant_parts,
)
from faceanon.types import N_PARTS

G_FILE = "G.pt"
G_S_FILE = "G_s.pt"
DONORS_FILE = "donor_parts.npz"
PARTS_MODES = ("donor", "own")
FOREHEAD_HAIR = True
"""Context G^s: label the bangs over the forehead hair in G's map (:meth:`Synthesizer._maps`)."""
FOLLOW_MOUTH = True
"""Donor parts: the donor's lips parted as far as the face's own (:func:`~faceanon.partmaps.open_like`)."""
ENGINES = ("torch", "openvino")
PRECISIONS = ("auto", "int8", "float")
"""G / G^s on the CPU: "int8" runs the quantized IR of :data:`INT8_FILES` (OpenVINO), "float" G.pt
and G_s.pt as they are (bf16 where the CPU has the kernels, else fp32), "auto" int8 where the CPU
has int8 dot-product instructions and the folder's int8 files were quantized from its own G.pt and
G_s.pt (:func:`int8_installed`), else float."""
INT8_FILES = {G_FILE: "G_int8.xml", G_S_FILE: "G_s_int8.xml"}
"""The int8 OpenVINO IR of each generator (with its weights in the .bin beside it), written by
``tools/quantize_generators.py``; each manifest entry names the sha256 of the file it was
quantized from (``quantized_from``)."""



def generators_installed(directory: Path | None = None) -> bool:
    """Whether G and G^s weight files are listed in the manifest and present."""
    return weights.has(G_FILE, directory) and weights.has(G_S_FILE, directory)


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


def int8_installed(directory: Path | None = None) -> bool:
    """Whether the folder holds int8 G and G^s (:data:`INT8_FILES`, .xml and .bin, listed in its
    manifest) quantized from its own G.pt and G_s.pt: after ``faceanon export`` of new generators
    the old int8 files no longer count (not verified here: :func:`int8_generators` does)."""
    directory = Path(directory) if directory is not None else weights.weights_dir()
    manifest = weights.read_manifest(directory)
    for source, xml in INT8_FILES.items():
        for name in (xml, xml.replace(".xml", ".bin")):
            entry = manifest.get(name)
            if (entry is None or source not in manifest or not (directory / name).is_file()
                    or entry.get("quantized_from") != manifest[source]["sha256"]):
                return False
    return True


def int8_generators(directory: Path | None, compiled: CompiledGenerators) -> CompiledGenerators:
    """``compiled`` (the float IR of the same folder, for its input size and inputs) with G and G^s
    swapped for the folder's int8 IR, every file sha256-verified (WeightsError when one fails, or
    when they were quantized from other generators)."""
    if not int8_installed(directory):
        raise WeightsError("no int8 G / G^s quantized from this folder's G.pt and G_s.pt are installed "
                           "(make them with tools/quantize_generators.py, or use --synth-precision float)")
    paths = {}
    for source, xml in INT8_FILES.items():
        weights.resolve(xml.replace(".xml", ".bin"), directory)
        paths[source] = weights.resolve(xml, directory)
    return compiled._replace(G=paths[G_FILE], G_s=paths[G_S_FILE], int8=True)


def _centre_box(s: int) -> np.ndarray:
    """The face box of an S² crop cut as the pipeline cuts faces: its centre 1/1.3."""
    return np.array([s * 0.115, s * 0.115, s * 0.885, s * 0.885])


class Synthesizer:
    """G^s ∘ G on (N, S, S, 3) uint8 crops, in numpy around two networks.

    ``G`` and ``G_s`` are torch modules (eval mode, float32): run by torch on ``device`` (bf16
    autocast on a CPU with native bf16), or compiled by OpenVINO (``engine="openvino"``, traced
    here). Or ``compiled``: their OpenVINO IR (:func:`compiled_generators`, engine "openvino"),
    which is how :func:`load_synthesizer` builds the default, with no torch in the process.

    ``input_size`` is S: crops must be (N, S, S, 3) uint8 RGB. ``seed`` fixes the noise z G^s draws
    (when it takes any), so a run is reproducible; with ``keys`` (the tracker's ids) each face's z
    depends only on (seed, key), so a tracked face keeps one new identity from frame to frame.
    ``donors``: (K, s, s) part maps (any s); when given, each face's eyes, brows, nose and mouth
    come from donor ``key % K`` (:func:`transplant_parts`; the lips parted as far as the face's own)
    instead of from G's map of the face itself (the paper).
    ``picker`` (:class:`faceanon.picker.DonorPicker`, context G^s with donors only): a new face (a
    track's first drawing, or every face without keys) gets the donor the recogniser predicts least
    like the original (or, with more candidates, the predicted one whose drawing it finds least
    like it), donors worn by the frame's other faces last; a track keeps that donor. A picker that
    fails leaves the face with donor ``key % K`` (still redrawn).
    """

    def __init__(self, G=None, G_s=None, *, input_size: int | None = None,
                 compiled: CompiledGenerators | None = None, device: str = "cpu", seed: int = 0,
                 donors: np.ndarray | None = None, bf16: bool = True, engine: str = "torch",
                 threads: int | None = None, picker=None):
        if engine not in ENGINES:
            raise DeviceError(f"unknown synthesis engine {engine!r} (choose from {', '.join(ENGINES)})")
        if engine == "openvino" and device != "cpu":
            raise DeviceError("the openvino synthesis engine runs on the CPU only")
        modules = G is not None and G_s is not None and input_size is not None
        if modules == (compiled is not None) or (compiled is not None and engine != "openvino"):
            raise ValueError("give G, G_s (torch modules) and input_size, or compiled (their IR) with engine openvino")
        if compiled is not None:
            input_size, self.context, self.z_dim = compiled.input_size, compiled.context, compiled.z_dim
        else:
            self.context, self.z_dim = _inputs_of(G_s)
            G_s = _run_time(G_s)
        self.input_size = int(input_size)
        # What runs G and G^s (numpy float32 in and out), and in which precision the CPU runs them.
        if engine == "openvino":
            # ~2.8x torch's speed; bf16 when asked and OpenVINO has the kernels
            from faceanon.inference import OpenVinoModel, bf16_supported

            self.precision = "bf16" if bf16 and bf16_supported() else "fp32"
            self.bf16 = self.precision == "bf16"
            kwargs = {"precision": self.precision, "threads": threads}
            if compiled is not None and compiled.int8:  # what is not quantized runs as above
                self.precision = "int8"
            if compiled is not None:
                models = [OpenVinoModel.from_ir(path, **kwargs) for path in (compiled.G, compiled.G_s)]
            else:  # traced here once (cached by the modules' fingerprint)
                examples = _example_inputs(self.input_size, self.context, self.z_dim)
                models = [OpenVinoModel.from_torch(_plain(m), x, **kwargs)
                          for m, x in zip((G, G_s), examples, strict=True)]
            self._run_G, self._run_G_s = (_batched(m) for m in models)
        else:
            import torch

            self.G = G.to(device).eval().to(memory_format=torch.channels_last)
            self.G_s = G_s.to(device).eval().to(memory_format=torch.channels_last)
            # bf16 autocast only where the CPU computes bf16 natively (else torch emulates it, ~5x
            # slower), or on a GPU with bf16 (Ampere and later): the precision the CPU engines draw
            # in (OpenVINO bf16, torch bf16 on AMX), whose faces were measured. Read on every call,
            # so it can be switched off on a built Synthesizer.
            self.bf16 = bf16 and (cpu_bf16() if device == "cpu" else torch.cuda.is_bf16_supported())
            self.precision = "bf16" if self.bf16 else "fp32"
            self._run_G, self._run_G_s = self._torch_call(self.G), self._torch_call(self.G_s)
        self.engine, self.device = engine, device
        self.donors = donors
        self.picker = picker
        self._donor_of: dict[int, int] = {}  # track key -> the donor its picker chose
        self._count = 0
        # per track (key): running mean of G's class probabilities and of the drawn face, so a
        # still face does not flicker with the sensor noise of each frame (context G^s only). 0.8:
        # flicker ratio 1.00 at 0.5 -> 0.78 on 6 tuning photos (bench_natural --photos tune); a face
        # that turns follows within ~5 frames. Tracks move the crop, so motion does not smear it.
        self.smoothing = 0.8
        self._memory: dict[int, list] = {}
        # A tracked face is redrawn every ``every``-th frame (staggered by key); in between its last
        # drawn face, part map and mask are pasted into the current crop. With the running mean
        # above, a redraw changes the face by only 1 - smoothing of the difference anyway.
        self.every = 1
        # ... and, on its schedule, only when its crop has changed since that drawing (somewhere
        # by more than ``still`` grey levels, :func:`_changed`): a still face keeps its drawing
        # instead of being redrawn from each frame's sensor noise. None: redraw on schedule.
        self.still: float | None = STILL
        # ... but a track whose running means are still moving towards a change it saw (a mouth
        # that opened, a head that turned, then held still) is redrawn on schedule until they have
        # settled (:func:`_settled`): else its drawing froze part of the way, with a ghost of before.
        self._settling: set[int] = set()
        # Tracks still in the video though not drawn in this call (blurred this frame: too small for
        # a moment, at the frame's edge, or not placed in a frame between): their means, donor and
        # drawing are kept, so the face comes back with the same new identity. The pipeline sets
        # it before each call; a track neither drawn nor here has ended and is forgotten.
        self.alive: set[int] = set()
        self._frame = 0
        self.seed = int(seed)
        self._rng = np.random.default_rng(self.seed)

    def _torch_call(self, module):
        """``module`` as a numpy function: float32 arrays in (4-D ones as channels_last tensors on
        ``self.device``), float32 array out; bf16 autocast while ``self.bf16``."""

        def run(*arrays: np.ndarray) -> np.ndarray:
            import contextlib

            import torch

            kind = "cpu" if self.device == "cpu" else "cuda"
            cast = torch.autocast(kind, dtype=torch.bfloat16) if self.bf16 else contextlib.nullcontext()
            with torch.inference_mode(), cast:
                tensors = [torch.from_numpy(a).to(self.device) for a in arrays]
                tensors = [t.contiguous(memory_format=torch.channels_last) if t.ndim == 4 else t for t in tensors]
                return module(*tensors).float().cpu().numpy()

        return run

    @property
    def donors(self) -> np.ndarray | None:
        """(K, S, S) donor part maps, or None (G's own maps). Settable: e.g. one donor for all faces.
        Square maps of another size are resized to S (smoothly: per-label linear, then arg-max)."""
        return self._donors

    @donors.setter
    def donors(self, donors: np.ndarray | None) -> None:
        if donors is not None:
            if donors.ndim != 3 or donors.shape[1] != donors.shape[2]:
                raise WeightsError(f"donor part maps must be (K, s, s), got {donors.shape}")
            if donors.shape[1] != self.input_size:
                donors = np.stack([resize_labels(d, self.input_size) for d in donors])
        self._donor_boxes = [donor_box(d) for d in donors] if donors is not None else []
        self._donor_anchors = [anchors(d) for d in donors] if donors is not None else []
        self._donors = donors

    def __call__(self, crops: np.ndarray, keys=None, boxes=None) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(N, S, S, 3) uint8 crops -> ((N, S, S, 3) uint8 new faces, (N, S, S) uint8 part maps,
        (N, S, S) float32 masks of what was redrawn).

        ``keys``: N ints (track ids) that fix each face's noise z and donor; None draws z from the
        running generator and takes donors in turn. ``boxes``: (N, 4) the detected face boxes in
        crop pixels, used by a context G^s (the redrawn region always covers their oval; default: the
        crop's centre 1/1.3). A context G^s returns the crop with only the face region redrawn and
        its mask; the paper's G^s returns a whole new crop and an all-ones mask. With keys and
        ``every`` > 1 a context G^s redraws only the faces due this frame (see :meth:`_every_nth`)."""

        crops = np.asarray(crops)
        n, s = crops.shape[0], self.input_size
        if crops.shape[1:] != (s, s, 3) or crops.dtype != np.uint8:
            raise ValueError(f"expected (N, {s}, {s}, 3) uint8 crops, got {crops.shape} {crops.dtype}")
        if n == 0:
            return np.zeros((0, s, s, 3), np.uint8), np.zeros((0, s, s), np.uint8), np.zeros((0, s, s), np.float32)
        if self.context and boxes is None:  # the crop's centre 1/1.3, as the pipeline cuts faces
            boxes = np.tile(_centre_box(s), (n, 1))
        if self.context and keys is not None and self.every > 1:
            return self._every_nth(crops, [int(k) for k in keys], np.asarray(boxes))
        return self._draw(crops, keys, boxes)

    def _every_nth(self, crops: np.ndarray, keys: list[int], boxes) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """:meth:`__call__` for tracked faces with ``every`` > 1: redraw the faces due this frame
        (new tracks, and each track every ``every``-th frame), reuse the last drawing of the others."""
        frame, self._frame = self._frame, self._frame + 1
        self.forget(set(self._memory) - set(keys) - self.alive)
        s = self.input_size

        def is_due(i: int, k: int) -> bool:
            _, _, last, seen = self._memory.get(k, [None] * 4)
            if last is None or not (last[1][oval(s, boxes[i])] >= 1.0).all():
                # a new track, or the last drawing's mask does not cover this frame's detected
                # oval (fail closed: no pixel of the oval may come from the crop itself)
                return True
            if (frame + k) % self.every:
                return False
            return (k in self._settling or self.still is None or seen is None
                    or _changed(crops[i], seen, last[1], self.still))

        flags = [is_due(i, k) for i, k in enumerate(keys)]
        due = [i for i, f in enumerate(flags) if f]
        reused = [i for i, f in enumerate(flags) if not f]
        faces = np.empty((len(keys), s, s, 3), np.uint8)
        labels = np.empty((len(keys), s, s), np.uint8)
        masks = np.empty((len(keys), s, s), np.float32)
        if due:
            faces[due], labels[due], masks[due] = self._draw(crops[due], [keys[i] for i in due], boxes[due],
                                                             forget=False)
        for i in reused:
            _, drawn, (labels[i], masks[i]), _ = self._memory[keys[i]]
            m = masks[i][None]
            faces[i] = _to_uint8((m * drawn + (1 - m) * _to_unit(crops[i:i + 1])[0])[None])[0]
        return faces, labels, masks

    def _draw(self, crops: np.ndarray, keys=None, boxes=None, forget: bool = True):
        """Run G and G^s on every crop (the body of :meth:`__call__`)."""
        n, s = crops.shape[0], self.input_size
        x = _to_unit(crops)
        probs = self._maps(x, crops)
        if keys is not None and forget:  # tracks not in this frame have ended: their means go
            self.forget(set(self._memory) - {int(k) for k in keys} - self.alive)
        now, zones = None, [None] * n
        if self.context and keys is not None:
            now = probs.argmax(1)  # this frame's map, before the track's running mean
            zones = [self._mouth_zone(int(k), m) for k, m in zip(keys, now, strict=True)]
            probs = np.stack([self._remember(int(k), 0, p, z) for k, p, z in zip(keys, probs, zones, strict=True)])
        own = probs.argmax(1).astype(np.uint8)
        hulls = [None] * n
        if self.donors is not None or self.context:  # each face's hull once, for parts and mask
            none = np.zeros((s, s), bool)
            hulls = [h if (h := face_hull(o)) is not None else none for o in own]
        labels, drawn = own, {}
        if self.context:
            masks = np.stack([face_mask(o, b, hull=h)
                              for o, b, h in zip(own, boxes, hulls, strict=True)]).astype(np.float32)
        if self.donors is not None:
            donor_keys = keys
            if donor_keys is None:
                donor_keys = range(self._count, self._count + n)
                self._count += n
            picks = [int(k) % len(self.donors) for k in donor_keys]
            if self.picker is not None and self.context:
                picks, drawn = self._picked(crops, x, own, hulls, masks, picks, keys)
            labels = np.stack([drawn[i][1] if i in drawn else self._transplant(o, d, h)
                               for i, (o, d, h) in enumerate(zip(own, picks, hulls, strict=True))])
        onehot = _onehot(labels)
        if self.context:
            m = masks[:, None]
            style = (self._noise(n, keys),) if self.z_dim else ()
            todo = [i for i in range(n) if i not in drawn]  # the picker drew the others already
            fake = np.empty((n, 3, s, s), np.float32)
            if todo:
                fake[todo] = self._run_G_s(onehot[todo], (x * (1 - m))[todo], m[todo], *(z[todo] for z in style))
            for i, (f, _) in drawn.items():
                fake[i] = f
            if keys is not None:
                before = [self._memory[int(k)][1] for k in keys]
                fake = np.stack([self._remember(int(k), 1, f, z) for k, f, z in zip(keys, fake, zones, strict=True)])
                for i, (k, lab, mk, crop) in enumerate(zip(keys, labels, masks, crops, strict=True)):
                    mem = self._memory[int(k)]
                    mem[2] = (lab, mk)  # for the frames that reuse this drawing
                    mem[3] = _grey(crop)  # what it was drawn from (the "still" test)
                    if _settled(before[i], fake[i], now[i], own[i], mk):
                        self._settling.discard(int(k))
                    else:
                        self._settling.add(int(k))
            fake = m * fake + (1 - m) * x
        else:
            masks = np.ones((n, s, s), np.float32)
            fake = self._run_G_s(onehot, self._noise(n, keys)) if self.z_dim else self._run_G_s(onehot)
        return _to_uint8(fake), labels, masks

    def _maps(self, x: np.ndarray, crops: np.ndarray) -> np.ndarray:
        """(N, N_PARTS, S, S) G's label probabilities of the crops (``x`` in unit range, ``crops`` the
        same in uint8), with the bangs over the forehead moved from skin to hair (context G^s
        only: :func:`~faceanon.partmaps.forehead_hair`), before a track's running mean."""
        probs = _softmax(self._run_G(x))
        if self.context and FOREHEAD_HAIR:
            for p, crop in zip(probs, crops, strict=True):
                bangs = forehead_hair(p.argmax(0).astype(np.uint8), crop)
                p[:, bangs] = 0.0
                p[HAIR, bangs] = 1.0
        return probs

    def _transplant(self, own: np.ndarray, d: int, hull: np.ndarray | None, prepared=None) -> np.ndarray:
        """G's map ``own`` with donor ``d``'s inner parts (:func:`transplant_parts`; ``prepared``:
        :func:`~faceanon.partmaps.own_part` of ``own``, when it takes several donors)."""
        return transplant_parts(own, self.donors[d], self._donor_boxes[d], hull=hull,
                                donor_anchors=self._donor_anchors[d], follow_mouth=FOLLOW_MOUTH,
                                prepared=prepared)

    def _picked(self, crops, x, own, hulls, masks, picks: list[int], keys) -> tuple[list[int], dict]:
        """Each face's donor with the picker: a track that has one keeps it; each new face (every
        face without keys) is embedded once and gets the first of the picker's ranking
        (:meth:`~faceanon.picker.DonorPicker.order`, donors worn by the frame's other faces last),
        or, with more candidates (as many as :meth:`~faceanon.picker.DonorPicker.per_face` allows
        this frame), the one of the ranking's first few whose drawing is least like the original.
        Whatever goes wrong leaves ``picks[i]``. Returns the donors and {face: (G^s's drawing, the
        part map it was drawn from)} of the faces whose kept candidate is already drawn."""
        out, drawn = list(picks), {}
        known = [keys is not None and int(keys[i]) in self._donor_of for i in range(len(picks))]
        new = [i for i, k in enumerate(known) if not k]
        for i in range(len(picks)):
            if known[i]:
                out[i] = self._donor_of[int(keys[i])]
        if not new:
            return out, drawn
        taken = set(self._donor_of.values())
        per_face = min(len(self.donors), self.picker.per_face(len(new)))
        where = {i: anchors(own[i], hulls[i]) for i in new}  # eyes and mouth of G's map: the chips' warp
        try:
            originals = self.picker.embed(crops[new], [where[i] for i in new])
        except Exception as e:  # noqa: BLE001 - fail closed: the faces are still redrawn, with picks[i]
            originals = None
            self._warn_pick(e, [picks[i] for i in new])
        for j, i in enumerate(new):
            if originals is not None:
                try:
                    cands = self.picker.order(originals[j], taken)[:per_face]
                    if len(cands) == 1:
                        out[i] = cands[0]
                    else:
                        key = None if keys is None else keys[i]
                        fakes, maps = self._drawings(x[i], own[i], hulls[i], masks[i], cands, key)
                        k = self.picker.choose(originals[j], _to_uint8(self._composite(fakes, x[i], masks[i])),
                                               where[i])
                        out[i], drawn[i] = cands[k], (fakes[k], maps[k])
                except Exception as e:  # noqa: BLE001 - fail closed, as above
                    out[i] = picks[i]
                    drawn.pop(i, None)
                    self._warn_pick(e, [picks[i]])
            taken.add(out[i])
            if keys is not None:
                self._donor_of[int(keys[i])] = out[i]
        return out, drawn

    @staticmethod
    def _warn_pick(error: Exception, donors: list[int]) -> None:
        warnings.warn(f"picking a donor failed ({type(error).__name__}: {error}); using donor "
                      f"{', '.join(map(str, donors))}", RuntimeWarning, stacklevel=3)

    def _drawings(self, x, own, hull, mask, cands: list[int], key) -> tuple[np.ndarray, np.ndarray]:
        """((K, 3, S, S) G^s's output, (K, S, S) the part maps it drew from) for the face (``x``, unit
        crop; ``own``, G's map) drawn with each donor of ``cands``, in one G^s call, with the context
        around ``mask`` kept as in :meth:`_draw`."""
        k = len(cands)
        prepared = own_part(own, hull)
        maps = np.stack([self._transplant(own, d, hull, prepared) for d in cands])
        onehot = _onehot(maps)
        m = np.broadcast_to(mask[None, None], (k, 1) + mask.shape)
        context = np.broadcast_to(x[None] * (1 - mask[None]), (k,) + x.shape)
        style = (np.repeat(self._noise(1, None if key is None else [key]), k, 0),) if self.z_dim else ()
        return self._run_G_s(onehot, np.ascontiguousarray(context), np.ascontiguousarray(m), *style), maps

    @staticmethod
    def _composite(fakes: np.ndarray, x: np.ndarray, mask: np.ndarray) -> np.ndarray:
        """G^s's drawings of one face inside its ``mask``, the crop ``x`` around it (unit range)."""
        return mask[None, None] * fakes + (1 - mask[None, None]) * x[None]

    def donor_drawings(self, crop: np.ndarray, box=None) -> tuple[np.ndarray | None, np.ndarray]:
        """(anchors of G's map, (K, S, S, 3) uint8 drawings of ``crop`` with every donor), as the
        pipeline would draw it (``box``: the face box in crop pixels, default the centre 1/1.3):
        what ``tools/fit_donor_bias.py`` measures the donors' pulls on."""
        s = self.input_size
        if self.donors is None or not self.context:
            raise ValueError("donor drawings need donor parts and a context G^s")
        box = _centre_box(s) if box is None else np.asarray(box)
        x = _to_unit(np.asarray(crop)[None])
        own = self._maps(x, np.asarray(crop)[None]).argmax(1).astype(np.uint8)[0]
        hull = face_hull(own)
        hull = np.zeros((s, s), bool) if hull is None else hull
        mask = face_mask(own, box, hull=hull).astype(np.float32)
        k = len(self.donors)  # in batches: one G^s call over hundreds of drawings is slower per drawing
        drawn = [self._drawings(x[0], own, hull, mask, list(range(i, min(k, i + 32))), None)[0]
                 for i in range(0, k, 32)]
        return anchors(own, hull), _to_uint8(self._composite(np.concatenate(drawn), x[0], mask))

    def unchanged(self, key: int, crop: np.ndarray) -> bool:
        """Whether track ``key`` has a drawing, made from a crop that ``crop`` ((S, S, 3) uint8)
        differs from by more than ``still`` over at most :data:`MOVED` of the drawing's mask
        (:func:`_change_map`): the face has not moved, though an eye or the mouth may have."""
        mem = self._memory.get(int(key))
        if self.still is None or mem is None or mem[2] is None or mem[3] is None:
            return False
        changed = _change_map(crop, mem[3], mem[2][1], self.still)
        return changed.size > 0 and changed.mean() <= MOVED

    def drift(self, key: int, crop: np.ndarray) -> tuple[float, float] | None:
        """(dx, dy) in crop pixels at S: how far the face in ``crop`` ((S, S, 3) uint8) lies moved
        from where it was in the crop track ``key``'s last drawing was made from. The crop's centre
        half (the face itself, as the pipeline cuts faces: no background, which stays where it is)
        is found in ``crop`` by normalized cross-correlation of the lightly blurred grey images,
        within :data:`DRIFT_REACH` of the crop's size, then below a pixel by a gradient step.
        None without a drawing, or where the best match correlates below :data:`DRIFT_MATCH`."""
        mem = self._memory.get(int(key))
        s = crop.shape[0]
        if mem is None or mem[3] is None or mem[3].shape != crop.shape[:2]:
            return None
        q, r = s // 4, max(2, int(DRIFT_REACH * s))
        grey, face = _grey(crop), mem[3][q:s - q, q:s - q]
        score = cv2.matchTemplate(grey[q - r:s - q + r, q - r:s - q + r], face, cv2.TM_CCOEFF_NORMED)
        _, best, _, (x, y) = cv2.minMaxLoc(score)
        if best < DRIFT_MATCH:
            return None
        # the rest below a pixel: one Lucas-Kanade step (where the face sits now ~ the face moved by
        # d, i.e. now - face ~ -d . grad(face)); 0 for an unchanged crop, unlike a fitted peak
        now = grey[y + q - r:y + s - q - r, x + q - r:x + s - q - r]
        gy, gx = np.gradient(face)
        a = np.array([[(gx * gx).sum(), (gx * gy).sum()], [(gx * gy).sum(), (gy * gy).sum()]])
        b = -np.array([(gx * (now - face)).sum(), (gy * (now - face)).sum()])
        if abs(np.linalg.det(a)) < 1e-6:
            return float(x - r), float(y - r)
        fx, fy = np.clip(np.linalg.solve(a, b), -1.0, 1.0)
        return float(x - r + fx), float(y - r + fy)

    def _remember(self, key: int, slot: int, value, zone: np.ndarray | None = None):
        """Exponential running mean of ``value`` for track ``key`` (slot 0: G's probabilities, 1: the
        drawn face), weight ``1 - smoothing`` on the new frame, ``1 - MOUTH_SMOOTHING`` inside
        ``zone`` ((S, S) bool, :meth:`_mouth_zone`). Slot 2 holds the last drawing's (part map,
        mask) and slot 3 the crop it was drawn from (as :func:`_grey`), set by :meth:`_draw` for
        :meth:`_every_nth`."""
        mem = self._memory.setdefault(key, [None, None, None, None])
        old = mem[slot]
        if old is not None and old.shape == value.shape:
            keep = np.float32(self.smoothing)
            if zone is not None:
                keep = np.where(zone, np.float32(MOUTH_SMOOTHING), keep)
            value = keep * old + (1 - keep) * value
        mem[slot] = value
        return value

    def _mouth_zone(self, key: int, now: np.ndarray) -> np.ndarray:
        """(S, S) bool: around the mouth of this frame's map ``now`` and of track ``key``'s running
        mean, grown by S/10 px (the donor's lips, parted, reach further): where the means follow
        the frame faster (:data:`MOUTH_SMOOTHING`), so a talking face's mouth keeps up."""
        mouth = np.isin(now, MOUTH)
        mem = self._memory.get(key)
        if mem is not None and mem[0] is not None and mem[0].shape[1:] == now.shape:
            mouth |= np.isin(mem[0].argmax(0), MOUTH)
        k = max(3, self.input_size // 10) | 1
        return cv2.dilate(mouth.astype(np.uint8), np.ones((k, k), np.uint8)).astype(bool)

    def forget(self, keys=None) -> None:
        """Drop the running means of ``keys`` (all when None): a new video, or tracks that ended."""
        if keys is None:
            self._memory.clear()
            self._donor_of.clear()
            self._settling.clear()
        for k in keys or ():
            self._memory.pop(int(k), None)
            self._donor_of.pop(int(k), None)
            self._settling.discard(int(k))

    def _noise(self, n: int, keys) -> np.ndarray:
        """(n, z_dim) float32 noise: from the running generator, or one fixed z per key."""
        if keys is None:
            return self._rng.standard_normal((n, self.z_dim), dtype=np.float32)
        keys = [int(k) for k in keys]
        if len(keys) != n:
            raise ValueError(f"expected {n} keys, got {len(keys)}")
        return np.stack([np.random.default_rng([self.seed % 2**32, k % 2**63]).standard_normal(
            self.z_dim, dtype=np.float32) for k in keys])


BATCH = 2
"""Faces per OpenVINO call of G or G^s, at most. A compile with a free batch size keeps the
activations of the largest batch it has run; after a scene cut of a crowded clip every face is new
and due at once (16 at 1080p). 2 against 4: the CLI's peak RSS on 16 crowded 1080p faces 919 against
962 MB, G + G^s 14.8 against 14.4 ms per face (16 faces a call; scratch timings, 2026-12-20)."""


STILL = 4.0
"""Grey levels: a tracked face whose crop (at S) has changed by less than this everywhere since
its last drawing is not redrawn (:func:`_changed`). Sensor noise of sigma 8 changes the measure by
~1; a blink or a mouth opening by >> 4."""


MOVED = 0.25
"""A tracked face whose crop changed (:func:`_change_map`) over at most this share of its mask has
not moved: an eye or the mouth changed. A move shifts every edge of the face. Requiring no change
at all moved the crop of a talking face with its jittering box: flicker 2.08 against 0.79 (tuning
photos, a mouth band opening every other frame; a scratch script)."""


DRIFT_MATCH = 0.8
"""Normalized cross-correlation below which :meth:`Synthesizer.drift` finds no face to follow."""
DRIFT_REACH = 0.1
"""How far :meth:`Synthesizer.drift` looks, in shares of the crop's size (12.8 px at S = 128): a face
moving up to ~10 % of its size per frame (the pipeline first moves the crop with the face's box)."""


MOUTH_SMOOTHING = 0.3
"""The running means' weight on the past around the mouth (elsewhere ``Synthesizer.smoothing``,
0.8): at 0.8 a mouth that opened took ~10 frames to be drawn open, too slow for speech."""
SETTLED = 1.0
"""Grey levels: a track's running mean of its drawn face has settled when the last redraw moved it
by at most this much (averaged over ~S/14-px neighbourhoods, as :func:`_change_map`), i.e. when
what is left of a change is under 5 levels at the smoothing of 0.8."""
SETTLED_LABELS = 0.01
"""... and when the part map of its running mean differs from the frame's own map in at most this
share of the mask (a mouth that opened is ~3 % of it)."""


def _settled(before: np.ndarray | None, after: np.ndarray, now: np.ndarray, mean: np.ndarray,
             mask: np.ndarray) -> bool:
    """Whether a redraw left a track's running means where they were: its drawn face (``before`` ->
    ``after``, (3, S, S) unit range; ``before`` None for a new track) moved by at most
    :data:`SETTLED` grey levels everywhere inside ``mask`` (> 0.5), and the map of its mean
    probabilities (``mean``) agrees with this frame's (``now``) but for :data:`SETTLED_LABELS`."""
    inside = mask > 0.5
    if not inside.any():
        return True
    if (now != mean)[inside].mean() > SETTLED_LABELS:
        return False
    if before is None or before.shape != after.shape:
        return True
    k = max(3, after.shape[-1] // 14) | 1
    moved = cv2.blur(np.abs(after - before).mean(0) * 127.5, (k, k))
    return bool(moved[inside].max() <= SETTLED)


def _grey(img: np.ndarray) -> np.ndarray:
    """(S, S, 3) uint8 RGB -> (S, S) float32 grey, lightly blurred (what :func:`_change_map` compares)."""
    g = cv2.cvtColor(img, cv2.COLOR_RGB2GRAY).astype(np.float32)
    return cv2.GaussianBlur(g, (0, 0), sigmaX=1.5)


def _change_map(crop: np.ndarray, seen: np.ndarray, mask: np.ndarray, still: float) -> np.ndarray:
    """The pixels inside ``mask`` (> 0.5) where ``crop`` ((S, S, 3) uint8) differs from ``seen`` (a
    crop as :func:`_grey`) by more than ``still`` grey levels: the absolute difference of the lightly
    blurred grey images, averaged over ~S/14-px neighbourhoods (so per-pixel noise averages out and
    a local change, an eye or the mouth, still counts)."""
    k = max(3, crop.shape[0] // 14) | 1
    local = cv2.blur(np.abs(_grey(crop) - seen), (k, k))
    return (local > still)[mask > 0.5]


def _changed(crop: np.ndarray, seen: np.ndarray, mask: np.ndarray, still: float) -> bool:
    """Whether ``crop`` (S, S, 3 uint8) differs from ``seen`` (the crop a face was drawn from, as
    :func:`_grey`) by more than ``still`` grey levels somewhere inside ``mask`` (:func:`_change_map`)."""
    return bool(_change_map(crop, seen, mask, still).any())


def _to_unit(crops: np.ndarray) -> np.ndarray:
    """(N, S, S, 3) uint8 RGB -> (N, 3, S, S) float32 in [-1, 1], what G takes."""
    return np.ascontiguousarray(crops.transpose(0, 3, 1, 2), np.float32) / 127.5 - 1.0


def _to_uint8(images: np.ndarray) -> np.ndarray:
    """(N, 3, S, S) float32 images in [-1, 1] -> (N, S, S, 3) uint8 RGB."""
    out = ((np.clip(images, -1, 1) + 1) * 127.5).round().astype(np.uint8)
    return np.ascontiguousarray(out.transpose(0, 2, 3, 1))


def _onehot(labels: np.ndarray) -> np.ndarray:
    """(N, S, S) uint8 part maps -> (N, N_PARTS, S, S) float32 one-hot, what G^s takes."""
    return (labels[:, None] == np.arange(N_PARTS, dtype=np.uint8)[:, None, None]).astype(np.float32)


def _softmax(logits: np.ndarray) -> np.ndarray:
    """Softmax over axis 1 (G's part classes), float32."""
    e = np.exp(logits - logits.max(1, keepdims=True))
    return e / e.sum(1, keepdims=True)


def _inputs_of(G_s) -> tuple[bool, int]:
    """(context, z_dim) of a G^s module: whether it takes (part map, context, mask), else the size
    of its noise z (0: the part map alone)."""
    return bool(getattr(G_s, "takes_context", False)), int(getattr(G_s, "z_dim", 0) or 0)


def _run_time(G_s):
    """What runs as G^s: a context G^s with a style z is fed eps ~ N(0, I) through its fitted
    style distribution (:class:`faceanon.models.StyleSampler`); any other G^s as it is."""
    context, z_dim = _inputs_of(G_s)
    if not (context and z_dim and hasattr(G_s, "z_mean")):
        return G_s
    from faceanon.models import StyleSampler

    return StyleSampler(G_s)


def _example_inputs(s: int, context: bool, z_dim: int) -> tuple[tuple, tuple]:
    """Torch inputs (batch 1) to trace G and G^s at S = ``s``."""
    import torch

    x, seg, mask = torch.zeros(1, 3, s, s), torch.zeros(1, N_PARTS, s, s), torch.ones(1, 1, s, s)
    if context:
        return (x,), ((seg, x, mask, torch.zeros(1, z_dim)) if z_dim else (seg, x, mask))
    return (x,), ((seg, torch.zeros(1, z_dim)) if z_dim else (seg,))


def _plain(module):
    """A CPU copy of ``module`` without spectral-norm parametrizations (folded into plain weights:
    the same eval-mode network; OpenVINO has no rule for the power iteration's vdot)."""
    from faceanon.models.spade import remove_spectral_norm

    return remove_spectral_norm(copy.deepcopy(module).cpu())


def _batched(model):
    """An OpenVinoModel as ``run(*arrays) -> array`` (its first output), at most :data:`BATCH`
    faces per call."""

    def run(*arrays: np.ndarray) -> np.ndarray:
        n = len(arrays[0])
        return np.concatenate([model(*(a[i:i + BATCH] for a in arrays))[0] for i in range(0, n, BATCH)])

    return run


class CompiledGenerators(NamedTuple):
    """G and G^s of a weights folder as OpenVINO IR (:func:`compiled_generators`)."""

    G: Path  # the IR's .xml
    G_s: Path
    input_size: int
    context: bool  # G^s takes (part map, context, mask), + z when z_dim > 0
    z_dim: int  # else (part map, z) when z_dim > 0, else (part map)
    int8: bool = False  # G and G_s are the int8 IR of INT8_FILES


IR_FORMAT = 2
"""Bump when what :func:`_trace_main` writes changes; part of the IR cache key."""
IR_KEEP = 4
"""Weights folders whose IR the cache keeps (the most recently used)."""


def compiled_generators(directory: Path | None = None, *, timeout: float = 180) -> CompiledGenerators:
    """G and G^s of ``directory`` as OpenVINO IR, from the cache (``$FACEANON_CACHE/openvino/
    generators/<key>``): the key hashes the two files' sha256 (verified here), the network code
    (``faceanon/models``), OpenVINO's version and :data:`IR_FORMAT`. A miss is traced in a child
    process (``python -m faceanon.synthesis``, ~5 s), so this process never imports torch: torch
    alone is ~185 MB of RSS. Raises WeightsError for weights that fail their check and
    RuntimeError when the child fails (the caller can trace in-process instead)."""
    import openvino as ov

    from faceanon.registry import cache_dir

    directory = Path(directory) if directory is not None else weights.weights_dir()
    key = hashlib.sha256(f"{IR_FORMAT}|{ov.__version__}".encode())
    manifest = weights.read_manifest(directory)
    for name in (G_FILE, G_S_FILE):
        weights.resolve(name, directory)  # sha256-verified
        key.update(manifest[name]["sha256"].encode())
    for src in sorted((Path(__file__).resolve().parent / "models").glob("*.py")):
        key.update(src.read_bytes())
    folder = cache_dir() / "openvino" / "generators" / key.hexdigest()[:32]
    compiled = _read_entry(folder)
    if compiled is None:  # missing or damaged: the child writes a whole new entry in its place
        _trace_in_child(directory, folder, timeout)
        compiled = _read_entry(folder)
        if compiled is None:
            raise RuntimeError(f"no usable G / G^s IR in {folder}")
    os.utime(folder)  # most recently used: kept by _prune_folders
    return compiled


def _read_entry(folder: Path) -> CompiledGenerators | None:
    """The cache entry in ``folder``, or None when it is missing or damaged."""
    try:
        meta = json.loads((folder / "meta.json").read_text())
        compiled = CompiledGenerators(folder / "G.xml", folder / "G_s.xml", int(meta["input_size"]),
                                      bool(meta["context"]), int(meta["z_dim"]))
    except (OSError, ValueError, KeyError, TypeError):
        return None
    files = (compiled.G, compiled.G_s, compiled.G.with_suffix(".bin"), compiled.G_s.with_suffix(".bin"))
    return compiled if all(f.is_file() for f in files) else None


def _trace_in_child(directory: Path, folder: Path, timeout: float) -> None:
    """Run :func:`_trace_main` in a fresh interpreter. It must import this very file (not another
    faceanon on its path, whose networks could differ from the code the cache key hashes), and it
    cannot start from a frozen application, whose executable is not a Python."""
    if getattr(sys, "frozen", False):
        raise RuntimeError("a frozen application cannot start a Python child process")
    cmd = [sys.executable, "-m", "faceanon.synthesis", str(directory), str(folder), str(Path(__file__).resolve())]
    try:
        done = subprocess.run(cmd, stdin=subprocess.DEVNULL, capture_output=True, text=True, timeout=timeout)
    except (OSError, subprocess.TimeoutExpired) as e:
        raise RuntimeError(f"tracing G / G^s in a child process failed: {e}") from None
    if done.returncode != 0:
        last = (done.stderr.strip().splitlines() or [f"exit status {done.returncode}"])[-1]
        raise RuntimeError(f"tracing G / G^s in a child process failed: {last}")


def _trace_main(directory: str, folder: str) -> None:
    """Trace the G and G^s of weights folder ``directory`` into IR in ``folder`` (G.xml, G_s.xml
    with their .bin, meta.json), written under a temporary name and renamed when complete."""
    from faceanon.inference import save_ir, trace

    G, G_s, size = load_generators(Path(directory))
    context, z_dim = _inputs_of(G_s)
    G_s = _run_time(G_s)
    folder = Path(folder)
    tmp = folder.with_name(f"{folder.name}.{os.getpid()}.tmp")
    shutil.rmtree(tmp, ignore_errors=True)
    for name, module, inputs in zip(("G", "G_s"), (G, G_s), _example_inputs(size, context, z_dim), strict=True):
        save_ir(trace(_plain(module), inputs), tmp / f"{name}.xml")
    (tmp / "meta.json").write_text(json.dumps({"input_size": size, "context": context, "z_dim": z_dim}))
    # Only whole entries are renamed in, so readers never see one half written. The place may hold
    # another process's finished entry (kept), or a damaged one (replaced).
    try:
        if folder.exists() and _read_entry(folder) is None:
            shutil.rmtree(folder, ignore_errors=True)
        tmp.rename(folder)
    except OSError:
        if _read_entry(folder) is None:
            raise
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    _prune_folders(folder.parent)


def _prune_folders(parent: Path, keep: int = IR_KEEP) -> None:
    """Delete all but the ``keep`` most recently used IR folders in ``parent``, and temporary ones
    over an hour old (a trace that was interrupted)."""
    import time

    folders = [p for p in parent.iterdir() if p.is_dir()]
    entries = sorted((p for p in folders if not p.name.endswith(".tmp")), key=lambda p: p.stat().st_mtime,
                     reverse=True)
    stale = [p for p in folders if p.name.endswith(".tmp") and time.time() - p.stat().st_mtime > 3600]
    for old in entries[keep:] + stale:
        shutil.rmtree(old, ignore_errors=True)


def load_generators(directory: Path | None):
    """(G, G^s, S): the folder's generators as torch modules (sha256-verified)."""
    from faceanon.weights import load_generator

    g_blob = weights.load_named(G_FILE, directory)
    s_blob = weights.load_named(G_S_FILE, directory)
    size = int(g_blob.get("meta", {}).get("input_size", 0))
    if size <= 0 or size != int(s_blob.get("meta", {}).get("input_size", size)):
        raise WeightsError("G.pt and G_s.pt disagree on (or lack) meta.input_size")
    try:
        return load_generator(g_blob), load_generator(s_blob), size
    except (KeyError, RuntimeError, TypeError, ValueError) as e:
        raise WeightsError(f"generator weights do not fit their architecture: {e}") from None


def load_synthesizer(directory: Path | None = None, *, device: str = "cpu", seed: int = 0,
                     parts: str = "auto", engine: str = "auto", threads: int | None = None,
                     pick: int = PICK, precision: str = SYNTH_PRECISION) -> Synthesizer:
    """Build the Synthesizer from ``weights/G.pt`` and ``weights/G_s.pt`` (sha256-verified).

    ``parts``: "donor" (inner parts from ``weights/donor_parts.npz``), "own" (G's map only, the
    paper) or "auto" (donor when the donor file is installed). ``engine`` (see
    :class:`Synthesizer`): "auto" is "openvino" on the CPU when OpenVINO is installed (bf16 where the
    CPU has the kernels, :func:`faceanon.inference.bf16_supported`, else fp32: 110 against torch fp32's
    181 ms per face on an AVX2-only CPU, one thread), else "torch". OpenVINO runs the IR cached by
    :func:`compiled_generators`, without torch in this process; when that fails, G and G^s are
    traced here. ``threads``: OpenVINO's threads (None: all cores; torch's own count is the caller's).
    ``pick``: with donor parts and the picker's files (``weights/faceres.onnx``, ``donor_bias.npz``)
    listed in the manifest, each new face gets the donor a face recogniser predicts least like the
    original; with ``pick`` > 1, the one of that many predicted donors whose drawing is least like it
    (:class:`faceanon.picker.DonorPicker`); 0: donor ``key % K``, no recogniser. ``precision``
    (:data:`PRECISIONS`): "int8" needs OpenVINO on the CPU and the folder's int8 files (else
    WeightsError or DeviceError), "auto" takes them where they fit and the CPU runs int8 fast."""
    if precision not in PRECISIONS:
        raise ConfigError(f"synthesis precision must be one of {', '.join(PRECISIONS)}, got {precision!r}")
    if not generators_installed(directory):
        raise WeightsError(
            "no generator weights are installed (weights/G.pt and weights/G_s.pt); "
            "use --mode blur, or train them with `faceanon train` and `faceanon export`"
        )
    if parts == "auto":
        parts = "donor" if donors_installed(directory) else "own"
    if parts not in PARTS_MODES:
        raise WeightsError(f"unknown parts mode '{parts}' (choose from auto, {', '.join(PARTS_MODES)})")
    if parts == "donor" and not donors_installed(directory):
        raise WeightsError(f"--parts donor needs {DONORS_FILE} in the weights folder "
                           "(make it with `faceanon data donors`), or use --parts own")
    donors = load_donors(directory) if parts == "donor" else None
    if pick < 0:
        raise ConfigError(f"--pick must be 0 (off) or more, got {pick}")
    chooser = None
    if donors is not None and pick > 0 and picker.listed(directory):
        chooser = picker.load_picker(directory, candidates=pick, threads=threads)
        if len(chooser.bias) != len(donors):
            raise WeightsError(f"{picker.BIAS_FILE} has {len(chooser.bias)} donors, {DONORS_FILE} "
                               f"{len(donors)}: refit it with tools/fit_donor_bias.py")
    from faceanon import inference

    openvino = device == "cpu" and inference.available()
    if precision == "int8" and not (openvino and engine in ("auto", "openvino")):
        raise DeviceError("int8 G / G^s run in OpenVINO on the CPU (the fast extra, --device cpu)")
    int8 = precision == "int8" or (precision == "auto" and inference.int8_fast() and int8_installed(directory))
    if engine in ("auto", "openvino") and openvino:
        try:
            compiled = compiled_generators(directory)  # WeightsError (a failed check) goes to the caller
        except RuntimeError:  # the child failed (say, an unwritable cache): traced here below
            compiled = None
        if int8 and compiled is not None:
            # files that fail their check are a WeightsError for the caller; OpenVINO failing to run
            # them is one too when int8 was asked for, else the float networks run (below)
            int8_compiled = int8_generators(directory, compiled)
            try:
                return Synthesizer(compiled=int8_compiled, engine="openvino", seed=seed, donors=donors,
                                   threads=threads, picker=chooser)
            except Exception as e:  # noqa: BLE001
                if precision == "int8":
                    raise WeightsError(f"OpenVINO cannot run the int8 G / G^s ({type(e).__name__}: {e})") from None
                warnings.warn(f"OpenVINO cannot run the int8 G / G^s ({type(e).__name__}: {e}); running them in "
                              "float", RuntimeWarning, stacklevel=2)
        elif precision == "int8":
            raise WeightsError("the float IR of G / G^s could not be written to the cache (it gives the int8 "
                               "files' input size and inputs)")
        if compiled is not None:
            try:
                return Synthesizer(compiled=compiled, engine="openvino", seed=seed, donors=donors, threads=threads,
                                   picker=chooser)
            except Exception:  # noqa: BLE001 - a damaged cache entry: dropped, traced here below
                shutil.rmtree(compiled.G.parent, ignore_errors=True)
    G, G_s, size = load_generators(directory)
    if engine == "auto":
        if openvino:
            try:
                return Synthesizer(G, G_s, input_size=size, device=device, seed=seed, donors=donors,
                                   engine="openvino", threads=threads, picker=chooser)
            except Exception as e:  # OpenVINO is a speed-up only: torch runs the same networks
                warnings.warn(f"OpenVINO could not compile G / G^s ({type(e).__name__}: {e}); running them in torch",
                              RuntimeWarning, stacklevel=2)
        engine = "torch"
    return Synthesizer(G, G_s, input_size=size, device=device, seed=seed, donors=donors, engine=engine,
                       threads=threads, picker=chooser)


if __name__ == "__main__":  # the child process of compiled_generators
    if Path(__file__).resolve() != Path(sys.argv[3]).resolve():
        sys.exit(f"this faceanon ({Path(__file__).resolve()}) is not the parent's ({sys.argv[3]})")
    _trace_main(*sys.argv[1:3])
