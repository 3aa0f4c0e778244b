"""The "natural" recipe: G^s with context (:class:`faceanon.models.ContextSPADEGenerator`) and a
supervised G, trained on the pipeline's own crops of real photos (``faceanon data real``).

Why not the paper's Algorithm 1 alone: its G^s draws the whole crop from the part map, and
Algorithm 2 then keeps the original outside the face — so the drawn face meets a background it
never saw (halo, glow, colour seams). Here G^s is given that kept background (the crop with the
face region zeroed) and learns to draw the face region only. Pairs are (FaceMesh part map of x,
x with its face masked) → x: the supervised form of the paper's footnote (x_i paired with y_i).

Losses per step (named, summed by the loop, the paper's synthesis terms plus a reconstruction
term): ``adv`` hinge over a multiscale D^s conditioned on (image, part map, mask); ``fm`` feature
matching against x; ``vgg`` VGG16 perceptual distance (relu1_2..relu3_3, layer weights as SPADE's);
``l1`` on the face region. G is trained with cross-entropy against the FaceMesh map (``seg``).
With ``z_dim`` > 0 (SPADE's multimodal mode) G^s also takes a style z: in training the encoder E
gives it the real face's (z = mu + σ·ε), and ``kl`` (λ_kl · KL(q(z|x) ‖ N(0, I)), summed over z's
dimensions, averaged over the batch, each dimension's first ``kl_free`` nats free, ramped up over
``kl_warmup`` steps) keeps it near N(0, I). Export fits the distribution of E's z over the training
faces into G^s (:func:`style_distribution`), and run time draws a new person per face from it,
instead of the mean face the reconstruction losses pull a deterministic G^s towards.
bf16 autocast + channels_last on CPU (AMX; fp32 on a CPU without native bf16); fp32 master weights.

A run folder holds ``config.json`` (with the precision its first start computed in),
``losses.jsonl`` (a ``{"start": true, "precision": ...}`` line at each start and resume, as a run
may resume on another CPU; then the losses), PNG grids and ``checkpoints/last.pt`` (resumable:
nets, optimizers, step, RNG).
"""

from __future__ import annotations

import json
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import cv2
import numpy as np
import torch
import torch.nn.functional as F

from faceanon import partmaps, weights
from faceanon.device import cpu_bf16
from faceanon.errors import ConfigError, InputError, OutputError
from faceanon.models import build
from faceanon.models.vgg import VGG16Features
from faceanon.training.data import PartsDataset
from faceanon.training.identity import KEYPOINTS, align_theta, identity_term, load_mobileface
from faceanon.types import N_PARTS, PART_LABELS

VGG_WEIGHTS = (1 / 32, 1 / 16, 1 / 8)  # relu1_2, relu2_2, relu3_3 (SPADE's first three)


@dataclass(frozen=True)
class NaturalConfig:
    size: int = 64  # the shipped weights; 128 is the next step on more compute
    nf: int = 32
    spade_hidden: int = 32
    ndf: int = 32
    num_D: int = 2
    n_layers_D: int = 3
    ngf_G: int = 16  # G (segmentation), ResnetGenerator
    n_blocks_G: int = 4
    batch_size: int = 8
    steps: int = 4000
    lr_g: float = 2e-4
    lr_d: float = 2e-4
    lr_seg: float = 1e-3
    lambda_adv: float = 1.0
    lambda_fm: float = 10.0
    lambda_vgg: float = 10.0
    lambda_l1: float = 5.0
    vgg_size: int = 64
    grow: tuple[float, float] = (0.01, 0.06)  # face-mask growth x S, drawn per sample
    oval_scale: tuple[float, float] = (0.95, 1.15)
    train_G: bool = True
    seed: int = 0
    log_every: int = 25
    image_every: int = 200
    checkpoint_every: int = 100
    bf16: bool = True
    z_dim: int = 0  # > 0: G^s takes a style z, and E is trained with it
    nf_E: int = 32
    lambda_kl: float = 0.01  # per nat beyond the free bits (SPADE: 0.05); set once, not swept
    kl_free: float = 1.0  # nats per z dimension the KL term lets through unpenalized ("free bits")
    kl_warmup: int = 1500  # E's first steps ramp λ_kl up from 0
    lambda_id: float = 0.0  # > 0: the identity term (training/identity.py): MobileFaceNet's cosine to x
    id_margin: float = 0.2  # cosines (drawing, original) up to this cost nothing
    # True: the identity term is paid on a second drawing, from a donor's part map (the shipped
    # weights/donor_parts.npz transplanted into x's map, as at run time), with its own adversarial
    # term (D^s also sees it as fake); the reconstruction losses stay on the drawing from x's own map
    id_donors: bool = False
    # True: the same second drawing from a donor's map, paying only the adversarial term: G^s is to
    # draw a face that looks real from the transplanted maps it gets at run time, not only from a
    # photo's own map. D^s judges it, and the photo beside it, on the map with the face's inner
    # parts blanked to skin (partmaps.own_part's), the same for both: conditioned on the donor map
    # D^s could tell a donor drawing by its map alone (tried: G^s then drew coloured noise)
    donor_adv: bool = False
    # > 0: the donor drawing (id_donors, donor_adv) also pays G's cross-entropy against the donor
    # map inside the mask: it must show the donor's parts where the map puts them (the paper's
    # G^s-G consistency, as an anchor for a drawing no photo exists of)
    lambda_seg_donor: float = 0.0
    datasets: tuple[str, ...] = field(default_factory=tuple)

    def __post_init__(self) -> None:
        if self.size % 16 or self.batch_size < 1 or self.steps < 0:
            raise ConfigError("natural recipe: size must be a multiple of 16, batch_size >= 1, steps >= 0")
        if self.id_donors and (self.lambda_id <= 0 or self.z_dim):
            raise ConfigError("natural recipe: id_donors needs lambda_id > 0 and no style z")
        if self.donor_adv and (self.id_donors or self.z_dim or self.lambda_id > 0):
            raise ConfigError("natural recipe: donor_adv takes no style z and no identity term (that is id_donors)")

    def arch_args(self) -> dict[str, tuple[str, dict[str, Any]]]:
        z = {"z_dim": self.z_dim} if self.z_dim else {}
        style = {"E": ("style_encoder", {"size": self.size, "z_dim": self.z_dim, "nf": self.nf_E})} \
            if self.z_dim else {}
        return {
            "G_s": ("context_spade_generator", {"size": self.size, "label_channels": N_PARTS, "nf": self.nf,
                                                "spade_hidden": self.spade_hidden, **z}),
            "D_s": ("multiscale_discriminator", {"in_channels": 3 + N_PARTS + 1, "ndf": self.ndf,
                                                 "n_layers": self.n_layers_D, "num_D": self.num_D}),
            "G": ("resnet_generator", {"in_channels": 3, "out_channels": N_PARTS, "ngf": self.ngf_G,
                                       "n_blocks": self.n_blocks_G, "out_activation": "none"}),
            **style,
        }

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> NaturalConfig:
        d = {k: (tuple(v) if isinstance(v, list) else v) for k, v in d.items() if k in cls.__dataclass_fields__}
        return cls(**d)


class Samples:
    """All samples of one or more part datasets in memory: images (N, S, S, 3) uint8, part maps
    (N, S, S) uint8, the detected face box in crop pixels (N, 4) and its five keypoints (N, 5, 2)
    in :data:`faceanon.training.identity.KEYPOINTS` order (NaN where ``meta.jsonl`` has none)."""

    def __init__(self, roots: list[str | Path], size: int) -> None:
        imgs, maps, boxes, ids, kps = [], [], [], [], []
        for root in roots:
            ds = PartsDataset(root, size)
            meta = {}
            for line in (Path(root) / "meta.jsonl").read_text().splitlines():
                rec = json.loads(line)
                meta[rec["id"]] = rec
            for i in range(len(ds)):
                img, pm = ds.load(i)
                sid = ds.ids[i]
                b = meta.get(sid, {}).get("box")
                f = size / ds.size
                box = [v * f for v in b] if b else _box_from_hull(pm)
                k = meta.get(sid, {}).get("keypoints") or {}
                kps.append([[c * f for c in k[n]] if n in k else [np.nan, np.nan] for n in KEYPOINTS])
                imgs.append(img)
                maps.append(pm)
                boxes.append(box)
                ids.append(sid)
        if not imgs:
            raise ConfigError(f"no samples in {', '.join(map(str, roots))}")
        self.images = np.stack(imgs)
        self.parts = np.stack(maps)
        self.boxes = np.asarray(boxes, np.float32)
        self.keypoints = np.asarray(kps, np.float32).reshape(-1, 5, 2)
        self.ids = ids

    def __len__(self) -> int:
        return len(self.ids)


def _box_from_hull(pm: np.ndarray) -> list[float]:
    h = partmaps.face_hull(pm)
    if h is None:
        s = pm.shape[0]
        return [0.2 * s, 0.15 * s, 0.8 * s, 0.9 * s]
    x0, y0, x1, y1 = partmaps.hull_box(h)
    return [float(x0), float(y0), float(x1 + 1), float(y1 + 1)]


def make_batch(samples: Samples, idx: np.ndarray, cfg: NaturalConfig, rng: np.random.Generator,
               keypoints: bool = False):
    """Tensors x (B, 3, S, S) in [-1, 1], seg one-hot (B, L, S, S), labels (B, S, S), mask (B, 1, S, S);
    with ``keypoints`` also the five keypoints (B, 5, 2) of the (possibly flipped) crops."""
    s = cfg.size
    xs, labs, masks, kps = [], [], [], []
    for i in idx:
        img, pm, box = samples.images[i], samples.parts[i], samples.boxes[i].copy()
        kp = samples.keypoints[i].copy()
        if rng.random() < 0.5:  # horizontal flip (labels have no left/right classes)
            img, pm = img[:, ::-1], pm[:, ::-1]
            box[[0, 2]] = s - box[[2, 0]]
            kp[:, 0] = s - 1 - kp[:, 0]  # points in pixel-index coordinates (as align_theta reads them)
            kp = kp[[1, 0, 2, 4, 3]]  # the image-left eye / mouth corner is now the other one
        kps.append(kp)
        m = partmaps.face_mask(pm, box, grow=rng.uniform(*cfg.grow), oval_scale=rng.uniform(*cfg.oval_scale))
        xs.append(np.ascontiguousarray(img))
        labs.append(np.ascontiguousarray(pm))
        masks.append(m)
    x = torch.from_numpy(np.stack(xs)).permute(0, 3, 1, 2).float() / 127.5 - 1.0
    lab = torch.from_numpy(np.stack(labs)).long()
    seg = _onehot(lab)
    mask = torch.from_numpy(np.stack(masks)).float()[:, None]
    if keypoints:
        return x, seg, lab, mask, np.stack(kps)
    return x, seg, lab, mask


def vgg_trunk() -> VGG16Features:
    """relu1_2 .. relu3_3 of the ImageNet VGG16 (the first 7 convs of ψ)."""
    from faceanon.training.vgg import CKPT_SHA256, convert_lpips_vgg16, fetch_vgg16_ckpt, load_numpy_pickle

    net = VGG16Features(widths=(64, 128, 256), depths=(2, 2, 3))
    state = convert_lpips_vgg16(load_numpy_pickle(fetch_vgg16_ckpt(), CKPT_SHA256))
    net.load_state_dict({k: v for k, v in state.items() if int(k.split(".")[1]) < 7})
    return net.eval()


def generator_losses(G_s, D_s, vgg, x, seg, mask, cfg: NaturalConfig, E=None,
                     kl_weight: float | None = None, identity=None) -> tuple[dict[str, torch.Tensor], torch.Tensor]:
    """Named G^s losses and the composited output (mask · G^s + (1 − mask) · x). ``E``: the style
    encoder (``cfg.z_dim`` > 0), whose z of the real face G^s draws with; ``kl_weight``: λ_kl now
    (None: ``cfg.lambda_kl``); ``identity``: (embedder, keypoints (B, 5, 2), rng) for the identity
    term (``cfg.lambda_id`` > 0)."""
    terms = {}
    if E is not None:
        mu, logvar = (t.float() for t in E(x, mask))
        z = mu + torch.randn_like(mu) * torch.exp(0.5 * logvar)
        out = G_s(seg, x * (1 - mask), mask, z)
        kl = (-0.5 * (1 + logvar - mu.pow(2) - logvar.exp())).mean(0)  # per dimension, over the batch
        # free bits: with the z layers of G^s starting at zero, a plain KL term wins at once and E
        # collapses onto the prior (z ignored; seen here: KL 0.01 nats after 100 steps)
        weight = cfg.lambda_kl if kl_weight is None else kl_weight
        terms["kl"] = weight * kl.clamp(min=cfg.kl_free).sum()
    else:
        out = G_s(seg, x * (1 - mask), mask)
    comp = mask * out + (1 - mask) * x
    d_fake = D_s(torch.cat([comp, seg, mask], 1))
    with torch.no_grad():
        d_real = D_s(torch.cat([x, seg, mask], 1))
    terms["adv"] = cfg.lambda_adv * _adversarial(d_fake)
    fm = 0.0
    for fr, ff in zip(d_real, d_fake):
        for a, b in zip(fr[:-1], ff[:-1]):
            fm = fm + F.l1_loss(b.float(), a.float())
    terms["fm"] = cfg.lambda_fm * fm / len(d_fake)
    if cfg.lambda_vgg > 0:
        size = (cfg.vgg_size, cfg.vgg_size)
        a = F.interpolate(comp, size=size, mode="area") if cfg.vgg_size != cfg.size else comp
        b = F.interpolate(x, size=size, mode="area") if cfg.vgg_size != cfg.size else x
        fa = vgg(a)
        with torch.no_grad():
            fb = vgg(b)
        terms["vgg"] = cfg.lambda_vgg * sum(w * F.l1_loss(p.float(), q.float()) for w, p, q in zip(VGG_WEIGHTS, fa, fb))
    terms["l1"] = cfg.lambda_l1 * (mask * (out.float() - x).abs()).sum() / (3 * mask.sum() + 1)
    if identity is not None and cfg.lambda_id > 0:
        terms["id"] = _identity_loss(comp, x, cfg, identity)
    return terms, comp


def _identity_loss(comp, x, cfg: NaturalConfig, identity) -> torch.Tensor:
    """λ_id · the identity hinge of the composite ``comp`` against ``x`` (``identity``: embedder,
    keypoints (B, 5, 2), rng); samples without keypoints are left out."""
    embedder, kps, rng = identity
    valid = torch.from_numpy(np.isfinite(kps).all(axis=(1, 2)))
    theta = align_theta(np.nan_to_num(kps, nan=cfg.size / 2), cfg.size)
    hinge, _ = identity_term(embedder, comp, x, theta, valid, cfg.id_margin, rng)
    return cfg.lambda_id * hinge


def donor_losses(G_s, D_s, x, seg_d, mask, cfg: NaturalConfig, identity,
                 cond=None, G=None) -> tuple[dict[str, torch.Tensor], torch.Tensor]:
    """The terms of the drawing from a donor's part map ``seg_d`` (``cfg.id_donors``,
    ``cfg.donor_adv``): adversarial (D^s conditioned on that map) and, with ``identity`` (as in
    :func:`generator_losses`), identity; no reconstruction term, since no photo of this face
    exists. ``cond``: the map D^s is conditioned on (default ``seg_d``); ``G``: the segmenter whose
    cross-entropy against ``seg_d`` the drawing pays (``cfg.lambda_seg_donor``). Returns them and
    the composite."""
    out = G_s(seg_d, x * (1 - mask), mask)
    comp = mask * out + (1 - mask) * x
    cond = seg_d if cond is None else cond
    terms = {"adv_donor": cfg.lambda_adv * _adversarial(D_s(torch.cat([comp, cond, mask], 1)))}
    if identity is not None:
        terms["id"] = _identity_loss(comp, x, cfg, identity)
    if G is not None and cfg.lambda_seg_donor > 0:
        ce = F.cross_entropy(G(comp).float(), seg_d.argmax(1), reduction="none")
        terms["seg_donor"] = cfg.lambda_seg_donor * (ce * mask[:, 0]).sum() / (mask.sum() + 1)
    return terms, comp


def _onehot(labels) -> torch.Tensor:
    """(B, L, S, S) float one-hot of (B, S, S) labels (a tensor or an array)."""
    return F.one_hot(torch.as_tensor(labels).long(), N_PARTS).permute(0, 3, 1, 2).float()


def _adversarial(d_fake) -> torch.Tensor:
    """The generator's hinge term: minus D^s's mean score of the fakes, averaged over its scales."""
    return sum(-f[-1].float().mean() for f in d_fake) / len(d_fake)


def _fake_term(D_s, comp, seg, mask) -> torch.Tensor:
    fake = D_s(torch.cat([comp.detach(), seg, mask], 1))
    return sum(F.relu(1 + o[-1].float()).mean() for o in fake) / len(fake)


def _real_term(D_s, x, seg, mask) -> torch.Tensor:
    real = D_s(torch.cat([x, seg, mask], 1))
    return sum(F.relu(1 - o[-1].float()).mean() for o in real) / len(real)


def discriminator_losses(D_s, x, comp, seg, mask, donor: tuple | None = None,
                         real_cond=None) -> dict[str, torch.Tensor]:
    """D^s's hinge terms; ``donor``: (composite, the map D^s judges it on) of the donor drawing
    (``cfg.id_donors``, ``cfg.donor_adv``), a second fake that shares the fake term's weight with
    the first; ``real_cond``: a second map the photo is judged on as real, sharing the real term's
    weight (``cfg.donor_adv``: the blanked map the donor drawing is judged on)."""
    r = _real_term(D_s, x, seg, mask)
    if real_cond is not None:
        r = 0.5 * (r + _real_term(D_s, x, real_cond, mask))
    f = _fake_term(D_s, comp, seg, mask)
    if donor is not None:
        f = 0.5 * (f + _fake_term(D_s, donor[0], donor[1], mask))
    return {"real": r, "fake": f}


class NaturalTrainer:
    def __init__(self, cfg: NaturalConfig, samples: Samples, vgg: VGG16Features | None = None,
                 embedder: torch.nn.Module | None = None) -> None:
        """``embedder``: the identity term's face recogniser (default: MobileFaceNet, fetched when
        ``cfg.lambda_id`` > 0; tests pass a tiny one)."""
        torch.manual_seed(cfg.seed)
        self.cfg, self.samples = cfg, samples
        arch = cfg.arch_args()
        cl = torch.channels_last
        self.G_s = _build(arch["G_s"]).to(memory_format=cl)
        self.D_s = _build(arch["D_s"]).to(memory_format=cl)
        self.G = _build(arch["G"]).to(memory_format=cl)
        self.E = _build(arch["E"]).to(memory_format=cl) if "E" in arch else None
        self.vgg = (vgg if vgg is not None else vgg_trunk()).to(memory_format=cl)
        self.embedder = None
        if cfg.lambda_id > 0:
            self.embedder = (embedder if embedder is not None else load_mobileface()).to(memory_format=cl)
        self.donors = None
        if cfg.id_donors or cfg.donor_adv:
            from faceanon.synthesis import load_donors

            maps = [partmaps.resize_labels(d, cfg.size) for d in load_donors()]
            self.donors = [(m, partmaps.donor_box(m), partmaps.anchors(m)) for m in maps]
        params = [*self.G_s.parameters(), *(self.E.parameters() if self.E is not None else ())]
        self.opt_g = torch.optim.Adam(params, cfg.lr_g, betas=(0.0, 0.999))
        self.opt_d = torch.optim.Adam(self.D_s.parameters(), cfg.lr_d, betas=(0.0, 0.999))
        self.opt_seg = torch.optim.Adam(self.G.parameters(), cfg.lr_seg, betas=(0.5, 0.999))
        self.rng = np.random.default_rng(cfg.seed)
        self.step = 0
        self.style_steps = 0  # steps E has trained (the KL warm-up)
        self.wall = 0.0

    @property
    def precision(self) -> str:
        """What the steps compute in on this machine: "bf16" (autocast) or "fp32". ``cfg.bf16``
        asks for bf16; emulated bf16 (a CPU without AVX512-BF16 / AMX) is slower than fp32, so
        only a CPU that computes it natively gets it."""
        return "bf16" if self.cfg.bf16 and cpu_bf16() else "fp32"

    def _autocast(self):
        return torch.autocast("cpu", dtype=torch.bfloat16, enabled=self.precision == "bf16")

    def train_step(self) -> dict[str, float]:
        cfg = self.cfg
        idx = self.rng.integers(0, len(self.samples), cfg.batch_size)
        x, seg, lab, mask, kps = make_batch(self.samples, idx, cfg, self.rng, keypoints=True)
        x, seg, mask = (t.contiguous(memory_format=torch.channels_last) for t in (x, seg, mask))
        logs: dict[str, float] = {}
        identity = (self.embedder, kps, self.rng) if self.embedder is not None else None
        donor = cond = None
        with self._autocast():
            terms, comp = generator_losses(self.G_s, self.D_s, self.vgg, x, seg, mask, cfg, self.E, self.kl_weight,
                                           None if self.donors is not None else identity)
            if self.donors is not None:
                seg_d, blank = (t.contiguous(memory_format=torch.channels_last) for t in self._donor_maps(lab))
                cond = blank if cfg.donor_adv else None
                d_terms, comp_d = donor_losses(self.G_s, self.D_s, x, seg_d, mask, cfg, identity, cond, self.G)
                terms.update(d_terms)
                donor = (comp_d, seg_d if cond is None else cond)
        total = sum(terms.values())
        self.opt_g.zero_grad(set_to_none=True)
        total.backward()
        self.opt_g.step()
        logs.update({f"G_s/{k}": float(v.detach()) for k, v in terms.items()})
        with self._autocast():
            d_terms = discriminator_losses(self.D_s, x, comp, seg, mask, donor, cond)
        d_total = sum(d_terms.values())
        self.opt_d.zero_grad(set_to_none=True)
        d_total.backward()
        self.opt_d.step()
        logs.update({f"D_s/{k}": float(v.detach()) for k, v in d_terms.items()})
        if cfg.train_G:
            with self._autocast():
                logits = self.G(x)
            ce = F.cross_entropy(logits.float(), lab)
            self.opt_seg.zero_grad(set_to_none=True)
            ce.backward()
            self.opt_seg.step()
            logs["G/ce"] = float(ce.detach())
        self.step += 1
        self.style_steps += self.E is not None
        return logs

    def _donor_maps(self, lab: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """One-hot (B, L, S, S) maps: each sample's own map ``lab`` (B, S, S) with a random donor's
        inner parts (:func:`faceanon.partmaps.transplant_parts`, as the run time draws them), and
        the same maps blanked: the face set to skin, the rest majority-filtered (the base map of
        :func:`~faceanon.partmaps.own_part`, computed once per sample for both). The blanked map is
        what a donor's transplant keeps of the face's own, so a photo and a drawing from a donor's
        map look alike on it."""
        donor, blank = [], []
        for own in lab.numpy().astype(np.uint8):
            prepared = partmaps.own_part(own)
            m, box, anchors = self.donors[int(self.rng.integers(len(self.donors)))]
            donor.append(partmaps.transplant_parts(own, m, box, donor_anchors=anchors, prepared=prepared))
            blank.append(own if prepared[2] is None else prepared[2])
        return _onehot(np.stack(donor)), _onehot(np.stack(blank))

    @torch.no_grad()
    def sample_grid(self, n: int = 6) -> np.ndarray:
        """RGB grid rows: input | mask | G^s output | target (fixed samples; with a style z, a fixed
        z ~ N(0, I) per row: the prior, as the z distribution is only fitted at export)."""
        from faceanon.types import colorize

        idx = np.linspace(0, len(self.samples) - 1, n).astype(int)
        x, seg, lab, mask = make_batch(self.samples, idx, self.cfg, np.random.default_rng(0))
        self.G_s.eval()
        with self._autocast():
            style = (torch.from_numpy(np.random.default_rng(1).standard_normal((n, self.cfg.z_dim), np.float32)),) \
                if self.E is not None else ()
            out = self.G_s(seg, x * (1 - mask), mask, *style).float()
        self.G_s.train()
        comp = mask * out + (1 - mask) * x
        u8 = lambda t: ((t.permute(0, 2, 3, 1).numpy() + 1) * 127.5).clip(0, 255).astype(np.uint8)  # noqa: E731
        rows = [np.concatenate([colorize(lb.numpy()), u8(x * (1 - mask))[k], u8(comp)[k], u8(x)[k]], 1)
                for k, lb in enumerate(lab)]
        return np.concatenate(rows, 0)

    @property
    def kl_weight(self) -> float:
        """λ_kl for this step: ramped from 0 over E's first ``kl_warmup`` steps, so that the KL term
        does not win before G^s has learnt to use z. With free bits of 0.25 nat that alone did not
        do it (E's σ after 400 steps: 0.76 at full weight from the start, 0.73 ramped); free bits of
        1 nat did (0.40 at step 10000; ``benchmarks/bench_style.py``)."""
        ramp = min(1.0, self.style_steps / self.cfg.kl_warmup) if self.cfg.kl_warmup > 0 else 1.0
        return self.cfg.lambda_kl * ramp

    def nets(self) -> dict[str, torch.nn.Module]:
        """The trained networks by name (E only with a style z)."""
        return {"G_s": self.G_s, "D_s": self.D_s, "G": self.G, **({"E": self.E} if self.E is not None else {})}

    def state_dict(self) -> dict[str, Any]:
        return {"format": STATE_FORMAT, "config": asdict(self.cfg), "step": self.step, "wall": self.wall,
                "style_steps": self.style_steps,
                "nets": {k: net.state_dict() for k, net in self.nets().items()},
                "opts": {"g": self.opt_g.state_dict(), "d": self.opt_d.state_dict(), "seg": self.opt_seg.state_dict()},
                "rng": self.rng.bit_generator.state, "torch_rng": torch.get_rng_state()}

    def load_state_dict(self, st: dict[str, Any]) -> None:
        for k, net in self.nets().items():
            net.load_state_dict(st["nets"][k])
        self.opt_g.load_state_dict(st["opts"]["g"])
        self.opt_d.load_state_dict(st["opts"]["d"])
        self.opt_seg.load_state_dict(st["opts"]["seg"])
        self.rng.bit_generator.state = st["rng"]
        torch.set_rng_state(st["torch_rng"])
        self.step, self.wall = int(st["step"]), float(st["wall"])
        self.style_steps = int(st.get("style_steps", 0))


def _load_init(net: torch.nn.Module, sd: dict[str, torch.Tensor] | None, name: str) -> None:
    """Load ``sd`` into ``net`` for ``--init``. A style z added to a G^s trained without one keeps
    its zero-initialized z layers (so it starts from what that G^s drew), and a new E starts fresh;
    anything else must fit exactly."""
    if sd is None:
        if name != "E":
            raise RuntimeError(f"the weights folder has no {name}")
        return
    missing, unexpected = net.load_state_dict(sd, strict=False)
    missing = [k for k in missing if not (name == "G_s" and k.startswith(("z_fc.", "z_up.", "z_mean", "z_std")))]
    if missing or unexpected:
        raise RuntimeError(f"missing {missing[:3]}, unexpected {unexpected[:3]}")


def _build(arch_args):
    arch, args = arch_args
    return build(arch, **args)


def init_state(weights_dir: Path) -> dict[str, Any]:
    """The exported G.pt, G_s.pt and D_s.pt of a natural run (fp16, sha256-checked) as a state to
    continue training from: networks, config and step; fresh optimizers (the Adam moments are not
    shipped). E.pt (the style encoder) too where the folder has one."""
    g_s = weights.load_named("G_s.pt", weights_dir)
    meta = g_s.get("meta", {})
    if meta.get("recipe") != "natural":
        raise InputError(f"{weights_dir}: G_s.pt is not from the natural recipe")
    blobs = {"G_s": g_s, "G": weights.load_named("G.pt", weights_dir), "D_s": weights.load_named("D_s.pt", weights_dir)}
    if (Path(weights_dir) / "E.pt").is_file():
        blobs["E"] = weights.load_named("E.pt", weights_dir)
    nets = {n: {k: (v.float() if torch.is_floating_point(v) else v) for k, v in b["state_dict"].items()}
            for n, b in blobs.items()}
    return {"config": meta["config"], "step": int(meta["steps"]), "wall": float(meta.get("wall_time_s", 0)),
            "style_steps": int(meta.get("style_steps", 0)), "nets": nets}


def train(cfg: NaturalConfig, out_dir: str | Path, *, resume: bool = False, init: Path | None = None,
          command: str = "", on_step=None, vgg: VGG16Features | None = None, embedder=None,
          overrides: dict[str, Any] | None = None) -> NaturalTrainer:
    """Run (or continue) the natural recipe into ``out_dir``; checkpoints every ``checkpoint_every``.
    ``resume`` continues ``out_dir``'s own checkpoint exactly; ``init`` starts from the networks
    exported into a weights folder (:func:`init_state`), with this ``cfg``'s steps and datasets and
    the fields in ``overrides`` (e.g. a larger ``size``: the networks are fully convolutional, so
    weights trained at S = 64 continue at 128)."""
    out = Path(out_dir)
    (out / "checkpoints").mkdir(parents=True, exist_ok=True)
    (out / "samples").mkdir(exist_ok=True)
    last = out / "checkpoints" / "last.pt"
    if not resume and last.exists():  # a run must never be overwritten by a new one by accident
        raise OutputError(f"{out} already holds a training run; pass --resume to continue it or choose another --out")
    state = load_state(last) if resume else init_state(Path(init)) if init else None
    if state is not None:
        keep = {"steps": cfg.steps} if resume else {**(overrides or {}), "steps": cfg.steps,
                                                     "datasets": list(cfg.datasets)}
        cfg = NaturalConfig.from_dict({**state["config"], **keep})
    samples = Samples(list(cfg.datasets), cfg.size)
    tr = NaturalTrainer(cfg, samples, vgg, embedder)
    if state is not None and resume:
        tr.load_state_dict(state)
    if state is not None and not resume:
        for k, net in tr.nets().items():
            try:
                _load_init(net, state["nets"].get(k), k)
            except RuntimeError as e:
                raise InputError(f"{init}: {k} does not fit this config (change only size, losses or "
                                 f"rates with --init): {str(e).splitlines()[0]}") from None
        tr.step, tr.wall, tr.style_steps = state["step"], state["wall"], state.get("style_steps", 0)
    if not resume:
        sources = [_source_of(d) for d in cfg.datasets]
        (out / "config.json").write_text(json.dumps({"recipe": "natural", **asdict(cfg), "command": command,
                                                    "precision": tr.precision, "n_samples": len(samples),
                                                    "data_sources": sources, "labels": list(PART_LABELS)},
                                                   indent=2) + "\n")
    log = open(out / "losses.jsonl", "a")
    # each (re)start says what this machine computes in: a run may be resumed on another CPU
    log.write(json.dumps({"step": tr.step, "start": True, "precision": tr.precision}) + "\n")
    log.flush()
    try:
        while tr.step < cfg.steps:
            t = time.perf_counter()
            logs = tr.train_step()
            tr.wall += time.perf_counter() - t
            if tr.step % cfg.log_every == 0:
                log.write(json.dumps({"step": tr.step, "wall": round(tr.wall, 1), **{k: round(v, 4)
                                                                                   for k, v in logs.items()}}) + "\n")
                log.flush()
            if tr.step % cfg.image_every == 0:
                grid = cv2.cvtColor(tr.sample_grid(), cv2.COLOR_RGB2BGR)
                cv2.imwrite(str(out / "samples" / f"{tr.step:06d}.png"), grid)
            if tr.step % cfg.checkpoint_every == 0 or tr.step == cfg.steps:
                tmp = last.with_name("last.pt.tmp")
                torch.save(tr.state_dict(), tmp)
                tmp.replace(last)
            if on_step:
                on_step(tr.step, logs)
    finally:
        log.close()
    return tr


@torch.no_grad()
def style_distribution(cfg: NaturalConfig, encoder_state: dict[str, torch.Tensor]) -> dict[str, torch.Tensor]:
    """{"z_mean", "z_std"}: the distribution of E's z over the run's training faces (each face once,
    unflipped masks drawn with seed 0), per dimension: mean of mu; spread of mu with E's own σ added
    (the aggregate posterior, fitted as a Gaussian). Run time draws z from it (StyleSampler), so a
    weak KL term cannot leave N(0, I) where no training face lies."""
    try:
        samples = Samples(list(cfg.datasets), cfg.size)
    except (ConfigError, InputError, OSError) as e:
        raise InputError(f"exporting a G^s with a style z needs the run's datasets to fit z's distribution: {e}") \
            from None
    E = _build(cfg.arch_args()["E"]).eval()
    E.load_state_dict(encoder_state)
    rng = np.random.default_rng(0)
    mus, variances = [], []
    for start in range(0, len(samples), 32):
        idx = np.arange(start, min(start + 32, len(samples)))
        x, _, _, mask = make_batch(samples, idx, cfg, rng)
        mu, logvar = E(x, mask)
        mus.append(mu)
        variances.append(logvar.exp())
    mu, var = torch.cat(mus), torch.cat(variances)
    return {"z_mean": mu.mean(0), "z_std": (mu.var(0, unbiased=False) + var.mean(0)).sqrt()}


STATE_FORMAT = "faceanon.natural-train/1"


def is_natural_run(run_dir: str | Path) -> bool:
    """Whether ``run_dir`` holds a natural-recipe run (its config.json names the recipe)."""
    cfg = Path(run_dir) / "config.json"
    try:
        return json.loads(cfg.read_text()).get("recipe") == "natural"
    except (OSError, ValueError):
        return False


def load_state(path: Path) -> dict[str, Any]:
    """A natural-recipe training checkpoint (``weights_only=True``)."""
    try:
        st = torch.load(path, map_location="cpu", weights_only=True)
    except Exception as e:  # missing, truncated or foreign file
        raise InputError(f"{path} cannot be read as a training checkpoint: {type(e).__name__}: {e}") from None
    if not isinstance(st, dict) or st.get("format") != STATE_FORMAT:
        raise InputError(f"{path} is not a {STATE_FORMAT} training checkpoint")
    return st


def _source_of(dataset: str) -> str:
    try:
        return json.loads((Path(dataset) / "dataset.json").read_text()).get("source", dataset)
    except (OSError, ValueError):
        return dataset


def export(run_dir: str | Path, out_dir: str | Path, *, checkpoint: str | Path | None = None, command: str = "",
           register: bool = True) -> list[Path]:
    """Write G.pt (segmentation) and G_s.pt (context G^s) in fp16 from a natural run."""
    run_dir, out_dir = Path(run_dir), Path(out_dir)
    st = load_state(Path(checkpoint) if checkpoint else run_dir / "checkpoints" / "last.pt")
    cfg = NaturalConfig.from_dict(st["config"])
    info = json.loads((run_dir / "config.json").read_text()) if (run_dir / "config.json").is_file() else {}
    data_source = "; ".join(info.get("data_sources", [])) or ", ".join(cfg.datasets)
    meta = {"input_size": cfg.size, "labels": list(PART_LABELS), "steps": int(st["step"]),
            "recipe": "natural", "config": st["config"], "wall_time_s": round(float(st["wall"]), 1),
            "train_command": info.get("command", ""), "data_source": data_source,
            **({"style_steps": int(st.get("style_steps", 0))} if cfg.z_dim else {})}
    paths = []
    files = [("G", "segmentation", "G.pt"), ("G_s", "synthesis (context)", "G_s.pt"),
             ("D_s", "discriminator D^s (training only: `faceanon train --init`)", "D_s.pt")]
    if cfg.z_dim:
        files.append(("E", "style encoder E (training only: `faceanon train --init`)", "E.pt"))
    nets = dict(st["nets"])
    if cfg.z_dim:
        nets["G_s"] = {**nets["G_s"], **style_distribution(cfg, st["nets"]["E"])}
    for name, role, file in files:
        arch, args = cfg.arch_args()[name]
        sd = {k: (v.half() if torch.is_floating_point(v) else v) for k, v in nets[name].items()}
        path = weights.save_checkpoint(out_dir / file, arch, args, sd, **meta, role=role,
                                       **({"z_dim": cfg.z_dim} if name == "G_s" else {}))
        if register:
            trained = f"trained by `{info.get('command') or 'faceanon train --recipe natural'}` on {data_source}"
            weights.add_to_manifest(path, role=role, licence=f"research use (trained on {data_source})",
                                    source=trained, provenance=f"{trained}; exported by `{command}`", arch=arch,
                                    input_size=cfg.size, steps=int(st["step"]), wall_time_s=round(float(st["wall"]), 1),
                                    dtype="float16")
        paths.append(path)
    return paths
